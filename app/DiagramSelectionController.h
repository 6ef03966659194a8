#pragma once
// Joins the evolution diagrams to the Workbench's selection and hover brush (ARCHITECTURE.md
// §2, §7), as ParticleSelectionController joins the 3D view: a clicked or boxed line of run R's
// diagram becomes a Track selection of R, a clicked band a FlowGroup selection, each an undoable
// step (Shift adds, Ctrl toggles, within the selection of that kind); the line or band the
// mouse rests on becomes the Workbench's hover (no step). Back to each diagram shown (the
// active run's, or every stacked one's) go, for its run R: R's own tracks and groups as
// selected (a Cluster selection as its clusters' tracks), anything else — particles, another
// run's entities — as each track's overlap (model::trackOverlap), so that a track selected in
// one stacked diagram shades the tracks sharing its molecules in the others, and the hover as
// brushed lines (the tracks of the clusters holding a hovered molecule at the shown frame).
// GUI thread; the Workbench, the panel and the layout controller must outlive it.

#include "app/DiagramLayoutController.h"
#include "app/EditHistory.h"
#include "model/Workbench.h"
#include "views/DiagramPanel.h"
#include "views/EvolutionDiagram.h"

#include <QMetaObject>
#include <QObject>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace coalesce::app {

class DiagramSelectionController : public QObject {
    Q_OBJECT
public:
    DiagramSelectionController(model::Workbench& workbench, views::DiagramPanel& panel,
                               DiagramLayoutController& layout, EditHistory& edits,
                               QObject* parent = nullptr);

private:
    // Listens to the diagrams the panel shows now.
    void bind();
    // A pick of lines (Track) or bands (FlowGroup) of run `run` into the selection.
    void pick(model::ClusterRunId run, model::Selection::Origin origin,
              const std::vector<std::uint32_t>& items, views::EvolutionDiagram::PickMode mode);
    void hover(model::ClusterRunId run, std::optional<std::uint32_t> track,
               std::optional<std::uint32_t> group);
    void showSelection();
    void showHover();
    // The tracks of run `run`'s clusters `clusters` at its shown frame, ascending.
    std::vector<std::uint32_t> tracksOfClusters(model::ClusterRunId run,
                                                const std::vector<std::uint32_t>& clusters) const;
    // model::trackOverlap of the selection with `data`, from the last result while neither
    // changed: a Cluster selection is shown again at every frame step, and its overlap with
    // another run depends only on its particles (one pass over the whole run each time).
    const std::vector<float>& overlapWith(model::ClusterRunId run,
                                          const std::shared_ptr<const model::ClusterRun>& data);

    model::Workbench& workbench_;
    views::DiagramPanel& panel_;
    DiagramLayoutController& layout_;
    EditHistory& edits_;
    std::vector<QMetaObject::Connection> bound_;
    struct CachedOverlap {
        std::shared_ptr<const model::ClusterRun> run;
        std::vector<std::int64_t> particles; // of the selection it was computed for
        std::vector<float> overlap;
    };
    std::map<model::ClusterRunId, CachedOverlap> overlaps_;
};

} // namespace coalesce::app

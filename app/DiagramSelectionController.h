#pragma once
// Joins the evolution diagram to the Workbench's selection and hover brush (ARCHITECTURE.md §2,
// §7), as ParticleSelectionController joins the 3D view: a clicked or boxed line becomes a
// Track selection of the active run, a clicked band a FlowGroup selection, each an undoable
// step (Shift adds, Ctrl toggles, within the selection of that kind); the line or band the
// mouse rests on becomes the Workbench's hover (no step). Back to the diagram go, for the
// active run: its own tracks and groups as selected (a Cluster selection as its clusters'
// tracks), anything else — particles, another run's entities — as each track's overlap
// (model::trackOverlap), and the hover as brushed lines (the tracks of the clusters holding a
// hovered molecule at the shown frame). GUI thread; the Workbench, the diagram and the
// layout controller must outlive it.

#include "app/DiagramLayoutController.h"
#include "app/EditHistory.h"
#include "model/Workbench.h"
#include "views/EvolutionDiagram.h"

#include <QObject>
#include <cstdint>
#include <optional>
#include <vector>

namespace coalesce::app {

class DiagramSelectionController : public QObject {
    Q_OBJECT
public:
    DiagramSelectionController(model::Workbench& workbench, views::EvolutionDiagram& diagram,
                               DiagramLayoutController& layout, EditHistory& edits,
                               QObject* parent = nullptr);

private:
    void selectTracks(const std::vector<std::uint32_t>& tracks,
                      views::EvolutionDiagram::PickMode mode);
    void selectFlowGroup(std::uint32_t group, views::EvolutionDiagram::PickMode mode);
    // A pick of lines (Track) or bands (FlowGroup) into the selection.
    void pick(model::Selection::Origin origin, const std::vector<std::uint32_t>& items,
              views::EvolutionDiagram::PickMode mode);
    void hover(std::optional<std::uint32_t> track, std::optional<std::uint32_t> group);
    void showSelection();
    void showHover();
    // The tracks of the active run's clusters `clusters` at its shown frame, ascending.
    std::vector<std::uint32_t> tracksOfClusters(const std::vector<std::uint32_t>& clusters) const;

    model::Workbench& workbench_;
    views::EvolutionDiagram& diagram_;
    DiagramLayoutController& layout_;
    EditHistory& edits_;
};

} // namespace coalesce::app

#pragma once
// Joins the 3D view's picking to the Workbench selection (the view knows no Workbench):
// picked indices of the shown frame become particle IDs of the current data set in the
// Workbench's selection, and the selection goes back to the view by ID, so it follows the
// particles through frame changes. A picked cluster ellipsoid selects its members. A single
// picked particle or cluster is described for the status bar. Each pick is an undoable step.
// GUI thread; the Workbench and the view must outlive the controller.

#include "app/EditHistory.h"
#include "model/Workbench.h"
#include "views/ParticleView.h"

#include <QObject>
#include <QStringList>
#include <vector>

namespace coalesce::app {

class ParticleSelectionController : public QObject {
    Q_OBJECT
public:
    ParticleSelectionController(model::Workbench& workbench, views::ParticleView& view,
                                EditHistory& edits, QObject* parent = nullptr);

Q_SIGNALS:
    // What a click picked (see describeParticle(), describeCluster()).
    void particleDescribed(const QStringList& description);

private:
    void selectParticles(const std::vector<std::size_t>& indices,
                         views::ParticleView::PickMode mode);
    void selectCluster(std::size_t runFrame, std::uint32_t cluster,
                       const std::vector<std::size_t>& indices, views::ParticleView::PickMode mode);
    // The picked particles of the shown frame into the selection; false when there is no
    // frame to pick from.
    bool select(const std::vector<std::size_t>& indices, views::ParticleView::PickMode mode,
                model::Selection::Origin origin);
    void showSelection(); // the Workbench selection in the view

    model::Workbench& workbench_;
    views::ParticleView& view_;
    EditHistory& edits_;
};

} // namespace coalesce::app

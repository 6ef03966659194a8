#include "app/ParticleSelectionController.h"

#include "app/ParticleDescription.h"

#include <algorithm>
#include <iterator>

namespace coalesce::app {

ParticleSelectionController::ParticleSelectionController(model::Workbench& workbench,
                                                         views::ParticleView& view,
                                                         EditHistory& edits, QObject* parent)
    : QObject(parent), workbench_(workbench), view_(view), edits_(edits) {
    connect(&view_, &views::ParticleView::particlesPicked, this,
            &ParticleSelectionController::selectParticles);
    connect(&view_, &views::ParticleView::clusterPicked, this,
            &ParticleSelectionController::selectCluster);
    connect(&workbench_, &model::Workbench::selectionChanged, this,
            &ParticleSelectionController::showSelection);
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this,
            &ParticleSelectionController::showSelection);
    showSelection();
}

void ParticleSelectionController::selectParticles(const std::vector<std::size_t>& indices,
                                                  views::ParticleView::PickMode mode) {
    if (select(indices, mode, model::Selection::Origin::Particles) && indices.size() == 1)
        Q_EMIT particleDescribed(describeParticle(workbench_, workbench_.currentDataSetId(),
                                                  *workbench_.shownFrame(), indices.front()));
}

void ParticleSelectionController::selectCluster(std::size_t runFrame, std::uint32_t cluster,
                                                const std::vector<std::size_t>& indices,
                                                views::ParticleView::PickMode mode) {
    // A toggle leaves a set of particles, not one cluster.
    const bool whole = mode == views::ParticleView::PickMode::Replace;
    if (!select(indices, mode,
                whole ? model::Selection::Origin::Cluster : model::Selection::Origin::Particles))
        return;
    if (const auto& run = view_.clusterRun())
        Q_EMIT particleDescribed(describeCluster(*run, runFrame, cluster));
}

bool ParticleSelectionController::select(const std::vector<std::size_t>& indices,
                                         views::ParticleView::PickMode mode,
                                         model::Selection::Origin origin) {
    const auto frame = workbench_.shownFrame();
    const model::DataSetId dataSet = workbench_.currentDataSetId();
    if (!frame || dataSet == model::kNoDataSet)
        return false;
    std::vector<std::int64_t> ids;
    for (const std::size_t i : indices)
        if (i < frame->ids.size())
            ids.push_back(frame->ids[i]);
    std::sort(ids.begin(), ids.end());
    const model::Selection& current = workbench_.selection();
    if (mode == views::ParticleView::PickMode::Toggle && current.dataSet == dataSet) {
        // Picked and selected: removed; picked only: added.
        std::vector<std::int64_t> toggled;
        std::set_symmetric_difference(current.particleIds.begin(), current.particleIds.end(),
                                      ids.begin(), ids.end(), std::back_inserter(toggled));
        ids = std::move(toggled);
    }
    edits_.setSelection(model::Selection::ofParticles(dataSet, std::move(ids), origin));
    return true;
}

void ParticleSelectionController::showSelection() {
    const model::Selection& selection = workbench_.selection();
    view_.setSelectedIds(selection.dataSet == workbench_.currentDataSetId()
                             ? selection.particleIds
                             : std::vector<std::int64_t>{});
}

} // namespace coalesce::app

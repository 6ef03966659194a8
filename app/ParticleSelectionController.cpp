#include "app/ParticleSelectionController.h"

#include "app/ParticleDescription.h"

#include <algorithm>
#include <iterator>

namespace coalesce::app {

ParticleSelectionController::ParticleSelectionController(model::Workbench& workbench,
                                                         views::ParticleView& view, QObject* parent)
    : QObject(parent), workbench_(workbench), view_(view) {
    connect(&view_, &views::ParticleView::particlesPicked, this,
            &ParticleSelectionController::select);
    connect(&workbench_, &model::Workbench::selectionChanged, this,
            &ParticleSelectionController::showSelection);
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this,
            &ParticleSelectionController::showSelection);
    showSelection();
}

void ParticleSelectionController::select(const std::vector<std::size_t>& indices,
                                         views::ParticleView::PickMode mode) {
    const auto frame = workbench_.shownFrame();
    const model::DataSetId dataSet = workbench_.currentDataSetId();
    if (!frame || dataSet == model::kNoDataSet)
        return;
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
    workbench_.setSelection(model::Selection::ofParticles(dataSet, std::move(ids)));
    if (indices.size() == 1)
        Q_EMIT particleDescribed(describeParticle(workbench_, dataSet, *frame, indices.front()));
}

void ParticleSelectionController::showSelection() {
    const model::Selection& selection = workbench_.selection();
    view_.setSelectedIds(selection.dataSet == workbench_.currentDataSetId()
                             ? selection.particleIds
                             : std::vector<std::int64_t>{});
}

} // namespace coalesce::app

#include "views/ObservablesPanel.h"

#include "views/RunPalette.h"
#include "views/plots/RatePlot.h"
#include "views/plots/RunSweep.h"
#include "views/plots/SizeDistributionPlot.h"
#include "views/plots/TimeSeriesPlot.h"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::views {
namespace {

QString captionOf(const std::vector<PlotRun>& runs) {
    if (runs.empty())
        return ObservablesPanel::tr("No cluster run: run a criterion to see its observables");
    if (runs.size() == 1)
        return ObservablesPanel::tr("Run %1").arg(runs.front().title);
    std::vector<const model::ClusterRunInfo*> infos;
    for (const PlotRun& r : runs)
        infos.push_back(&r.run->info());
    const std::optional<RunSweep> sweep = findRunSweep(infos);
    return sweep ? ObservablesPanel::tr("Comparing %1 runs, a sweep over %2")
                       .arg(runs.size())
                       .arg(QString::fromStdString(sweep->key))
                 : ObservablesPanel::tr("Comparing %1 runs").arg(runs.size());
}

} // namespace

ObservablesPanel::ObservablesPanel(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), grid_(new QGridLayout), caption_(new QLabel(this)) {
    auto* toolbar = new QHBoxLayout;
    toolbar->setContentsMargins(4, 2, 4, 0);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(toolbar);
    // The plots scroll in a short dock (a tab under the 3D view must not take its height) and
    // fill a tall or floated one.
    auto* plots = new QWidget;
    plots->setLayout(grid_);
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName("observablesScrollArea");
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(plots);
    layout->addWidget(scroll, 1);
    grid_->setContentsMargins(2, 2, 2, 2);
    grid_->setSpacing(4);
    using Quantity = TimeSeriesPlot::Quantity;
    addPlot(new TimeSeriesPlot(Quantity::ClustersAtThreshold, this), tr("Clusters ≥ n"));
    addPlot(new TimeSeriesPlot(Quantity::LargestCluster, this), tr("Largest"));
    addPlot(new SizeDistributionPlot(this), tr("Sizes"));
    addPlot(new RatePlot(this), tr("J and n*"));
    for (const Entry& e : entries_)
        toolbar->addWidget(e.toggle);
    toolbar->addSpacing(12);
    caption_->setObjectName("observablesCaption");
    toolbar->addWidget(caption_, 1);

    connect(&workbench_, &model::Workbench::currentDataSetChanged, this, &ObservablesPanel::sync);
    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this, &ObservablesPanel::sync);
    connect(&workbench_, &model::Workbench::clusterRunAdded, this, &ObservablesPanel::sync);
    connect(&workbench_, &model::Workbench::clusterRunRemoved, this, &ObservablesPanel::sync);
    connect(&workbench_, &model::Workbench::comparisonChanged, this, [this](model::DataSetId id) {
        if (id == workbench_.currentDataSetId())
            sync();
    });
    connect(&workbench_, &model::Workbench::currentFrameChanged, this,
            &ObservablesPanel::syncFrame);
    sync();
}

const std::vector<std::string>& ObservablesPanel::plotKeys() {
    static const std::vector<std::string> keys{"clusters_over_time", "largest_cluster",
                                               "size_distribution", "rate_and_critical_size"};
    return keys;
}

std::vector<std::string> ObservablesPanel::shownPlots(const model::ComparisonSetup& setup) {
    std::vector<std::string> shown;
    for (const std::string& key : plotKeys())
        if (std::find(setup.plots.begin(), setup.plots.end(), key) != setup.plots.end())
            shown.push_back(key);
    return shown.empty() ? plotKeys() : shown;
}

ObservablesPlot* ObservablesPanel::plot(const std::string& key) const {
    for (const Entry& e : entries_)
        if (e.key == key)
            return e.plot;
    return nullptr;
}

QToolButton* ObservablesPanel::toggle(const std::string& key) const {
    for (const Entry& e : entries_)
        if (e.key == key)
            return e.toggle;
    return nullptr;
}

void ObservablesPanel::addPlot(ObservablesPlot* plot, const QString& toggleText) {
    const std::string key = plot->key().toStdString();
    auto* button = new QToolButton(this);
    button->setObjectName(plot->key() + QStringLiteral("Toggle"));
    button->setText(toggleText);
    button->setToolTip(tr("Show or hide: %1").arg(plot->title()));
    button->setCheckable(true);
    button->setChecked(true);
    button->setAutoRaise(true);
    // clicked, not toggled: only the user's clicks are requests; sync() sets the state.
    connect(button, &QToolButton::clicked, this,
            [this, key](bool shown) { requestToggle(key, shown); });
    connect(plot, &ObservablesPlot::frameRequested, this, &ObservablesPanel::frameRequested);
    connect(plot, &ObservablesPlot::exported, this, &ObservablesPanel::exported);
    connect(plot, &ObservablesPlot::exportFailed, this, &ObservablesPanel::exportFailed);
    entries_.push_back({key, plot, button});
}

void ObservablesPanel::requestToggle(const std::string& key, bool shown) {
    const model::DataSetId id = workbench_.currentDataSetId();
    std::vector<std::string> plots = shownPlots(workbench_.comparison(id));
    std::erase(plots, key);
    if (shown)
        plots.push_back(key);
    std::vector<std::string> ordered;
    for (const std::string& k : plotKeys())
        if (std::find(plots.begin(), plots.end(), k) != plots.end())
            ordered.push_back(k);
    sync(); // the toggle shows the model's state until the window has made the step
    if (!ordered.empty())
        Q_EMIT plotsRequested(id, ordered);
}

std::vector<PlotRun> ObservablesPanel::runsToShow() const {
    const model::DataSetId id = workbench_.currentDataSetId();
    std::vector<model::ClusterRunId> ids = workbench_.comparison(id).runs;
    if (ids.size() < 2) {
        ids.clear();
        const model::ClusterRunId active = workbench_.activeClusterRun();
        if (active != model::kNoClusterRun && workbench_.dataSetOfClusterRun(active) == id)
            ids.push_back(active);
    }
    std::vector<PlotRun> runs;
    for (const model::ClusterRunId runId : ids)
        if (auto run = workbench_.clusterRun(runId)) {
            const model::ClusterRunInfo& info = run->info();
            const QString name = QString::fromStdString(info.name);
            runs.push_back({runId, run, name,
                            info.title.empty() ? name : QString::fromStdString(info.title),
                            runColour(runs.size())});
        }
    return runs;
}

void ObservablesPanel::sync() {
    std::vector<PlotRun> runs = runsToShow();
    const auto sameRuns = [&] {
        return std::equal(runs.begin(), runs.end(), runs_.begin(), runs_.end(),
                          [](const PlotRun& a, const PlotRun& b) { return a.run == b.run; });
    };
    if (!sameRuns()) {
        runs_ = std::move(runs);
        for (const Entry& e : entries_)
            e.plot->setRuns(runs_);
    }
    syncFrame();
    const model::DataSetId id = workbench_.currentDataSetId();
    const std::vector<std::string> shown = shownPlots(workbench_.comparison(id));
    while (grid_->count() > 0)
        grid_->takeAt(0);
    int placed = 0;
    for (const Entry& e : entries_) {
        const bool on = std::find(shown.begin(), shown.end(), e.key) != shown.end();
        e.toggle->setChecked(on);
        // The last plot shown stays: a panel of none would say nothing.
        e.toggle->setEnabled(id != model::kNoDataSet && !(on && shown.size() == 1));
        e.plot->setVisible(on);
        if (on) {
            grid_->addWidget(e.plot, placed / 2, placed % 2);
            ++placed;
        }
    }
    caption_->setText(captionOf(runs_));
}

void ObservablesPanel::syncFrame() {
    for (const Entry& e : entries_)
        e.plot->setCurrentFrame(workbench_.currentFrameIndex());
}

} // namespace coalesce::views

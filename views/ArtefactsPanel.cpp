#include "views/ArtefactsPanel.h"

#include "views/ArtefactTableModel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::views {

ArtefactsPanel::ArtefactsPanel(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), caption_(new QLabel(this)),
      summary_(new QTableWidget(this)), runChoice_(new QComboBox(this)),
      model_(new ArtefactTableModel(this)), list_(new QTableView(this)) {
    caption_->setObjectName("artefactsCaption");
    caption_->setWordWrap(true);

    summary_->setObjectName("artefactSummary");
    summary_->setRowCount(4);
    summary_->setVerticalHeaderLabels({tr("Flickers"), tr("  per 1,000 cluster-frames"),
                                       tr("Recondensations"), tr("Box-spanning frames")});
    summary_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    summary_->setSelectionMode(QAbstractItemView::NoSelection);
    summary_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    summary_->verticalHeader()->setDefaultSectionSize(summary_->fontMetrics().height() + 6);

    runChoice_->setObjectName("artefactRunChoice");
    runChoice_->setToolTip(tr("The run whose artefacts are listed below"));
    connect(runChoice_, &QComboBox::currentIndexChanged, this, &ArtefactsPanel::syncList);

    list_->setObjectName("artefactList");
    list_->setModel(model_);
    list_->setSelectionBehavior(QAbstractItemView::SelectRows);
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setAlternatingRowColors(true);
    list_->setWordWrap(false);
    list_->verticalHeader()->hide();
    list_->verticalHeader()->setDefaultSectionSize(list_->fontMetrics().height() + 6);
    list_->horizontalHeader()->setStretchLastSection(true);
    list_->setToolTip(tr("Click an artefact to select its tracks and show its frame"));
    connect(list_, &QTableView::clicked, this, &ArtefactsPanel::onRowClicked);
    connect(list_, &QTableView::activated, this, &ArtefactsPanel::onRowClicked);

    // Side by side, as the dock is a wide tab under the view: the summary left, the list right.
    auto* summarySide = new QVBoxLayout;
    summarySide->addWidget(caption_);
    summarySide->addWidget(summary_);
    summarySide->addStretch(1);
    auto* listSide = new QVBoxLayout;
    listSide->addWidget(runChoice_);
    listSide->addWidget(list_, 1);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(summarySide, 1);
    layout->addLayout(listSide, 1);

    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this,
            &ArtefactsPanel::syncRuns);
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this, &ArtefactsPanel::syncRuns);
    connect(&workbench_, &model::Workbench::comparisonChanged, this, &ArtefactsPanel::syncRuns);
    connect(&workbench_, &model::Workbench::clusterRunAdded, this, &ArtefactsPanel::syncRuns);
    connect(&workbench_, &model::Workbench::clusterRunRemoved, this,
            [this](model::DataSetId, model::ClusterRunId run) {
                artefacts_.erase(run);
                syncRuns();
            });
    syncRuns();
}

void ArtefactsPanel::setArtefacts(model::ClusterRunId run,
                                  std::shared_ptr<const model::Artefacts> artefacts) {
    artefacts_[run] = std::move(artefacts);
    syncSummary();
    if (run == chosenRun())
        syncList();
}

model::ClusterRunId ArtefactsPanel::chosenRun() const {
    const int index = runChoice_->currentIndex();
    return index < 0 ? model::kNoClusterRun : shownRuns_[std::size_t(index)];
}

void ArtefactsPanel::chooseRun(model::ClusterRunId run) {
    const auto at = std::ranges::find(shownRuns_, run);
    if (at != shownRuns_.end())
        runChoice_->setCurrentIndex(int(at - shownRuns_.begin()));
}

void ArtefactsPanel::syncRuns() {
    const model::DataSetId dataSet = workbench_.currentDataSetId();
    const model::ComparisonSetup comparison = workbench_.comparison(dataSet);
    std::vector<model::ClusterRunId> runs;
    if (comparison.compares())
        runs = comparison.runs;
    else if (const model::ClusterRunId active = workbench_.activeClusterRun();
             active != model::kNoClusterRun && workbench_.dataSetOfClusterRun(active) == dataSet)
        runs = {active};
    const model::ClusterRunId chosen = chosenRun();
    if (runs != shownRuns_) {
        const QSignalBlocker blocker(runChoice_);
        shownRuns_ = std::move(runs);
        runChoice_->clear();
        for (const model::ClusterRunId run : shownRuns_)
            if (const auto data = workbench_.clusterRun(run))
                runChoice_->addItem(QString::fromStdString(data->info().title));
        // The run listed before stays listed; else the active run, else the first.
        const model::ClusterRunId keep = std::ranges::find(shownRuns_, chosen) != shownRuns_.end()
                                             ? chosen
                                             : workbench_.activeClusterRun();
        const auto at = std::ranges::find(shownRuns_, keep);
        runChoice_->setCurrentIndex(shownRuns_.empty()       ? -1
                                    : at != shownRuns_.end() ? int(at - shownRuns_.begin())
                                                             : 0);
    }
    caption_->setText(shownRuns_.empty()
                          ? tr("Artefacts appear here for the active run, or for the runs being "
                               "compared.")
                      : comparison.compares() ? tr("The compared runs, side by side.")
                                              : tr("The active run."));
    syncSummary();
    syncList();
}

void ArtefactsPanel::syncSummary() {
    summary_->setColumnCount(int(shownRuns_.size()));
    for (std::size_t c = 0; c < shownRuns_.size(); ++c) {
        const auto data = workbench_.clusterRun(shownRuns_[c]);
        summary_->setHorizontalHeaderItem(
            int(c),
            new QTableWidgetItem(data ? QString::fromStdString(data->info().title) : QString()));
        const auto found = artefacts_.find(shownRuns_[c]);
        const model::Artefacts* artefacts =
            found != artefacts_.end() ? found->second.get() : nullptr;
        const auto cell = [&](int row, const QString& text) {
            auto* item = new QTableWidgetItem(artefacts ? text : QStringLiteral("…"));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            summary_->setItem(row, int(c), item);
        };
        if (!artefacts) {
            for (const int row :
                 {FlickersRow, FlickerRateRow, RecondensationsRow, SpanningFramesRow})
                cell(row, {});
            continue;
        }
        cell(FlickersRow, QString::number(artefacts->count(model::ArtefactKind::Flicker)));
        cell(FlickerRateRow, QString::number(artefacts->flickerRatePerThousand(), 'f', 2));
        cell(RecondensationsRow,
             QString::number(artefacts->count(model::ArtefactKind::Recondensation)));
        cell(SpanningFramesRow, QString::number(artefacts->spanningFrames()));
    }
    // No taller than its four rows; shorter (scrolling) in a short dock, so that the dock never
    // takes height from the view.
    summary_->setMaximumHeight(summary_->horizontalHeader()->sizeHint().height() +
                               summary_->verticalHeader()->length() + 2 * summary_->frameWidth());
}

void ArtefactsPanel::syncList() {
    const auto found = artefacts_.find(chosenRun());
    model_->setArtefacts(found != artefacts_.end() ? found->second : nullptr);
}

void ArtefactsPanel::onRowClicked(const QModelIndex& index) {
    if (index.isValid() && index.row() < model_->rowCount())
        Q_EMIT artefactChosen(chosenRun(), model_->artefact(index.row()));
}

} // namespace coalesce::views

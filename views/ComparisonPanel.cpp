#include "views/ComparisonPanel.h"

#include "model/SelectionAtFrame.h"
#include "model/data/Error.h"
#include "model/io/AtomicFileWriter.h"
#include "model/io/ComparisonCsv.h"
#include "views/ComparisonFramesModel.h"
#include "views/ComparisonMatchesModel.h"
#include "views/ComparisonSetupEditor.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::views {
namespace {

void styleTable(QTableView& table) {
    table.setSelectionBehavior(QAbstractItemView::SelectRows);
    table.setAlternatingRowColors(true);
    table.setWordWrap(false);
    table.verticalHeader()->hide();
    table.verticalHeader()->setDefaultSectionSize(table.fontMetrics().height() + 6);
    table.horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table.horizontalHeader()->setStretchLastSection(true);
    table.horizontalHeader()->setHighlightSections(false);
    // The dock shares its height with the Log's tab: it must not make the window taller.
    table.setMinimumHeight(2 * table.verticalHeader()->defaultSectionSize());
}

// A titled column of the panel.
QGroupBox* section(const QString& title, QWidget* parent) {
    auto* box = new QGroupBox(title, parent);
    box->setFlat(true);
    return box;
}

} // namespace

ComparisonPanel::ComparisonPanel(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), editor_(new ComparisonSetupEditor(workbench, this)),
      frames_(new ComparisonFramesModel(this)), matches_(new ComparisonMatchesModel(this)),
      matchesProxy_(new QSortFilterProxyModel(this)), framesTable_(new QTableView(this)),
      matchesTable_(new QTableView(this)), caption_(new QLabel(this)), emptyHint_(new QLabel(this)),
      matchesCaption_(new QLabel(this)), pairChooser_(new QComboBox(this)),
      exportButton_(new QPushButton(tr("Export CSV…"), this)) {
    framesTable_->setObjectName("comparisonFramesTable");
    framesTable_->setModel(frames_);
    framesTable_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    styleTable(*framesTable_);
    framesTable_->installEventFilter(this);
    framesTable_->setToolTip(tr("Click a row to show its frame; Ctrl+C copies the selected rows"));
    matchesProxy_->setSourceModel(matches_);
    matchesProxy_->setSortRole(ComparisonMatchesModel::ValueRole);
    matchesTable_->setObjectName("comparisonMatchesTable");
    matchesTable_->setModel(matchesProxy_);
    matchesTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    matchesTable_->setSortingEnabled(true);
    matchesTable_->sortByColumn(ComparisonMatchesModel::SharedColumn, Qt::DescendingOrder);
    styleTable(*matchesTable_);
    matchesTable_->setToolTip(tr("Click a row to select its A cluster's track; click its B "
                                 "cluster to select that cluster's track"));

    caption_->setObjectName("comparisonCaption");
    caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    caption_->setWordWrap(true);
    emptyHint_->setObjectName("comparisonEmptyHint");
    emptyHint_->setAlignment(Qt::AlignCenter);
    emptyHint_->setWordWrap(true);
    emptyHint_->setEnabled(false); // greyed, as a placeholder text
    matchesCaption_->setObjectName("comparisonMatchesCaption");
    pairChooser_->setObjectName("comparisonPairChooser");
    pairChooser_->setToolTip(tr("The neighbouring pair of runs whose clusters are matched"));
    exportButton_->setObjectName("comparisonExportButton");
    exportButton_->setToolTip(tr("Write the table as coalesce compare's frames.csv"));

    // Set-up | frames | matches, side by side: the dock is a wide tab under the 3D view.
    auto* setupBox = section(tr("Runs compared"), this);
    auto* setupLayout = new QVBoxLayout(setupBox);
    setupLayout->setContentsMargins(2, 2, 2, 2);
    setupLayout->setSpacing(3);
    setupLayout->addWidget(editor_);
    auto* framesBox = section(tr("Frames"), this);
    auto* framesHeader = new QHBoxLayout;
    framesHeader->addWidget(caption_, 1);
    framesHeader->addWidget(exportButton_);
    auto* framesLayout = new QVBoxLayout(framesBox);
    framesLayout->setContentsMargins(2, 2, 2, 2);
    framesLayout->setSpacing(3);
    framesLayout->addLayout(framesHeader);
    framesLayout->addWidget(framesTable_, 1);
    framesLayout->addWidget(emptyHint_, 1);
    auto* matchesBox = section(tr("Matched clusters"), this);
    auto* matchesHeader = new QHBoxLayout;
    matchesHeader->addWidget(matchesCaption_, 1);
    matchesHeader->addWidget(pairChooser_);
    auto* matchesLayout = new QVBoxLayout(matchesBox);
    matchesLayout->setContentsMargins(2, 2, 2, 2);
    matchesLayout->setSpacing(3);
    matchesLayout->addLayout(matchesHeader);
    matchesLayout->addWidget(matchesTable_, 1);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(setupBox);
    splitter->addWidget(framesBox);
    splitter->addWidget(matchesBox);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 5);
    splitter->setStretchFactor(2, 3);
    splitter->setSizes({220, 560, 340});
    splitter->setChildrenCollapsible(false);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(splitter);

    connect(editor_, &ComparisonSetupEditor::setupEdited, this, &ComparisonPanel::setupEdited);
    connect(framesTable_, &QTableView::clicked, this, [this](const QModelIndex& index) {
        if (index.isValid())
            Q_EMIT frameRequested(frames_->frameOfRow(index.row()));
    });
    connect(matchesTable_, &QTableView::clicked, this, &ComparisonPanel::onMatchClicked);
    connect(pairChooser_, &QComboBox::activated, this,
            [this](int index) { setShownPair(std::size_t(std::max(index, 0))); });
    connect(exportButton_, &QPushButton::clicked, this, &ComparisonPanel::askForExport);
    connect(&workbench_, &model::Workbench::currentFrameChanged, this,
            &ComparisonPanel::showCurrentFrame);
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this,
            &ComparisonPanel::showCurrentFrame);
    connect(&workbench_, &model::Workbench::selectionChanged, this,
            &ComparisonPanel::showSelection);
    setComparison(model::kNoDataSet, {}, nullptr);
}

QString ComparisonPanel::runName(std::size_t position) const {
    return comparison_ && position < comparison_->runNames.size()
               ? QString::fromStdString(comparison_->runNames[position])
               : QString();
}

void ComparisonPanel::setComparison(model::DataSetId dataSet,
                                    const std::vector<model::ClusterRunId>& runs,
                                    std::shared_ptr<const model::RunComparison> comparison) {
    dataSet_ = dataSet;
    runs_ = comparison ? runs : std::vector<model::ClusterRunId>{};
    comparison_ = std::move(comparison);
    frames_->show(comparison_);
    pairChooser_->clear();
    if (comparison_)
        for (std::size_t k = 0; k < comparison_->pairCount(); ++k)
            pairChooser_->addItem(tr("%1 ↔ %2").arg(runName(k), runName(k + 1)));
    pairChooser_->setVisible(pairChooser_->count() > 1);
    pair_ = std::min(pair_, comparison_ ? comparison_->pairCount() - 1 : 0);
    pairChooser_->setCurrentIndex(int(pair_));
    exportButton_->setEnabled(comparison_ != nullptr);
    syncCaption();
    showCurrentFrame();
}

void ComparisonPanel::setComputing(bool computing) {
    computing_ = computing;
    syncCaption();
}

void ComparisonPanel::setShownPair(std::size_t pair) {
    if (!comparison_ || pair >= comparison_->pairCount() || pair == pair_)
        return;
    pair_ = pair;
    pairChooser_->setCurrentIndex(int(pair));
    showMatches();
}

void ComparisonPanel::syncCaption() {
    const bool rows = frames_->rowCount() > 0;
    framesTable_->setVisible(rows);
    emptyHint_->setVisible(!rows);
    if (computing_ && !rows)
        emptyHint_->setText(tr("Comparing the runs frame by frame…"));
    else if (!comparison_)
        emptyHint_->setText(workbench_.clusterRuns(workbench_.currentDataSetId()).size() < 2
                                ? tr("Compute two cluster runs or more to compare them.")
                                : tr("Check two runs or more to compare them frame by frame."));
    else
        emptyHint_->setText(tr("The runs share no frame."));
    if (!comparison_) {
        caption_->setText(computing_ ? tr("Comparing…") : QString());
        return;
    }
    QStringList parts;
    if (rows && comparison_->pairCount() > 0) {
        const auto [low, high] = std::ranges::minmax(
            comparison_->frames, {}, [](const auto& f) { return f.adjustedRandIndex.front(); });
        parts << tr("ARI %1–%2: %3 to %4")
                     .arg(runName(0), runName(1))
                     .arg(low.adjustedRandIndex.front(), 0, 'f', 3)
                     .arg(high.adjustedRandIndex.front(), 0, 'f', 3);
    }
    parts << (comparison_->frames.size() == 1 ? tr("1 frame")
                                              : tr("%1 frames").arg(comparison_->frames.size()));
    if (computing_)
        parts << tr("updating…");
    caption_->setText(parts.join(QStringLiteral("  ·  ")));
}

void ComparisonPanel::showCurrentFrame() {
    const bool ours = dataSet_ == workbench_.currentDataSetId();
    const std::optional<std::size_t> frame =
        ours ? std::optional<std::size_t>(workbench_.currentFrameIndex()) : std::nullopt;
    frames_->setCurrentFrame(frame);
    if (frame)
        if (const int row = frames_->rowOfFrame(*frame); row >= 0)
            framesTable_->scrollTo(frames_->index(row, 0));
    showMatches();
}

void ComparisonPanel::showMatches() {
    const std::size_t frame = workbench_.currentFrameIndex();
    matches_->show(dataSet_ == workbench_.currentDataSetId() ? comparison_ : nullptr, pair_, frame,
                   runName(pair_), runName(pair_ + 1));
    if (!comparison_)
        matchesCaption_->clear();
    else if (comparison_->ofFrame(frame) == nullptr)
        matchesCaption_->setText(tr("Frame %1 is not compared").arg(frame));
    else
        matchesCaption_->setText(tr("Frame %1 · %2 ↔ %3 · %4 matches")
                                     .arg(frame)
                                     .arg(runName(pair_), runName(pair_ + 1))
                                     .arg(matches_->rowCount()));
    showSelection();
}

void ComparisonPanel::showSelection() {
    const model::Selection& selection = workbench_.selection();
    const model::FrameComparison* row =
        comparison_ ? comparison_->ofFrame(workbench_.currentFrameIndex()) : nullptr;
    if (!row || selection.isEmpty() || selection.dataSet != dataSet_ || pair_ + 1 >= runs_.size()) {
        matches_->setOverlap({}, {});
        return;
    }
    const auto selectionRun = workbench_.clusterRun(selection.run);
    std::vector<double> overlap[2];
    for (std::size_t side = 0; side < 2; ++side) {
        const model::ClusterRunId id = runs_[pair_ + side];
        const auto run = workbench_.clusterRun(id);
        if (!run)
            continue;
        if (const auto frame = run->frameOfTimestep(row->timestep))
            overlap[side] = model::selectionAtFrame(selection, selectionRun.get(), id, *run, *frame)
                                .clusterOverlap;
    }
    matches_->setOverlap(std::move(overlap[0]), std::move(overlap[1]));
}

void ComparisonPanel::onMatchClicked(const QModelIndex& index) {
    const model::FrameComparison* row =
        comparison_ ? comparison_->ofFrame(workbench_.currentFrameIndex()) : nullptr;
    if (!index.isValid() || !row || pair_ + 1 >= runs_.size())
        return;
    const model::ClusterMatch& match =
        matches_->matchOfRow(matchesProxy_->mapToSource(index).row());
    const bool sideB = index.column() == ComparisonMatchesModel::ClusterBColumn;
    const model::ClusterRunId id = runs_[pair_ + (sideB ? 1 : 0)];
    const auto run = workbench_.clusterRun(id);
    const auto frame = run ? run->frameOfTimestep(row->timestep) : std::nullopt;
    if (!frame)
        return;
    const std::uint32_t cluster = sideB ? match.clusterB : match.clusterA;
    try {
        Q_EMIT selectionRequested(model::Selection::ofTracks(
            dataSet_, id, *run, {run->tracks().trackOf(*frame, cluster)}));
    } catch (const model::Error& error) {
        Q_EMIT failed(QString::fromStdString(error.what()));
    }
}

QString ComparisonPanel::selectedFramesAsTsv() const {
    QList<int> rows;
    for (const QModelIndex& index : framesTable_->selectionModel()->selectedRows())
        rows << index.row();
    std::sort(rows.begin(), rows.end());
    return frames_->toTsv(rows);
}

bool ComparisonPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == framesTable_ && event->type() == QEvent::KeyPress &&
        static_cast<QKeyEvent*>(event)->matches(QKeySequence::Copy)) {
        if (framesTable_->selectionModel()->hasSelection())
            QApplication::clipboard()->setText(selectedFramesAsTsv());
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

bool ComparisonPanel::exportFramesCsv(const QString& path) {
    if (!comparison_) {
        Q_EMIT failed(tr("There is no comparison to export: check two runs or more."));
        return false;
    }
    try {
        const std::string text = model::io::framesCsv(*comparison_);
        model::io::AtomicFileWriter writer(path.toStdString());
        writer.append(text.data(), text.size());
        writer.commit();
    } catch (const model::Error& error) {
        Q_EMIT failed(QString::fromStdString(error.what()));
        return false;
    }
    Q_EMIT exported(
        tr("Exported the comparison of %1 frames to %2").arg(comparison_->frames.size()).arg(path));
    return true;
}

void ComparisonPanel::askForExport() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Comparison"), QStringLiteral("frames.csv"), tr("CSV files (*.csv)"));
    if (!path.isEmpty())
        exportFramesCsv(path);
}

} // namespace coalesce::views

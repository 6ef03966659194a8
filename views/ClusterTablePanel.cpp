#include "views/ClusterTablePanel.h"

#include "views/ClusterTableModel.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QScopedValueRollback>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::views {

ClusterTablePanel::ClusterTablePanel(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), model_(new ClusterTableModel(this)),
      proxy_(new QSortFilterProxyModel(this)), table_(new QTableView(this)),
      caption_(new QLabel(this)), emptyHint_(new QLabel(this)),
      copyAction_(new QAction(tr("&Copy Rows as CSV"), this)),
      selectTracksAction_(new QAction(tr("Select &Tracks of These Clusters"), this)) {
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(ClusterTableModel::SortRole); // numbers, not their display text

    table_->setObjectName("clusterTable");
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->sortByColumn(ClusterTableModel::SizeColumn, Qt::DescendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->setAlternatingRowColors(true);
    table_->setWordWrap(false);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);

    copyAction_->setObjectName("copyClusterRowsAction");
    copyAction_->setShortcut(QKeySequence::Copy);
    copyAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(copyAction_, &QAction::triggered, this, &ClusterTablePanel::copySelectedRows);
    table_->addAction(copyAction_); // its context menu; the key goes through eventFilter()
    table_->installEventFilter(this);
    selectTracksAction_->setObjectName("selectClusterTracksAction");
    selectTracksAction_->setStatusTip(
        tr("Select the tracks of the selected clusters: the selection follows them through time"));
    connect(selectTracksAction_, &QAction::triggered, this, &ClusterTablePanel::selectTracksOfRows);
    table_->addAction(selectTracksAction_);
    table_->setContextMenuPolicy(Qt::ActionsContextMenu);
    table_->setMouseTracking(true); // resting on a row brushes its cluster
    table_->viewport()->installEventFilter(this);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &ClusterTablePanel::onRowsSelected);

    caption_->setObjectName("clusterTableCaption");
    caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    emptyHint_->setObjectName("clusterTableEmptyHint");
    emptyHint_->setAlignment(Qt::AlignCenter);
    emptyHint_->setWordWrap(true);
    emptyHint_->setEnabled(false); // greyed, as a placeholder text

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(caption_);
    layout->addWidget(table_, 1);
    layout->addWidget(emptyHint_, 1);

    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this,
            &ClusterTablePanel::sync);
    connect(&workbench_, &model::Workbench::shownFrameChanged, this, &ClusterTablePanel::sync);
    connect(&workbench_, &model::Workbench::selectionChanged, this,
            &ClusterTablePanel::showSelection);
    connect(&workbench_, &model::Workbench::hoverChanged, this, &ClusterTablePanel::showHover);
    // A Track selection follows its tracks only while their run is there.
    for (const auto signal :
         {&model::Workbench::clusterRunAdded, &model::Workbench::clusterRunRemoved})
        connect(&workbench_, signal, this, [this] {
            showSelection();
            showHover();
        });
    sync();
}

void ClusterTablePanel::sync() {
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto run = workbench_.clusterRun(active);
    const std::optional<std::size_t> runFrame = workbench_.shownFrameOfRun(active);
    {
        // A reset of the rows is no selection of the user's.
        const QScopedValueRollback guard(showingSelection_, true);
        model_->show(run, runFrame);
    }

    const int rows = model_->rowCount();
    caption_->setVisible(run != nullptr);
    if (run) {
        const QString title = QString::fromStdString(run->info().title);
        const QString count = rows == 1 ? tr("1 cluster") : tr("%1 clusters").arg(rows);
        caption_->setText(runFrame ? tr("%1 · frame %2 · step %3 · %4")
                                         .arg(title)
                                         .arg(*runFrame)
                                         .arg(run->timesteps()[*runFrame])
                                         .arg(count)
                                   : title);
        caption_->setToolTip(QString::fromStdString(run->info().spec()));
    }
    table_->setVisible(rows > 0);
    emptyHint_->setVisible(rows == 0);
    emptyHint_->setText(model_->emptyMessage());
    copyAction_->setEnabled(rows > 0);
    showSelection();
    showHover();
}

model::SelectionAtFrame ClusterTablePanel::shownAtFrame(const model::Selection& selection) const {
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto& run = model_->run();
    if (!run || !model_->frame() || selection.isEmpty() ||
        selection.dataSet != workbench_.dataSetOfClusterRun(active))
        return {};
    return model::selectionAtFrame(selection, workbench_.clusterRun(selection.run).get(), active,
                                   *run, *model_->frame());
}

void ClusterTablePanel::showSelection() {
    const model::Selection& selection = workbench_.selection();
    const model::SelectionAtFrame shown = shownAtFrame(selection);
    model_->setOverlap(selection.isOfRun(workbench_.activeClusterRun()) ? std::vector<double>{}
                                                                        : shown.clusterOverlap);
    QItemSelection rows;
    for (const std::uint32_t cluster : shown.selectedClusters)
        if (const int row = model_->rowOfCluster(cluster); row >= 0)
            rows.select(
                proxy_->mapFromSource(model_->index(row, 0)),
                proxy_->mapFromSource(model_->index(row, ClusterTableModel::ColumnCount - 1)));
    QItemSelectionModel& selectionModel = *table_->selectionModel();
    {
        const QScopedValueRollback guard(showingSelection_, true);
        selectionModel.select(rows, QItemSelectionModel::ClearAndSelect);
    }
    if (!rows.isEmpty()) {
        // Where a Shift+click extends from, and in sight (an ellipsoid picked in 3D).
        const QModelIndex first = proxy_->index(
            std::min_element(rows.begin(), rows.end(),
                             [](const QItemSelectionRange& a, const QItemSelectionRange& b) {
                                 return a.top() < b.top();
                             })
                ->top(),
            0);
        selectionModel.setCurrentIndex(first, QItemSelectionModel::NoUpdate);
        table_->scrollTo(first);
    }
    selectTracksAction_->setEnabled(!rows.isEmpty());
}

void ClusterTablePanel::showHover() {
    model_->setBrushedClusters(shownAtFrame(workbench_.hover()).clustersHoldingAny());
}

std::vector<std::uint32_t> ClusterTablePanel::selectedClusters() const {
    std::vector<std::uint32_t> clusters;
    for (const QModelIndex& index : table_->selectionModel()->selectedRows())
        clusters.push_back(model_->clusterOfRow(proxy_->mapToSource(index).row()));
    std::sort(clusters.begin(), clusters.end());
    return clusters;
}

void ClusterTablePanel::onRowsSelected() {
    selectTracksAction_->setEnabled(table_->selectionModel()->hasSelection());
    const auto& run = model_->run();
    if (showingSelection_ || !run || !model_->frame())
        return;
    // Rows that show what is selected already (re-sorted, say) ask for nothing: a Track
    // selection stays one.
    std::vector<std::uint32_t> clusters = selectedClusters();
    if (clusters == shownAtFrame(workbench_.selection()).selectedClusters)
        return;
    const model::ClusterRunId active = workbench_.activeClusterRun();
    Q_EMIT selectionRequested(model::Selection::ofClusters(workbench_.dataSetOfClusterRun(active),
                                                           active, *run, *model_->frame(),
                                                           std::move(clusters)));
}

void ClusterTablePanel::selectTracksOfRows() {
    const auto& run = model_->run();
    if (!run || !model_->frame())
        return;
    std::vector<std::uint32_t> tracks;
    for (const std::uint32_t cluster : selectedClusters())
        tracks.push_back(run->tracks().trackOf(*model_->frame(), cluster));
    if (tracks.empty())
        return;
    const model::ClusterRunId active = workbench_.activeClusterRun();
    Q_EMIT selectionRequested(model::Selection::ofTracks(workbench_.dataSetOfClusterRun(active),
                                                         active, *run, std::move(tracks)));
}

void ClusterTablePanel::hoverRow(const QModelIndex& index) {
    const auto& run = model_->run();
    std::optional<HoveredRow> row;
    if (index.isValid() && run && model_->frame())
        row = HoveredRow{workbench_.activeClusterRun(), *model_->frame(),
                         model_->clusterOfRow(proxy_->mapToSource(index).row())};
    if (row == hoveredRow_)
        return;
    hoveredRow_ = row;
    workbench_.setHover(row ? model::Selection::ofClusters(workbench_.dataSetOfClusterRun(row->run),
                                                           row->run, *run, row->frame,
                                                           {row->cluster})
                            : model::Selection{});
}

bool ClusterTablePanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == table_ && event->type() == QEvent::KeyPress &&
        static_cast<QKeyEvent*>(event)->matches(QKeySequence::Copy)) {
        copySelectedRows();
        return true;
    }
    if (watched == table_->viewport()) {
        if (event->type() == QEvent::MouseMove)
            hoverRow(table_->indexAt(static_cast<QMouseEvent*>(event)->position().toPoint()));
        else if (event->type() == QEvent::Leave)
            hoverRow({});
    }
    return QWidget::eventFilter(watched, event);
}

QString ClusterTablePanel::selectedRowsAsCsv() const {
    QModelIndexList selected = table_->selectionModel()->selectedRows();
    std::sort(selected.begin(), selected.end(),
              [](const QModelIndex& a, const QModelIndex& b) { return a.row() < b.row(); });
    QList<int> rows;
    for (const QModelIndex& index : selected)
        rows << proxy_->mapToSource(index).row();
    return model_->toCsv(rows);
}

void ClusterTablePanel::copySelectedRows() const {
    if (table_->selectionModel()->hasSelection())
        QApplication::clipboard()->setText(selectedRowsAsCsv());
}

} // namespace coalesce::views

#include "views/ClusterTablePanel.h"

#include "views/ClusterTableModel.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QLabel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::views {

ClusterTablePanel::ClusterTablePanel(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), model_(new ClusterTableModel(this)),
      proxy_(new QSortFilterProxyModel(this)), table_(new QTableView(this)),
      caption_(new QLabel(this)), emptyHint_(new QLabel(this)),
      copyAction_(new QAction(tr("&Copy Rows as CSV"), this)) {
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
    table_->setContextMenuPolicy(Qt::ActionsContextMenu);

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
    sync();
}

void ClusterTablePanel::sync() {
    const auto run = workbench_.clusterRun(workbench_.activeClusterRun());
    const auto frame = workbench_.shownFrame();
    std::optional<std::size_t> runFrame;
    if (run && frame)
        runFrame = run->frameOfTimestep(frame->timestep);
    model_->show(run, runFrame);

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
}

bool ClusterTablePanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == table_ && event->type() == QEvent::KeyPress &&
        static_cast<QKeyEvent*>(event)->matches(QKeySequence::Copy)) {
        copySelectedRows();
        return true;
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

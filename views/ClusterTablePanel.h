#pragma once
// The "Clusters" panel: one row per cluster of the Workbench's active run at the shown
// frame (ClusterTableModel behind a numeric sort proxy, largest first), a caption naming run
// and frame, an empty-state hint, and Ctrl+C copying the selected rows as CSV. Reads the
// Workbench, writes nothing back. GUI thread only; the Workbench must outlive the panel.

#include "model/Workbench.h"

#include <QWidget>

class QAction;
class QLabel;
class QSortFilterProxyModel;
class QTableView;

namespace coalesce::views {

class ClusterTableModel;

class ClusterTablePanel : public QWidget {
    Q_OBJECT

public:
    explicit ClusterTablePanel(model::Workbench& workbench, QWidget* parent = nullptr);

    const ClusterTableModel& clusterModel() const { return *model_; }
    // The selected rows, in the table's (sorted) order, as ClusterTableModel::toCsv gives.
    QString selectedRowsAsCsv() const;
    // Puts selectedRowsAsCsv() on the clipboard (Ctrl+C in the table).
    void copySelectedRows() const;

protected:
    // QTableView copies only its current cell on Ctrl+C: take the key first.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void sync();

    model::Workbench& workbench_;
    ClusterTableModel* model_;
    QSortFilterProxyModel* proxy_;
    QTableView* table_;
    QLabel* caption_;
    QLabel* emptyHint_;
    QAction* copyAction_;
};

} // namespace coalesce::views

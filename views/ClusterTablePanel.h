#pragma once
// The "Clusters" panel: one row per cluster of the Workbench's active run at the shown
// frame (ClusterTableModel behind a numeric sort proxy, largest first), a caption naming run
// and frame, an empty-state hint, and Ctrl+C copying the selected rows as CSV.
//
// It shows the Workbench's selection and hover brush as model/SelectionAtFrame.h defines them
// (ARCHITECTURE.md §2): the selected clusters' rows are selected, each row is shaded by its
// overlap with a selection made in another run or of particles, and the rows of the clusters
// holding hovered molecules are highlighted. Selecting rows (click, Ctrl, Shift) asks for a
// Cluster selection, "Select Tracks" for a Track selection of the rows' tracks
// (selectionRequested(): the window makes the edit, undoable); rows selected to show the
// Workbench's selection never ask again. Resting the mouse on a row brushes its cluster
// (Workbench::setHover, no edit). GUI thread only; the Workbench must outlive the panel.

#include "model/Selection.h"
#include "model/SelectionAtFrame.h"
#include "model/Workbench.h"

#include <QWidget>
#include <cstdint>
#include <optional>

class QAction;
class QLabel;
class QModelIndex;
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

Q_SIGNALS:
    // The user selected rows (none: cleared) or asked for their tracks.
    void selectionRequested(const coalesce::model::Selection& selection);

protected:
    // QTableView copies only its current cell on Ctrl+C: take the key first. The mouse over
    // the rows brushes their clusters.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void sync(); // the active run at the shown frame, then what it shows of the Workbench
    // The Workbench's selection as selected rows and shades, its hover as highlighted rows.
    void showSelection();
    void showHover();
    // `selection` at the shown run frame; empty without one, or for another data set's.
    model::SelectionAtFrame shownAtFrame(const model::Selection& selection) const;
    void onRowsSelected();
    void selectTracksOfRows();
    // The clusters (ascending) of the selected rows.
    std::vector<std::uint32_t> selectedClusters() const;
    // The mouse rests on the row at `index` of the table (invalid: on none).
    void hoverRow(const QModelIndex& index);

    model::Workbench& workbench_;
    ClusterTableModel* model_;
    QSortFilterProxyModel* proxy_;
    QTableView* table_;
    QLabel* caption_;
    QLabel* emptyHint_;
    QAction* copyAction_;
    QAction* selectTracksAction_;
    bool showingSelection_ = false; // rows are selected to show the Workbench's selection
    // The cluster whose row the mouse rests on, as this panel brushed it.
    struct HoveredRow {
        model::ClusterRunId run;
        std::size_t frame;
        std::uint32_t cluster;
        bool operator==(const HoveredRow&) const = default;
    };
    std::optional<HoveredRow> hoveredRow_;
};

} // namespace coalesce::views

#pragma once
// The clusters of one frame of a cluster run as table rows (cluster, track, size, growth,
// mass, centre, Rg, ellipsoid semi-axes), for a QTableView behind a QSortFilterProxyModel.
// Knows nothing of the Workbench: the owner calls show(). GUI thread; keeps the run alive.
// Lengths in the trajectory's length unit (σ in LJ units), masses in its mass unit.

#include "model/data/ClusterRun.h"

#include <QAbstractTableModel>
#include <QList>
#include <QString>
#include <memory>
#include <optional>

namespace coalesce::views {

class ClusterTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        ClusterColumn,
        TrackColumn,
        SizeColumn,
        GrowthColumn,
        MassColumn,
        CentreXColumn,
        CentreYColumn,
        CentreZColumn,
        GyrationRadiusColumn,
        SemiAxisAColumn,
        SemiAxisBColumn,
        SemiAxisCColumn,
        ColumnCount
    };
    // A number per cell for sorting (display texts such as "+3" or "new" are not); growth
    // at birth sorts as the whole size, grown from nothing.
    static constexpr int SortRole = Qt::UserRole;

    explicit ClusterTableModel(QObject* parent = nullptr);

    // The clusters of `run` at its frame `frame`; nullptr or nullopt: no rows, and
    // emptyMessage() says why. Showing what is shown already keeps the rows (and selection).
    void show(std::shared_ptr<const model::ClusterRun> run, std::optional<std::size_t> frame);
    const std::shared_ptr<const model::ClusterRun>& run() const { return run_; }
    std::optional<std::size_t> frame() const { return frame_; }
    // For people, when there are no rows: no run, the frame not in the run, or no clusters.
    QString emptyMessage() const;

    // The given source rows as CSV (header line first, plain numbers, "new" for growth at
    // birth), in the order given.
    QString toCsv(const QList<int>& rows) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    const model::ClusterRecord& record(int row) const;
    std::optional<std::int64_t> growth(int row) const;
    double number(int row, int column) const; // what SortRole gives
    QString text(int row, int column) const;  // what DisplayRole gives

    std::shared_ptr<const model::ClusterRun> run_;
    std::optional<std::size_t> frame_;
};

} // namespace coalesce::views

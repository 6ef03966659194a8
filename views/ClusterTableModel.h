#pragma once
// The clusters of one frame of a cluster run as table rows (cluster, track, size, growth,
// mass, centre, Rg, ellipsoid semi-axes), for a QTableView behind a QSortFilterProxyModel;
// row backgrounds show the hover brush and the overlap with a selection made elsewhere.
// Knows nothing of the Workbench: the owner calls show(). GUI thread; keeps the run alive.
// Lengths in the trajectory's length unit (σ in LJ units), masses in its mass unit.

#include "model/data/ClusterRun.h"

#include <QAbstractTableModel>
#include <QList>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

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
    // The share (0..1) of a selection made elsewhere that the row's cluster holds (see
    // setOverlap()); 0 without shading.
    static constexpr int OverlapRole = Qt::UserRole + 1;

    explicit ClusterTableModel(QObject* parent = nullptr);

    // The clusters of `run` at its frame `frame`; nullptr or nullopt: no rows, and
    // emptyMessage() says why. Showing what is shown already keeps the rows (and selection).
    void show(std::shared_ptr<const model::ClusterRun> run, std::optional<std::size_t> frame);
    const std::shared_ptr<const model::ClusterRun>& run() const { return run_; }
    std::optional<std::size_t> frame() const { return frame_; }
    // For people, when there are no rows: no run, the frame not in the run, or no clusters.
    QString emptyMessage() const;
    // The cluster number of a source row, and the row of a cluster number (-1: none).
    std::uint32_t clusterOfRow(int row) const { return record(row).cluster; }
    int rowOfCluster(std::uint32_t cluster) const;

    // How the rows show a selection made elsewhere (another run, particles): per cluster
    // (index k − 1) the share of its molecules each holds (model/SelectionAtFrame.h), as a
    // background in views::kOverlapColour, more opaque the larger the share, and a tooltip.
    // Empty: no shading. Showing another run or frame clears it, as it clears the brush.
    void setOverlap(std::vector<double> perCluster);
    // The clusters (ascending) the hover brush marks: their rows in views::kHoverColour.
    void setBrushedClusters(std::vector<std::uint32_t> clusters);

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

    // The background of a row: brushed, shaded by its overlap, or none.
    QVariant background(int row) const;
    double overlap(int row) const;
    // Tells the views that the rows' backgrounds changed.
    void backgroundsChanged();

    std::shared_ptr<const model::ClusterRun> run_;
    std::optional<std::size_t> frame_;
    std::vector<double> overlap_;
    std::vector<std::uint32_t> brushed_;
};

} // namespace coalesce::views

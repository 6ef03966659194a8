#pragma once
// The comparison table's rows (ARCHITECTURE.md §7): one per frame of a model::RunComparison —
// frame, timestep, each compared run's clusters, each run's largest cluster, the adjusted Rand
// index of each neighbouring pair — with the current frame's row marked. Knows nothing of the
// Workbench: the owner calls show() and setCurrentFrame(). GUI thread; keeps the comparison
// alive.

#include "model/data/RunComparison.h"

#include <QAbstractTableModel>
#include <QList>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

namespace coalesce::views {

class ComparisonFramesModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int FrameColumn = 0;
    static constexpr int TimestepColumn = 1;
    static constexpr int FirstClustersColumn = 2;
    // The number a cell shows, as a double, for tests and sorting.
    static constexpr int ValueRole = Qt::UserRole;

    explicit ComparisonFramesModel(QObject* parent = nullptr);

    // The rows of `comparison` (nullptr: none), the runs named as people read them.
    void show(std::shared_ptr<const model::RunComparison> comparison);
    const std::shared_ptr<const model::RunComparison>& comparison() const { return comparison_; }
    // The row of frame `frame` is marked (bold, tinted); nullopt: none.
    void setCurrentFrame(std::optional<std::size_t> frame);
    // The row of `frame`, or -1 when it has none.
    int rowOfFrame(std::size_t frame) const;
    std::size_t frameOfRow(int row) const;
    int largestColumn(std::size_t run) const;
    int ariColumn(std::size_t pair) const;

    // The given rows, header line first, tab-separated, in the order given.
    QString toTsv(const QList<int>& rows) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    std::size_t runCount() const;
    double value(int row, int column) const;
    QString text(int row, int column) const;

    std::shared_ptr<const model::RunComparison> comparison_;
    QStringList headers_;
    QStringList csvColumns_; // the CSV export's names, as tooltips
    std::optional<std::size_t> currentFrame_;
};

} // namespace coalesce::views

#pragma once
// The matched clusters of one frame between two neighbouring compared runs (ARCHITECTURE.md §7):
// one row per pair of clusters sharing molecules — A cluster, B cluster, shared molecules,
// Jaccard — shaded by how much of the current selection the pair's clusters hold. Knows nothing
// of the Workbench: the owner calls show() and setOverlap(). GUI thread; keeps the comparison
// alive.

#include "model/data/RunComparison.h"

#include <QAbstractTableModel>
#include <QString>
#include <memory>
#include <vector>

namespace coalesce::views {

class ComparisonMatchesModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { ClusterAColumn, ClusterBColumn, SharedColumn, JaccardColumn, ColumnCount };
    // A number per cell, for sorting (a proxy's sort role) and tests.
    static constexpr int ValueRole = Qt::UserRole;
    // The row's share (0..1) of the selection: see setOverlap(); 0 without shading.
    static constexpr int OverlapRole = Qt::UserRole + 1;

    explicit ComparisonMatchesModel(QObject* parent = nullptr);

    // The matches of pair `pair` (runs pair, pair + 1) at `frame` of `comparison`; no rows
    // where it has none. Clears the shading.
    void show(std::shared_ptr<const model::RunComparison> comparison, std::size_t pair,
              std::size_t frame, QString nameA, QString nameB);
    const model::ClusterMatch& matchOfRow(int row) const { return matches()[std::size_t(row)]; }
    // How much of the selection clusters of A (overlapA[k − 1]) and of B hold
    // (model/SelectionAtFrame.h); a row shows the larger of its two, in views::kOverlapColour.
    // Empty: no shading.
    void setOverlap(std::vector<double> overlapA, std::vector<double> overlapB);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    const std::vector<model::ClusterMatch>& matches() const;
    double overlap(int row) const;
    double value(int row, int column) const;

    std::shared_ptr<const model::RunComparison> comparison_;
    const model::FrameComparison* frame_ = nullptr; // in comparison_
    std::size_t pair_ = 0;
    QString nameA_, nameB_;
    std::vector<double> overlapA_, overlapB_;
};

} // namespace coalesce::views

#include "views/ComparisonMatchesModel.h"

#include "views/HighlightColours.h"

#include <QBrush>
#include <algorithm>

namespace coalesce::views {
namespace {

double shareOf(const std::vector<double>& overlap, std::uint32_t cluster) {
    return cluster >= 1 && cluster <= overlap.size() ? overlap[cluster - 1] : 0.0;
}

} // namespace

ComparisonMatchesModel::ComparisonMatchesModel(QObject* parent) : QAbstractTableModel(parent) {}

void ComparisonMatchesModel::show(std::shared_ptr<const model::RunComparison> comparison,
                                  std::size_t pair, std::size_t frame, QString nameA,
                                  QString nameB) {
    beginResetModel();
    comparison_ = std::move(comparison);
    frame_ = comparison_ ? comparison_->ofFrame(frame) : nullptr;
    pair_ = pair;
    nameA_ = std::move(nameA);
    nameB_ = std::move(nameB);
    overlapA_.clear();
    overlapB_.clear();
    endResetModel();
}

const std::vector<model::ClusterMatch>& ComparisonMatchesModel::matches() const {
    static const std::vector<model::ClusterMatch> none;
    return frame_ && pair_ < frame_->matches.size() ? frame_->matches[pair_] : none;
}

void ComparisonMatchesModel::setOverlap(std::vector<double> overlapA,
                                        std::vector<double> overlapB) {
    overlapA_ = std::move(overlapA);
    overlapB_ = std::move(overlapB);
    if (rowCount() > 0)
        Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1),
                           {Qt::BackgroundRole, Qt::ToolTipRole, OverlapRole});
}

double ComparisonMatchesModel::overlap(int row) const {
    const model::ClusterMatch& m = matchOfRow(row);
    return std::max(shareOf(overlapA_, m.clusterA), shareOf(overlapB_, m.clusterB));
}

int ComparisonMatchesModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(matches().size());
}

int ComparisonMatchesModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

double ComparisonMatchesModel::value(int row, int column) const {
    const model::ClusterMatch& m = matchOfRow(row);
    switch (column) {
    case ClusterAColumn:
        return m.clusterA;
    case ClusterBColumn:
        return m.clusterB;
    case SharedColumn:
        return double(m.shared);
    default:
        return m.jaccard;
    }
}

QVariant ComparisonMatchesModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const int row = index.row();
    switch (role) {
    case Qt::DisplayRole:
        return index.column() == JaccardColumn
                   ? QString::number(value(row, JaccardColumn), 'f', 3)
                   : QString::number(std::uint64_t(value(row, index.column())));
    case ValueRole:
        return value(row, index.column());
    case OverlapRole:
        return overlap(row);
    case Qt::TextAlignmentRole:
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::BackgroundRole:
        if (const double share = overlap(row); share > 0.0) {
            QColor colour = kOverlapColour;
            colour.setAlphaF(float(0.15 + 0.65 * share));
            return QBrush(colour);
        }
        return {};
    case Qt::ToolTipRole:
        if (const double share = overlap(row); share > 0.0)
            return tr("Holds %1 % of the selection").arg(100.0 * share, 0, 'f', 0);
        return {};
    default:
        return {};
    }
}

QVariant ComparisonMatchesModel::headerData(int section, Qt::Orientation orientation,
                                            int role) const {
    if (orientation != Qt::Horizontal || (role != Qt::DisplayRole && role != Qt::ToolTipRole))
        return QAbstractTableModel::headerData(section, orientation, role);
    const bool tip = role == Qt::ToolTipRole;
    switch (section) {
    case ClusterAColumn:
        return tip ? tr("The cluster of run %1").arg(nameA_) : nameA_;
    case ClusterBColumn:
        return tip ? tr("The cluster of run %1").arg(nameB_) : nameB_;
    case SharedColumn:
        return tip ? tr("Molecules in both clusters") : tr("Shared");
    case JaccardColumn:
        return tip ? tr("Shared molecules over the molecules in either cluster") : tr("Jaccard");
    default:
        return {};
    }
}

} // namespace coalesce::views

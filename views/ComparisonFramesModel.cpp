#include "views/ComparisonFramesModel.h"

#include "model/io/ComparisonCsv.h"

#include <QBrush>
#include <QFont>
#include <QPalette>
#include <algorithm>

namespace coalesce::views {

ComparisonFramesModel::ComparisonFramesModel(QObject* parent) : QAbstractTableModel(parent) {}

void ComparisonFramesModel::show(std::shared_ptr<const model::RunComparison> comparison) {
    beginResetModel();
    comparison_ = std::move(comparison);
    headers_ = {tr("Frame"), tr("Timestep")};
    csvColumns_.clear();
    if (comparison_) {
        const auto& names = comparison_->runNames;
        for (const QString& quantity : {tr("Clusters %1"), tr("Largest %1")})
            for (const std::string& name : names)
                headers_ << quantity.arg(QString::fromStdString(name));
        for (std::size_t k = 0; k + 1 < names.size(); ++k)
            headers_ << tr("ARI %1–%2")
                            .arg(QString::fromStdString(names[k]),
                                 QString::fromStdString(names[k + 1]));
        for (const std::string& column : model::io::comparisonFrameColumns(names.size()))
            csvColumns_ << QString::fromStdString(column);
    }
    endResetModel();
}

void ComparisonFramesModel::setCurrentFrame(std::optional<std::size_t> frame) {
    if (frame == currentFrame_)
        return;
    const int before = currentFrame_ ? rowOfFrame(*currentFrame_) : -1;
    currentFrame_ = frame;
    const int after = frame ? rowOfFrame(*frame) : -1;
    for (const int row : {before, after})
        if (row >= 0)
            Q_EMIT dataChanged(index(row, 0), index(row, columnCount() - 1),
                               {Qt::FontRole, Qt::BackgroundRole});
}

int ComparisonFramesModel::rowOfFrame(std::size_t frame) const {
    if (!comparison_)
        return -1;
    const model::FrameComparison* row = comparison_->ofFrame(frame);
    return row ? int(row - comparison_->frames.data()) : -1;
}

std::size_t ComparisonFramesModel::frameOfRow(int row) const {
    return comparison_->frames.at(std::size_t(row)).frame;
}

std::size_t ComparisonFramesModel::runCount() const {
    return comparison_ ? comparison_->runNames.size() : 0;
}

int ComparisonFramesModel::largestColumn(std::size_t run) const {
    return FirstClustersColumn + int(runCount() + run);
}

int ComparisonFramesModel::ariColumn(std::size_t pair) const {
    return FirstClustersColumn + int(2 * runCount() + pair);
}

int ComparisonFramesModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() || !comparison_ ? 0 : int(comparison_->frames.size());
}

int ComparisonFramesModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(headers_.size());
}

double ComparisonFramesModel::value(int row, int column) const {
    const model::FrameComparison& f = comparison_->frames[std::size_t(row)];
    if (column == FrameColumn)
        return double(f.frame);
    if (column == TimestepColumn)
        return double(f.timestep);
    const std::size_t k = std::size_t(column - FirstClustersColumn);
    const std::size_t runs = runCount();
    if (k < runs)
        return double(f.clusters[k]);
    if (k < 2 * runs)
        return double(f.largest[k - runs]);
    return f.adjustedRandIndex[k - 2 * runs];
}

QString ComparisonFramesModel::text(int row, int column) const {
    if (column >= ariColumn(0))
        return QString::number(value(row, column), 'f', 4);
    return QString::number(std::int64_t(value(row, column)));
}

QVariant ComparisonFramesModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !comparison_)
        return {};
    const bool current = currentFrame_ && frameOfRow(index.row()) == *currentFrame_;
    switch (role) {
    case Qt::DisplayRole:
        return text(index.row(), index.column());
    case ValueRole:
        return value(index.row(), index.column());
    case Qt::TextAlignmentRole:
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::FontRole:
        if (current) {
            QFont font;
            font.setBold(true);
            return font;
        }
        return {};
    case Qt::BackgroundRole:
        // The current frame as the diagram's cursor marks it: a blue tint. Elsewhere an index
        // is tinted red the further it is from 1, so frames where the criteria disagree stand
        // out while scrolling.
        if (current)
            return QBrush(QColor(60, 130, 230, 70));
        if (index.column() >= ariColumn(0)) {
            const double disagreement =
                std::clamp(1.0 - value(index.row(), index.column()), 0.0, 1.0);
            return QBrush(QColor(220, 70, 50, int(100 * disagreement)));
        }
        return {};
    default:
        return {};
    }
}

QVariant ComparisonFramesModel::headerData(int section, Qt::Orientation orientation,
                                           int role) const {
    if (orientation != Qt::Horizontal || section < 0 || section >= headers_.size())
        return QAbstractTableModel::headerData(section, orientation, role);
    if (role == Qt::DisplayRole)
        return headers_[section];
    if (role == Qt::ToolTipRole && section < csvColumns_.size())
        return tr("%1 (CSV column %2)").arg(headers_[section], csvColumns_[section]);
    return {};
}

QString ComparisonFramesModel::toTsv(const QList<int>& rows) const {
    QString tsv = headers_.join('\t') + '\n';
    for (const int row : rows) {
        QStringList cells;
        // The index in full, as the CSV export writes it, not as rounded for the eye.
        for (int column = 0; column < columnCount(); ++column)
            cells << (column >= ariColumn(0)
                          ? QString::fromStdString(model::io::csvNumber(value(row, column)))
                          : text(row, column));
        tsv += cells.join('\t') + '\n';
    }
    return tsv;
}

} // namespace coalesce::views

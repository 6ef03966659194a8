#include "views/ClusterTableModel.h"

#include "views/HighlightColours.h"

#include <QBrush>
#include <QStringList>
#include <algorithm>

namespace coalesce::views {
namespace {

constexpr int kDecimals = 3; // of lengths shown; the CSV keeps full precision

struct ColumnText {
    const char* header;
    const char* csv;
    const char* tooltip;
    const char* tooltipArgument = nullptr; // fills the tooltip's %1, translated
};

// The three centre columns and the three semi-axis columns differ only in the axis they name.
constexpr const char* kCentreTooltip =
    QT_TRANSLATE_NOOP("ClusterTableModel", "Centre of mass %1, unwrapped across periodic "
                                           "boundaries, in the trajectory's length unit (σ)");
constexpr const char* kSemiAxisTooltip =
    QT_TRANSLATE_NOOP("ClusterTableModel", "%1 semi-axis of the cluster's PCA ellipsoid, in the "
                                           "trajectory's length unit (σ)");

// Indexed by ClusterTableModel::Column.
constexpr ColumnText kColumns[] = {
    {QT_TRANSLATE_NOOP("ClusterTableModel", "Cluster"), "cluster",
     QT_TRANSLATE_NOOP("ClusterTableModel", "Cluster number in this frame (1 … K); numbers are "
                                            "per frame, the track is the identity over time")},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "Track"), "track",
     QT_TRANSLATE_NOOP("ClusterTableModel",
                       "Track ID: the cluster's identity through the frames (its colour when "
                       "colouring by track)")},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "Size"), "size",
     QT_TRANSLATE_NOOP("ClusterTableModel", "Number of particles (molecules) in the cluster")},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "Growth"), "growth",
     QT_TRANSLATE_NOOP("ClusterTableModel",
                       "Size change since the previous frame of the track (particles); "
                       "\"new\" where the track is born")},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "Mass"), "mass",
     QT_TRANSLATE_NOOP("ClusterTableModel",
                       "Total mass, in the trajectory's mass unit (m in LJ reduced units)")},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "x"), "x", kCentreTooltip, "x"},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "y"), "y", kCentreTooltip, "y"},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "z"), "z", kCentreTooltip, "z"},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "Rg"), "rg",
     QT_TRANSLATE_NOOP("ClusterTableModel",
                       "Radius of gyration (mass-weighted), in the trajectory's length unit (σ)")},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "a"), "a", kSemiAxisTooltip,
     QT_TRANSLATE_NOOP("ClusterTableModel", "Largest")},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "b"), "b", kSemiAxisTooltip,
     QT_TRANSLATE_NOOP("ClusterTableModel", "Middle")},
    {QT_TRANSLATE_NOOP("ClusterTableModel", "c"), "c", kSemiAxisTooltip,
     QT_TRANSLATE_NOOP("ClusterTableModel", "Smallest")},
};
static_assert(std::size(kColumns) == ClusterTableModel::ColumnCount);

} // namespace

ClusterTableModel::ClusterTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ClusterTableModel::show(std::shared_ptr<const model::ClusterRun> run,
                             std::optional<std::size_t> frame) {
    if (run && frame && *frame >= run->frameCount())
        frame.reset(); // not a frame of this run: nothing to show rather than garbage
    if (run == run_ && frame == frame_)
        return; // runs are immutable: same run and frame, same rows
    beginResetModel();
    run_ = std::move(run);
    frame_ = run_ ? frame : std::nullopt;
    overlap_.clear(); // of the clusters shown before
    brushed_.clear();
    endResetModel();
}

int ClusterTableModel::rowOfCluster(std::uint32_t cluster) const {
    return cluster >= 1 && int(cluster) <= rowCount() ? int(cluster) - 1 : -1;
}

void ClusterTableModel::setOverlap(std::vector<double> perCluster) {
    if (perCluster == overlap_)
        return;
    overlap_ = std::move(perCluster);
    backgroundsChanged();
}

void ClusterTableModel::setBrushedClusters(std::vector<std::uint32_t> clusters) {
    if (clusters == brushed_)
        return;
    brushed_ = std::move(clusters);
    backgroundsChanged();
}

void ClusterTableModel::backgroundsChanged() {
    if (rowCount() > 0)
        Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1),
                           {Qt::BackgroundRole, Qt::ToolTipRole, OverlapRole});
}

double ClusterTableModel::overlap(int row) const {
    const std::uint32_t cluster = clusterOfRow(row);
    return cluster - 1 < overlap_.size() ? overlap_[cluster - 1] : 0.0;
}

QVariant ClusterTableModel::background(int row) const {
    if (std::binary_search(brushed_.begin(), brushed_.end(), clusterOfRow(row)))
        return QBrush(kHoverColour);
    if (const double share = overlap(row); share > 0.0) {
        // Even a molecule or two shows; a cluster holding the whole selection is solid.
        QColor shade = kOverlapColour;
        shade.setAlphaF(float(0.15 + 0.85 * std::min(share, 1.0)));
        return QBrush(shade);
    }
    return {};
}

QString ClusterTableModel::emptyMessage() const {
    if (!run_)
        return tr("No cluster run is active. Run a criterion, then choose its run to see "
                  "its clusters here.");
    if (!frame_)
        return tr("The shown frame is not part of the run “%1”.")
            .arg(QString::fromStdString(run_->info().title));
    if (rowCount() == 0)
        return tr("No clusters in this frame.");
    return {};
}

int ClusterTableModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || !run_ || !frame_)
        return 0;
    return static_cast<int>(run_->properties(*frame_).clusterCount());
}

int ClusterTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

const model::ClusterRecord& ClusterTableModel::record(int row) const {
    return run_->properties(*frame_).clusters()[static_cast<std::size_t>(row)];
}

std::optional<std::int64_t> ClusterTableModel::growth(int row) const {
    return run_->growth(*frame_, record(row).cluster);
}

double ClusterTableModel::number(int row, int column) const {
    const model::ClusterRecord& r = record(row);
    switch (column) {
    case ClusterColumn:
        return r.cluster;
    case TrackColumn:
        return run_->tracks().trackOf(*frame_, r.cluster);
    case SizeColumn:
        return r.size;
    case GrowthColumn:
        return static_cast<double>(growth(row).value_or(r.size));
    case MassColumn:
        return r.mass;
    case CentreXColumn:
    case CentreYColumn:
    case CentreZColumn:
        return r.centre[column - CentreXColumn];
    case GyrationRadiusColumn:
        return r.radiusOfGyration;
    case SemiAxisAColumn:
    case SemiAxisBColumn:
    case SemiAxisCColumn:
        return r.ellipsoid.radii[column - SemiAxisAColumn];
    }
    return 0.0;
}

QString ClusterTableModel::text(int row, int column) const {
    switch (column) {
    case ClusterColumn:
    case TrackColumn:
    case SizeColumn:
        return QString::number(static_cast<qulonglong>(number(row, column)));
    case GrowthColumn: {
        const auto g = growth(row);
        if (!g)
            return tr("new");
        // A true minus sign: it lines up with the plus sign in a proportional font.
        return *g > 0   ? QStringLiteral("+%1").arg(*g)
               : *g < 0 ? QStringLiteral("\u2212%1").arg(-*g)
                        : QStringLiteral("0");
    }
    case MassColumn:
        return QString::number(number(row, column), 'g', 6);
    default:
        return QString::number(number(row, column), 'f', kDecimals);
    }
}

QVariant ClusterTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount)
        return {};
    switch (role) {
    case Qt::DisplayRole:
        return text(index.row(), index.column());
    case SortRole:
        return number(index.row(), index.column());
    case Qt::TextAlignmentRole:
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::BackgroundRole:
        return background(index.row());
    case OverlapRole:
        return overlap(index.row());
    case Qt::ToolTipRole:
        if (const double share = overlap(index.row()); share > 0.0)
            return tr("Holds %1 % of the selected molecules").arg(100.0 * share, 0, 'f', 1);
        return {};
    default:
        return {};
    }
}

QVariant ClusterTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || section < 0 || section >= ColumnCount)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (role) {
    case Qt::DisplayRole:
        return tr(kColumns[section].header);
    case Qt::ToolTipRole: {
        const ColumnText& column = kColumns[section];
        const QString tooltip = tr(column.tooltip);
        return column.tooltipArgument ? tooltip.arg(tr(column.tooltipArgument)) : tooltip;
    }
    default:
        return {};
    }
}

QString ClusterTableModel::toCsv(const QList<int>& rows) const {
    QStringList lines;
    QStringList header;
    for (const ColumnText& column : kColumns)
        header << QString::fromLatin1(column.csv);
    lines << header.join(QLatin1Char(','));
    for (const int row : rows) {
        if (row < 0 || row >= rowCount())
            continue;
        QStringList fields;
        for (int column = 0; column < ColumnCount; ++column)
            fields << (column == GrowthColumn && !growth(row)
                           ? QStringLiteral("new")
                           : QString::number(number(row, column), 'g', 12));
        lines << fields.join(QLatin1Char(','));
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

} // namespace coalesce::views

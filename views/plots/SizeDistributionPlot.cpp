#include "views/plots/SizeDistributionPlot.h"

#include "views/plots/QCustomPlotHeader.h"

#include <algorithm>

namespace coalesce::views {
namespace {

// The run's size distribution at `frame`; empty beyond its frames.
const std::vector<std::pair<std::uint32_t, std::uint32_t>>& distributionAt(const PlotRun& run,
                                                                           std::size_t frame) {
    static const std::vector<std::pair<std::uint32_t, std::uint32_t>> kNone;
    const auto& frames = run.run->observables().frames();
    return frame < frames.size() ? frames[frame].sizeDistribution : kNone;
}

void useLogarithmicScale(QCPAxis& axis) {
    axis.setScaleType(QCPAxis::stLogarithmic);
    axis.setTicker(QSharedPointer<QCPAxisTickerLog>::create());
    axis.setNumberFormat(QStringLiteral("g"));
    axis.setNumberPrecision(6);
}

// From 0.8 (a count or size of 1 stands clear of the axis) to past `largest`, and over at least
// two decades: QCustomPlot's log ticker falls back to linear ticks below 1.6.
QCPRange logarithmicRange(double largest) {
    return {0.8, std::max(largest * 1.5, 80.0)};
}

} // namespace

SizeDistributionPlot::SizeDistributionPlot(QWidget* parent)
    : ObservablesPlot(QStringLiteral("size_distribution"), tr("Cluster sizes at the current frame"),
                      parent) {
    QCustomPlot& p = plot();
    styleAxes(*p.axisRect());
    useLogarithmicScale(*p.xAxis);
    useLogarithmicScale(*p.yAxis);
    p.xAxis->setLabel(tr("cluster size (molecules)"));
    p.yAxis->setLabel(tr("clusters of that size"));
    p.setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    rebuild();
}

void SizeDistributionPlot::rebuild() {
    QCustomPlot& p = plot();
    p.clearGraphs();
    double largest = 1.0;
    double most = 1.0;
    for (const PlotRun& r : runs()) {
        QVector<double> sizes;
        QVector<double> counts;
        for (const auto& [size, count] : distributionAt(r, currentFrame())) {
            sizes.push_back(size);
            counts.push_back(count);
            largest = std::max(largest, double(size));
            most = std::max(most, double(count));
        }
        QCPGraph* graph = p.addGraph();
        graph->setName(r.title);
        graph->setPen(QPen(r.colour, 1.5));
        graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, r.colour, r.colour, 6));
        graph->setData(sizes, counts, true);
    }
    p.xAxis->setRange(logarithmicRange(largest));
    p.yAxis->setRange(logarithmicRange(most));
    p.legend->setVisible(!runs().empty());
    QString shown = title();
    if (!runs().empty()) {
        const auto& frames = runs().front().run->observables().frames();
        if (currentFrame() < frames.size())
            shown = tr("Cluster sizes at frame %1 (timestep %2)")
                        .arg(currentFrame())
                        .arg(frames[currentFrame()].timestep);
    }
    setShownTitle(shown);
    p.replot(QCustomPlot::rpQueuedReplot);
}

PlotTable SizeDistributionPlot::table() const {
    PlotTable table;
    table.header = {QStringLiteral("run"), QStringLiteral("frame"), QStringLiteral("size"),
                    QStringLiteral("count")};
    for (const PlotRun& r : runs())
        for (const auto& [size, count] : distributionAt(r, currentFrame()))
            table.rows.push_back({r.name, QString::number(currentFrame()), QString::number(size),
                                  QString::number(count)});
    return table;
}

} // namespace coalesce::views

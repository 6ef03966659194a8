#include "views/plots/TimeSeriesPlot.h"

#include "views/plots/QCustomPlotHeader.h"
#include "views/plots/RunSweep.h"

#include <algorithm>
#include <set>

namespace coalesce::views {
namespace {

constexpr int kClickSlackPixels = 4; // a press and release closer than this is a click
// Near black, not the diagram's blue: the runs' colours (views/RunPalette) include blues.
const QColor kCursorColour(40, 40, 40);

QString keyOf(TimeSeriesPlot::Quantity quantity) {
    return quantity == TimeSeriesPlot::Quantity::ClustersAtThreshold
               ? QStringLiteral("clusters_over_time")
               : QStringLiteral("largest_cluster");
}

QString titleOf(TimeSeriesPlot::Quantity quantity) {
    return quantity == TimeSeriesPlot::Quantity::ClustersAtThreshold
               ? TimeSeriesPlot::tr("Clusters of at least n molecules")
               : TimeSeriesPlot::tr("Largest cluster");
}

// The time axis' label: time is timestep × dt (the observables' parameter, 1 by default).
QString timeAxisLabel(const std::vector<PlotRun>& runs) {
    std::set<std::string> dts;
    for (const PlotRun& r : runs)
        dts.insert(parameterValue(r.run->info().observableParameters, "dt").value_or("1"));
    if (dts.size() == 1 && *dts.begin() == "1")
        return TimeSeriesPlot::tr("time (timesteps)");
    if (dts.size() == 1)
        return TimeSeriesPlot::tr("time (timestep × %1)").arg(QString::fromStdString(*dts.begin()));
    return TimeSeriesPlot::tr("time (timestep × each run's dt)");
}

} // namespace

TimeSeriesPlot::TimeSeriesPlot(Quantity quantity, QWidget* parent)
    : ObservablesPlot(keyOf(quantity), titleOf(quantity), parent), quantity_(quantity),
      cursor_(new QCPItemStraightLine(&plot())) {
    QCustomPlot& p = plot();
    styleAxes(*p.axisRect());
    p.setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    p.axisRect()->setRangeDrag(Qt::Horizontal);
    p.axisRect()->setRangeZoom(Qt::Horizontal);
    cursor_->setPen(QPen(kCursorColour, 1.5));
    cursor_->setLayer(QStringLiteral("overlay"));
    cursor_->setClipToAxisRect(true);
    connect(&p, &QCustomPlot::mousePress, this,
            [this](QMouseEvent* event) { pressedAt_ = event->pos(); });
    connect(&p, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* event) {
        if (event->button() == Qt::LeftButton &&
            (event->pos() - pressedAt_).manhattanLength() < kClickSlackPixels &&
            plot().axisRect()->rect().contains(event->pos()))
            requestFrameAt(event->pos().x());
    });
    rebuild();
}

double TimeSeriesPlot::valueAt(const model::FrameObservables& frame) const {
    return quantity_ == Quantity::ClustersAtThreshold ? frame.clustersAtThreshold
                                                      : frame.largestCluster;
}

QString TimeSeriesPlot::valueAxisLabel() const {
    if (quantity_ == Quantity::LargestCluster)
        return tr("largest cluster (molecules)");
    std::set<std::size_t> thresholds;
    for (const PlotRun& r : runs())
        thresholds.insert(r.run->observables().threshold());
    return thresholds.size() == 1 ? tr("clusters with ≥ %1 molecules").arg(*thresholds.begin())
                                  : tr("clusters with ≥ n_threshold molecules (per run)");
}

void TimeSeriesPlot::rebuild() {
    QCustomPlot& p = plot();
    p.clearGraphs();
    double lastTime = 1.0;
    double top = 1.0;
    for (const PlotRun& r : runs()) {
        const auto& frames = r.run->observables().frames();
        QVector<double> times;
        QVector<double> values;
        times.reserve(qsizetype(frames.size()));
        values.reserve(qsizetype(frames.size()));
        for (const model::FrameObservables& f : frames) {
            times.push_back(f.time);
            values.push_back(valueAt(f));
            lastTime = std::max(lastTime, f.time);
            top = std::max(top, values.back());
        }
        QCPGraph* graph = p.addGraph();
        graph->setName(r.title);
        graph->setPen(QPen(r.colour, 2.0));
        graph->setData(times, values, true);
    }
    p.xAxis->setLabel(timeAxisLabel(runs()));
    p.yAxis->setLabel(valueAxisLabel());
    double firstTime = 0.0;
    if (!runs().empty() && !runs().front().run->observables().frames().empty())
        firstTime = runs().front().run->observables().frames().front().time;
    p.xAxis->setRange(firstTime, std::max(lastTime, firstTime + 1.0));
    p.yAxis->setRange(0.0, top * 1.08);
    p.legend->setVisible(!runs().empty());
    placeCursor();
    p.replot(QCustomPlot::rpQueuedReplot);
}

void TimeSeriesPlot::frameChanged() {
    placeCursor();
}

std::optional<double> TimeSeriesPlot::cursorTime() const {
    if (runs().empty())
        return std::nullopt;
    const auto& frames = runs().front().run->observables().frames();
    if (currentFrame() >= frames.size())
        return std::nullopt;
    return frames[currentFrame()].time;
}

void TimeSeriesPlot::placeCursor() {
    const std::optional<double> time = cursorTime();
    cursor_->setVisible(time.has_value());
    if (time) {
        cursor_->point1->setCoords(*time, 0.0);
        cursor_->point2->setCoords(*time, 1.0);
    }
    // The cursor has the overlay layer to itself, buffered: following playback repaints that
    // layer alone, not the runs' lines.
    cursor_->layer()->replot();
}

void TimeSeriesPlot::requestFrameAt(double pixelX) {
    if (runs().empty())
        return;
    const auto& frames = runs().front().run->observables().frames();
    if (frames.empty())
        return;
    const double time = plot().xAxis->pixelToCoord(pixelX);
    const auto after =
        std::lower_bound(frames.begin(), frames.end(), time,
                         [](const model::FrameObservables& f, double t) { return f.time < t; });
    std::size_t frame = std::size_t(after - frames.begin());
    if (frame == frames.size() ||
        (frame > 0 && time - frames[frame - 1].time < frames[frame].time - time))
        --frame;
    Q_EMIT frameRequested(frame);
}

PlotTable TimeSeriesPlot::table() const {
    PlotTable table;
    table.header = {QStringLiteral("run"), QStringLiteral("frame"), QStringLiteral("timestep"),
                    QStringLiteral("time"),
                    quantity_ == Quantity::ClustersAtThreshold
                        ? QStringLiteral("clusters_at_threshold")
                        : QStringLiteral("largest_cluster")};
    for (const PlotRun& r : runs()) {
        const auto& frames = r.run->observables().frames();
        for (std::size_t i = 0; i < frames.size(); ++i)
            table.rows.push_back({r.name, QString::number(i), QString::number(frames[i].timestep),
                                  number(frames[i].time), number(valueAt(frames[i]))});
    }
    return table;
}

} // namespace coalesce::views

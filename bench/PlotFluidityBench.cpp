// coalesce_bench_plot_fluidity [--points N] [--series S] [--steps K]
// Which plotting library stays fluid for the observables panel (ARCHITECTURE.md §7): Qt Charts
// (QChartView + QLineSeries, raster) against QCustomPlot (QCPGraph, its default adaptive
// sampling), each a 900×500 widget with S line series of N points (default 4 × 10^5, a random
// walk like N(≥ n) over a long run). Per library: the time to hand over the data and draw the
// first frame, then K pan steps (the x range shifted by 2 %) and K zoom steps (the x range
// scaled by 0.9 in, then 1/0.9 out), each one range change followed by a full synchronous
// repaint into a pixmap (QWidget::grab, after the events the change posts). One JSON line per
// series count (1 and S): median and max ms per frame per library, and the ratio Qt Charts /
// QCustomPlot. Then the observables panel itself (views/ObservablesPanel, QCustomPlot) comparing
// two runs of N frames: ms per current-frame step (the time cursors move, the size distribution
// is redrawn), each followed by a full repaint of the panel. Run under xvfb-run (the xcb
// platform, as the application).

#include "bench/BenchSupport.h"
#include "tests/support/ObservablesRuns.h"
#include "views/ObservablesPanel.h"
#include "views/plots/QCustomPlotHeader.h"

#include <QApplication>
#include <QPixmap>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <chrono>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace coalesce;
using Clock = std::chrono::steady_clock;

constexpr char kSynopsis[] = "coalesce_bench_plot_fluidity [--points N] [--series S] [--steps K]";
const QSize kWidgetSize(900, 500);

struct Walk {
    std::vector<double> x;
    std::vector<double> y;
};

std::vector<Walk> makeWalks(unsigned series, unsigned points) {
    std::mt19937 random(7);
    std::uniform_int_distribution<int> step(-1, 1);
    std::vector<Walk> walks(series);
    for (Walk& walk : walks) {
        double value = 50.0;
        for (unsigned i = 0; i < points; ++i) {
            value = std::max(0.0, value + step(random));
            walk.x.push_back(i);
            walk.y.push_back(value);
        }
    }
    return walks;
}

struct Timings {
    double firstFrameMs = 0.0;
    std::vector<double> panMs;
    std::vector<double> zoomMs;
};

// One plotting library behind the same three operations, so both are timed alike.
struct PlotUnderTest {
    QWidget* widget;
    std::function<void(double, double)> setXRange;
};

double frameMs(QWidget& widget, const std::function<void()>& change) {
    const auto start = Clock::now();
    change();
    QCoreApplication::processEvents();
    const QPixmap frame = widget.grab();
    const double ms = bench::millisecondsSince(start);
    if (frame.isNull())
        std::fprintf(stderr, "empty frame\n");
    return ms;
}

Timings measure(const std::function<PlotUnderTest()>& build, double points, unsigned steps) {
    Timings timings;
    const auto start = Clock::now();
    PlotUnderTest plot = build();
    plot.widget->resize(kWidgetSize);
    plot.widget->show();
    QCoreApplication::processEvents();
    plot.widget->grab();
    timings.firstFrameMs = bench::millisecondsSince(start);

    double lower = 0.0;
    double upper = points;
    for (unsigned i = 0; i < steps; ++i) {
        const double shift = 0.02 * (upper - lower) * (i < steps / 2 ? 1.0 : -1.0);
        timings.panMs.push_back(frameMs(*plot.widget, [&] {
            lower += shift;
            upper += shift;
            plot.setXRange(lower, upper);
        }));
    }
    for (unsigned i = 0; i < steps; ++i) {
        const double factor = i < steps / 2 ? 0.9 : 1.0 / 0.9;
        timings.zoomMs.push_back(frameMs(*plot.widget, [&] {
            const double centre = 0.5 * (lower + upper);
            const double half = 0.5 * (upper - lower) * factor;
            lower = centre - half;
            upper = centre + half;
            plot.setXRange(lower, upper);
        }));
    }
    delete plot.widget;
    return timings;
}

PlotUnderTest buildQtCharts(const std::vector<Walk>& walks) {
    auto* chart = new QChart;
    auto* xAxis = new QValueAxis;
    auto* yAxis = new QValueAxis;
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);
    double top = 0.0;
    for (const Walk& walk : walks) {
        QList<QPointF> points;
        points.reserve(qsizetype(walk.x.size()));
        for (std::size_t i = 0; i < walk.x.size(); ++i) {
            points.append({walk.x[i], walk.y[i]});
            top = std::max(top, walk.y[i]);
        }
        auto* series = new QLineSeries;
        series->replace(points);
        chart->addSeries(series);
        series->attachAxis(xAxis);
        series->attachAxis(yAxis);
    }
    xAxis->setRange(0.0, double(walks.front().x.size()));
    yAxis->setRange(0.0, top);
    auto* view = new QChartView(chart);
    return {view, [xAxis](double lower, double upper) { xAxis->setRange(lower, upper); }};
}

PlotUnderTest buildQCustomPlot(const std::vector<Walk>& walks) {
    auto* plot = new QCustomPlot;
    double top = 0.0;
    for (const Walk& walk : walks) {
        QCPGraph* graph = plot->addGraph();
        graph->setData(QVector<double>(walk.x.begin(), walk.x.end()),
                       QVector<double>(walk.y.begin(), walk.y.end()), true);
        top = std::max(top, *std::max_element(walk.y.begin(), walk.y.end()));
    }
    plot->xAxis->setRange(0.0, double(walks.front().x.size()));
    plot->yAxis->setRange(0.0, top);
    return {plot, [plot](double lower, double upper) {
                plot->xAxis->setRange(lower, upper);
                plot->replot(); // synchronous, into its buffer
            }};
}

nlohmann::json summary(const Timings& t) {
    std::vector<double> all = t.panMs;
    all.insert(all.end(), t.zoomMs.begin(), t.zoomMs.end());
    return {{"first_frame_ms", t.firstFrameMs},
            {"pan_median_ms", bench::median(t.panMs)},
            {"pan_max_ms", *std::max_element(t.panMs.begin(), t.panMs.end())},
            {"zoom_median_ms", bench::median(t.zoomMs)},
            {"zoom_max_ms", *std::max_element(t.zoomMs.begin(), t.zoomMs.end())},
            {"median_ms", bench::median(all)},
            {"max_ms", *std::max_element(all.begin(), all.end())}};
}

// Two runs of `frames` frames with random-walk observables and ten sizes a frame.
std::shared_ptr<const model::ClusterRun> panelRun(const Walk& walk, const std::string& name) {
    std::vector<model::FrameObservables> frames(walk.x.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
        frames[i].timestep = std::int64_t(100 * i);
        frames[i].time = 100.0 * double(i);
        frames[i].clustersAtThreshold = std::uint32_t(walk.y[i]);
        frames[i].largestCluster = std::uint32_t(walk.y[i]) + 10;
        for (std::uint32_t size = 1; size <= 10; ++size)
            frames[i].sizeDistribution.emplace_back(size * size, 1000 / size);
    }
    model::ClusterRunInfo info;
    info.name = name;
    info.kind = "distance";
    info.parameters = "cutoff=" + std::to_string(1.4 + 0.1 * double(name.size()));
    info.title = name;
    return tests::observablesRun(std::move(info),
                                 model::Observables(10, std::move(frames), {}, {}));
}

nlohmann::json measurePanel(unsigned points, unsigned steps) {
    const std::vector<Walk> walks = makeWalks(2, points);
    model::Workbench workbench;
    const model::DataSetId dataSet = tests::addTwoParticleDataSet(workbench, points);
    model::ComparisonSetup setup;
    setup.runs = {workbench.addClusterRun(dataSet, panelRun(walks[0], "a")),
                  workbench.addClusterRun(dataSet, panelRun(walks[1], "bb"))};
    const auto start = Clock::now();
    workbench.setComparison(dataSet, setup);
    views::ObservablesPanel panel(workbench);
    panel.resize(1280, 800);
    panel.show();
    QCoreApplication::processEvents();
    panel.grab();
    const double firstMs = bench::millisecondsSince(start);
    std::vector<double> stepMs;
    for (unsigned i = 0; i < steps; ++i)
        stepMs.push_back(
            frameMs(panel, [&] { workbench.setCurrentFrameIndex((i * 997) % points); }));
    return {{"points", points},
            {"runs", 2},
            {"panel_first_frame_ms", firstMs},
            {"panel_frame_step_median_ms", bench::median(stepMs)},
            {"panel_frame_step_max_ms", *std::max_element(stepMs.begin(), stepMs.end())}};
}

} // namespace

int main(int argc, char** argv) {
    unsigned points = 100000;
    unsigned series = 4;
    unsigned steps = 40;
    std::string unused;
    try {
        if (!bench::parseArguments(argc, argv, unused,
                                   {{"--points", bench::into(points)},
                                    {"--series", bench::into(series)},
                                    {"--steps", bench::into(steps)}}) ||
            !unused.empty() || points < 2 || series < 1 || steps < 2)
            return bench::usage(kSynopsis);
    } catch (const std::exception&) {
        return bench::usage(kSynopsis);
    }
    int qtArgc = 1;
    QApplication application(qtArgc, argv);
    for (const unsigned count : {1u, series}) {
        const std::vector<Walk> walks = makeWalks(count, points);
        const nlohmann::json charts =
            summary(measure([&] { return buildQtCharts(walks); }, points, steps));
        const nlohmann::json custom =
            summary(measure([&] { return buildQCustomPlot(walks); }, points, steps));
        const nlohmann::json line = {
            {"points", points},
            {"series", count},
            {"steps", steps},
            {"qtcharts", charts},
            {"qcustomplot", custom},
            {"ratio_median_qtcharts_over_qcustomplot",
             charts["median_ms"].get<double>() / custom["median_ms"].get<double>()},
            {"ratio_max_qtcharts_over_qcustomplot",
             charts["max_ms"].get<double>() / custom["max_ms"].get<double>()},
            {"platform", QGuiApplication::platformName().toStdString()}};
        std::printf("%s\n", line.dump().c_str());
        std::fflush(stdout);
        if (count == series)
            break;
    }
    std::printf("%s\n", measurePanel(points, steps).dump().c_str());
    return 0;
}

// coalesce_bench_diagram_view [--tracks N] [--groups M] [--frames F] [--repeats R] [--hits H]
//                             [--images DIR]
// The evolution diagram widget at scale (ARCHITECTURE.md §7): a RandomTrackingGraph of N tracks
// and M flow groups (default 3·10^5 / 1.2·10^6 over 151 frames), shown two ways — every track and
// group in ID order, and what the default DiagramFilter keeps (ID order too: the crossing-
// minimising layout is not part of the view). For each: the scene's build time; at three zooms
// (fit-all, mid, deep) the frame time of the real widget painting into a 1600×900 image —
// zoom frames (a wheel notch in and out: the static part repainted) and pan frames (a drag of
// 23 × 11 pixels: the cached part shifted, the strip that comes in painted) — median and max
// over R frames each; and hit tests at H random points of each view with the 4-pixel pick
// radius, median and max µs. One JSON line, with the ratios to the targets (33 ms per frame,
// 1 ms per hit test). --images saves each view as PNG. Runs on Qt's offscreen platform.

#include "bench/BenchSupport.h"
#include "model/DiagramFilter.h"
#include "model/DiagramLayout.h"
#include "tests/support/RandomTrackingGraph.h"
#include "views/DiagramStyle.h"
#include "views/EvolutionDiagram.h"

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QPainter>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <string>

namespace {

using namespace coalesce;
using Clock = std::chrono::steady_clock;

constexpr char kSynopsis[] = "coalesce_bench_diagram_view [--tracks N] [--groups M] [--frames F] "
                             "[--repeats R] [--hits H] [--images DIR]";
constexpr double kFrameTargetMs = 33.0;
constexpr double kHitTargetUs = 1000.0;
const QSize kImageSize(1600, 900);

struct FrameTime {
    double wallMs;
    double cpuMs;
};

struct Series {
    std::vector<double> values;
    std::vector<double> cpu; // frames only
    void add(const FrameTime& t) {
        values.push_back(t.wallMs);
        cpu.push_back(t.cpuMs);
    }
    nlohmann::json json(const char* unit) const {
        nlohmann::json out = {
            {std::string("median_") + unit, bench::median(values)},
            {std::string("max_") + unit, *std::max_element(values.begin(), values.end())}};
        // The 99th percentile beside the max: a single query of microseconds is now and then
        // preempted for a whole scheduler tick on a shared machine.
        std::vector<double> sorted = values;
        std::sort(sorted.begin(), sorted.end());
        out[std::string("p99_") + unit] =
            sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)];
        if (!cpu.empty()) {
            out["median_cpu_ms"] = bench::median(cpu);
            out["max_cpu_ms"] = *std::max_element(cpu.begin(), cpu.end());
        }
        return out;
    }
};

// CPU time of this thread: on a shared machine the wall clock also counts the time other
// processes had the core, which this does not.
double threadCpuMilliseconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

// One frame of the widget into `image`, as the screen would get it.
FrameTime paintFrame(views::EvolutionDiagram& diagram, QImage& image) {
    const auto start = Clock::now();
    const double cpu = threadCpuMilliseconds();
    QPainter painter(&image);
    diagram.render(&painter);
    painter.end();
    return {bench::millisecondsSince(start), threadCpuMilliseconds() - cpu};
}

// The views: all of it; an eighth of the frames and a 64th of the height; ten frames and 150
// units (a few dozen lines), each centred where ID order puts the tracks of mid-run.
std::vector<std::pair<const char*, model::DiagramViewport>> viewsOf(const QRectF& bounds) {
    const QPointF centre(bounds.center().x(), bounds.center().y());
    const auto around = [&](double frames, double units) {
        return model::DiagramViewport{centre.x() - frames / 2, centre.x() + frames / 2,
                                      centre.y() - units / 2, centre.y() + units / 2};
    };
    return {{"fit", views::DiagramTransform::fitting(bounds)},
            {"mid", around(bounds.width() / 8, bounds.height() / 64)},
            {"deep", around(10.0, 150.0)}};
}

nlohmann::json measureView(views::EvolutionDiagram& diagram, const model::DiagramViewport& view,
                           unsigned repeats, unsigned hits, const QString& imagePath,
                           double& worstFrameMs, double& worstHitUs) {
    QImage image(kImageSize, QImage::Format_ARGB32_Premultiplied);
    diagram.setViewport(view);
    const double first = paintFrame(diagram, image).wallMs;
    if (!imagePath.isEmpty())
        image.save(imagePath);
    const views::DiagramTransform transform = diagram.transform();
    Series zoom, pan, hit;
    const QPointF centre = transform.plot.center();
    for (unsigned i = 0; i < repeats; ++i) {
        // A notch in, a notch out: the static part is repainted each time.
        const double factor = i % 2 == 0 ? 1.25 : 1.0;
        const double frames = (view.lastFrame - view.firstFrame) / factor;
        const double units = (view.bottom - view.top) / factor;
        const QPointF at = transform.toDiagram(centre);
        diagram.setViewport(model::DiagramViewport{at.x() - frames / 2, at.x() + frames / 2,
                                                   at.y() - units / 2, at.y() + units / 2});
        zoom.add(paintFrame(diagram, image));
    }
    diagram.setViewport(view);
    paintFrame(diagram, image);
    for (unsigned i = 0; i < repeats; ++i) {
        // Drag by 23 × 11 pixels, back and forth.
        const double sign = (i / 4) % 2 == 0 ? 1.0 : -1.0;
        const model::DiagramViewport v = diagram.viewport();
        const double dx = sign * 23.0 / transform.scaleX(), dy = sign * 11.0 / transform.scaleY();
        diagram.setViewport(
            model::DiagramViewport{v.firstFrame - dx, v.lastFrame - dx, v.top - dy, v.bottom - dy});
        pan.add(paintFrame(diagram, image));
    }
    std::mt19937 random(11);
    std::uniform_real_distribution<double> x(transform.plot.left(), transform.plot.right());
    std::uniform_real_distribution<double> y(transform.plot.top(), transform.plot.bottom());
    const double radius = views::DiagramStyle::kPickRadiusPixels;
    const QSizeF tolerance = transform.toDiagram(QSizeF(radius, radius));
    std::size_t found = 0;
    for (unsigned i = 0; i < hits; ++i) {
        const QPointF at = transform.toDiagram(QPointF(x(random), y(random)));
        const auto start = Clock::now();
        found += diagram.scene().hitTest(at, tolerance).has_value();
        hit.values.push_back(1e3 * bench::millisecondsSince(start));
    }
    worstFrameMs = std::max({worstFrameMs, bench::median(zoom.cpu), bench::median(pan.cpu)});
    worstHitUs = std::max(worstHitUs, bench::median(hit.values));
    nlohmann::json out = {{"first_frame_ms", first},
                          {"lines_in_view", diagram.drawnItems().lines},
                          {"bands_in_view", diagram.drawnItems().bands},
                          {"zoom_frame", zoom.json("ms")},
                          {"pan_frame", pan.json("ms")},
                          {"hit_test", hit.json("us")},
                          {"hits_found", found}};
    return out;
}

} // namespace

int main(int argc, char** argv) {
    unsigned tracks = 300000, groups = 1200000, frames = 151, repeats = 20, hits = 10000;
    std::string images;
    std::string unusedPath;
    if (!bench::parseArguments(argc, argv, unusedPath,
                               {{"--tracks", bench::into(tracks)},
                                {"--groups", bench::into(groups)},
                                {"--frames", bench::into(frames)},
                                {"--repeats", bench::into(repeats)},
                                {"--hits", bench::into(hits)},
                                {"--images", bench::into(images)}}) ||
        !unusedPath.empty() || repeats == 0 || hits == 0)
        return bench::usage(kSynopsis);
    qputenv("QT_QPA_PLATFORM", "offscreen");
    int qtArgc = 1;
    QApplication application(qtArgc, argv);

    auto start = Clock::now();
    auto graph = tests::randomTrackingGraph(
        {.tracks = tracks, .flowGroups = groups, .frames = frames}, 2026);
    const double graphSeconds = bench::secondsSince(start);
    auto trackData = std::make_shared<model::ClusterTracks>(std::move(graph.tracks));
    auto groupData = std::make_shared<model::FlowGroups>(std::move(graph.groups));

    nlohmann::json configs = nlohmann::json::array();
    double worstFrameMs = 0.0, worstHitUs = 0.0;
    for (const bool filtered : {false, true}) {
        const model::DiagramFilter filter;
        const std::vector<bool> shown = filtered ? filter.shownTracks(*trackData)
                                                 : std::vector<bool>(trackData->trackCount(), true);
        std::vector<std::uint32_t> shownGroups;
        if (filtered) {
            shownGroups = filter.shownGroups(*groupData, shown);
        } else {
            shownGroups.resize(groupData->groupCount());
            std::iota(shownGroups.begin(), shownGroups.end(), 0u);
        }
        start = Clock::now();
        auto scene = std::make_shared<const views::EvolutionDiagramScene>(
            views::EvolutionDiagramScene::Input{trackData,
                                                groupData,
                                                std::move(shownGroups),
                                                model::idOrderLayout(*trackData, shown),
                                                {}});
        const double buildSeconds = bench::secondsSince(start);

        views::EvolutionDiagram diagram;
        diagram.resize(kImageSize);
        diagram.setScene(scene);
        diagram.setCurrentFrame(frames / 2);
        nlohmann::json zooms;
        for (const auto& [name, view] : viewsOf(scene->bounds())) {
            const QString path = images.empty()
                                     ? QString()
                                     : QDir(QString::fromStdString(images))
                                           .filePath(QStringLiteral("diagram-%1-%2.png")
                                                         .arg(filtered ? "filtered" : "all", name));
            zooms[name] = measureView(diagram, view, repeats, hits, path, worstFrameMs, worstHitUs);
        }
        configs.push_back({{"shown", filtered ? "default filter" : "all, ID order"},
                           {"lines", scene->lines().size()},
                           {"bands", scene->bands().size()},
                           {"scene_build_s", buildSeconds},
                           {"views", zooms}});
    }
    const nlohmann::json result = {{"benchmark", "diagram_view"},
                                   {"tracks", tracks},
                                   {"flow_groups", groups},
                                   {"frames", frames},
                                   {"image", "1600x900"},
                                   {"graph_s", graphSeconds},
                                   {"configs", configs},
                                   {"worst_median_frame_ms", worstFrameMs},
                                   {"frame_ratio_to_target", worstFrameMs / kFrameTargetMs},
                                   {"worst_median_hit_us", worstHitUs},
                                   {"hit_ratio_to_target", worstHitUs / kHitTargetUs}};
    std::printf("%s\n", result.dump().c_str());
    return 0;
}

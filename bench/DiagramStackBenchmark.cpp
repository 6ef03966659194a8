// coalesce_bench_diagram_stack [--tracks N] [--groups M] [--frames F] [--repeats R]
//                              [--image FILE]
// Two evolution diagrams stacked on one time axis (views/DiagramStack, ARCHITECTURE.md §7) at the
// scale of coalesce_bench_diagram_view: two RandomTrackingGraphs (seeds 2026 and 2027) of N
// tracks and M flow groups each (default 3·10^5 / 1.2·10^6 over 151 frames), every track and
// group shown in ID order, in one 1600×900 stack. At the three zooms of that benchmark (fit-all,
// mid, deep; each diagram around its own middle, over the same frames) the frame
// time of the whole stack painting into an image after a real input event on one diagram — a
// wheel notch in or out on the top one (both diagrams repaint their static parts, the other
// following in time) and a middle-button drag of 23 × 11 pixels on the bottom one (the dragged
// one shifts its cache by both, the other by the time part) — median and max over R frames
// each, and whether both diagrams showed the same frames after every event. One JSON line,
// with the ratio to the target (33 ms per frame). Runs on Qt's offscreen platform.

#include "bench/BenchSupport.h"
#include "model/DiagramLayout.h"
#include "tests/support/RandomTrackingGraph.h"
#include "views/DiagramStack.h"

#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>

namespace {

using namespace coalesce;
using Clock = std::chrono::steady_clock;

constexpr char kSynopsis[] = "coalesce_bench_diagram_stack [--tracks N] [--groups M] "
                             "[--frames F] [--repeats R] [--image FILE]";
constexpr double kFrameTargetMs = 33.0;
const QSize kStackSize(1600, 900);

double threadCpuMilliseconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

struct Frames {
    std::vector<double> wall, cpu;
    nlohmann::json json() const {
        return {{"median_ms", bench::median(wall)},
                {"max_ms", *std::max_element(wall.begin(), wall.end())},
                {"median_cpu_ms", bench::median(cpu)}};
    }
};

// The event, then one frame of the whole stack into `image`, as the screen would get it.
template <typename Event>
void frameAfter(Event&& event, views::DiagramStack& stack, QImage& image, Frames& frames) {
    const auto start = Clock::now();
    const double cpu = threadCpuMilliseconds();
    event();
    QPainter painter(&image);
    stack.render(&painter);
    painter.end();
    frames.wall.push_back(bench::millisecondsSince(start));
    frames.cpu.push_back(threadCpuMilliseconds() - cpu);
}

bool sameFrames(const views::DiagramStack& stack) {
    const model::DiagramViewport a = stack.diagramAt(0).viewport();
    const model::DiagramViewport b = stack.diagramAt(1).viewport();
    return a.firstFrame == b.firstFrame && a.lastFrame == b.lastFrame;
}

} // namespace

int main(int argc, char** argv) {
    unsigned tracks = 300000, groups = 1200000, frames = 151, repeats = 20;
    std::string imagePath, unusedPath;
    if (!bench::parseArguments(argc, argv, unusedPath,
                               {{"--tracks", bench::into(tracks)},
                                {"--groups", bench::into(groups)},
                                {"--frames", bench::into(frames)},
                                {"--repeats", bench::into(repeats)},
                                {"--image", bench::into(imagePath)}}) ||
        !unusedPath.empty() || repeats == 0)
        return bench::usage(kSynopsis);
    qputenv("QT_QPA_PLATFORM", "offscreen");
    int qtArgc = 1;
    QApplication application(qtArgc, argv);

    views::DiagramStack stack;
    stack.setRows({{1, QStringLiteral("run A"), QColor(0, 137, 123)},
                   {2, QStringLiteral("run B"), QColor(245, 124, 0)}});
    stack.resize(kStackSize);
    stack.show();
    QApplication::processEvents();
    auto start = Clock::now();
    double buildSeconds = 0.0;
    std::size_t lines = 0, bands = 0;
    for (const model::ClusterRunId run : {model::ClusterRunId(1), model::ClusterRunId(2)}) {
        auto graph = tests::randomTrackingGraph(
            {.tracks = tracks, .flowGroups = groups, .frames = frames}, 2025 + run);
        auto trackData = std::make_shared<model::ClusterTracks>(std::move(graph.tracks));
        auto groupData = std::make_shared<model::FlowGroups>(std::move(graph.groups));
        std::vector<std::uint32_t> shownGroups(groupData->groupCount());
        std::iota(shownGroups.begin(), shownGroups.end(), 0u);
        const auto built = Clock::now();
        auto scene = std::make_shared<const views::EvolutionDiagramScene>(
            views::EvolutionDiagramScene::Input{
                trackData,
                groupData,
                std::move(shownGroups),
                model::idOrderLayout(*trackData, std::vector<bool>(tracks, true)),
                {}});
        buildSeconds += bench::secondsSince(built);
        lines += scene->lines().size();
        bands += scene->bands().size();
        stack.setScene(run, scene, QString());
    }
    const double setupSeconds = bench::secondsSince(start);
    stack.setCurrentFrame(frames / 2);

    views::EvolutionDiagram& top = stack.diagramAt(0);
    views::EvolutionDiagram& bottom = stack.diagramAt(1);
    QImage image(kStackSize, QImage::Format_ARGB32_Premultiplied);
    bool synchronised = true;
    nlohmann::json views;
    double worst = 0.0;
    // The views of coalesce_bench_diagram_view, in both diagrams over the same frames: all of
    // it; an eighth of the frames and a 64th of the height; ten frames and 150 units.
    const auto viewOf = [](const QRectF& bounds, double frames, double units) {
        const QPointF centre = bounds.center();
        return model::DiagramViewport{centre.x() - frames / 2, centre.x() + frames / 2,
                                      centre.y() - units / 2, centre.y() + units / 2};
    };
    const QRectF whole = top.scene().bounds();
    for (const auto& [name, share] : {std::pair{"fit", 0.0}, {"mid", 1.0 / 8}, {"deep", -1.0}}) {
        stack.fit();
        for (views::EvolutionDiagram* diagram : {&top, &bottom}) {
            const QRectF bounds = diagram->scene().bounds();
            if (share > 0.0)
                diagram->setViewport(viewOf(bounds, whole.width() * share, bounds.height() / 64));
            else if (share < 0.0)
                diagram->setViewport(viewOf(bounds, 10.0, 150.0));
        }
        const QPointF centre = top.plotRect().center();
        const auto wheel = [&](views::EvolutionDiagram& diagram, int steps) {
            QWheelEvent event(centre, diagram.mapToGlobal(centre), QPoint(), QPoint(0, 120 * steps),
                              Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(&diagram, &event);
        };
        Frames first;
        frameAfter([] {}, stack, image, first);
        Frames zoom, pan;
        for (unsigned i = 0; i < repeats; ++i) {
            frameAfter([&] { wheel(top, i % 2 == 0 ? 1 : -1); }, stack, image, zoom);
            synchronised = synchronised && sameFrames(stack);
        }
        const QPoint from = bottom.plotRect().center().toPoint();
        QPoint at = from;
        const auto send = [&](QEvent::Type type, QPoint where, Qt::MouseButtons buttons) {
            QMouseEvent event(type, where, bottom.mapToGlobal(where), Qt::MiddleButton, buttons,
                              Qt::NoModifier);
            QApplication::sendEvent(&bottom, &event);
        };
        send(QEvent::MouseButtonPress, from, Qt::MiddleButton);
        for (unsigned i = 0; i < repeats; ++i) {
            const int sign = (i / 4) % 2 == 0 ? 1 : -1;
            at += QPoint(23 * sign, 11 * sign);
            frameAfter([&] { send(QEvent::MouseMove, at, Qt::MiddleButton); }, stack, image, pan);
            synchronised = synchronised && sameFrames(stack);
        }
        send(QEvent::MouseButtonRelease, at, Qt::NoButton);
        if (!imagePath.empty() && std::string(name) == "mid")
            image.save(QString::fromStdString(imagePath));
        worst = std::max({worst, bench::median(zoom.cpu), bench::median(pan.cpu)});
        views[name] = {{"first_frame_ms", first.wall.front()},
                       {"frames_in_view", top.viewport().lastFrame - top.viewport().firstFrame},
                       {"lines_in_view", top.drawnItems().lines + bottom.drawnItems().lines},
                       {"bands_in_view", top.drawnItems().bands + bottom.drawnItems().bands},
                       {"zoom_frame", zoom.json()},
                       {"pan_frame", pan.json()}};
    }
    const nlohmann::json result = {{"benchmark", "diagram_stack"},
                                   {"diagrams", 2},
                                   {"tracks_each", tracks},
                                   {"flow_groups_each", groups},
                                   {"frames", frames},
                                   {"stack", "1600x900"},
                                   {"lines", lines},
                                   {"bands", bands},
                                   {"scene_build_s", buildSeconds},
                                   {"setup_s", setupSeconds},
                                   {"views", views},
                                   {"same_frames_after_every_event", synchronised},
                                   {"worst_median_frame_cpu_ms", worst},
                                   {"frame_ratio_to_target", worst / kFrameTargetMs}};
    std::printf("%s\n", result.dump().c_str());
    return 0;
}

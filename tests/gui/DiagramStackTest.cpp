// Stacked evolution diagrams in the real main window headless (xvfb-run, Mesa llvmpipe), on the
// demo trajectory clustered by a geometric and a distance criterion and the two compared: the
// dock shows one diagram per compared run under its title, on one time axis — a wheel zoom or
// a pan along time in one gives the other the same frames, the time cursor is at the same frame
// in both and a click on the axis sets it; a line clicked in one run selects its track there
// (making that run active) and shades the lines sharing its molecules in the other, by the
// share they hold; aligning the second run to the first (the dock's box, an undo step) brings
// matched tracks level. Without a comparison the dock is back to the active run's single
// diagram.
// Prints the crossings and the alignment of the distance run laid out on its own and aligned.
// Set COALESCE_SCREENSHOT_DIR to keep the dock's image (stacked-diagrams.png).

#include "algorithms/DiagramCrossings.h"
#include "algorithms/TrackAnchors.h"
#include "app/DiagramLayoutController.h"
#include "model/DiagramFilter.h"
#include "model/SelectionAtFrame.h"
#include "model/Workbench.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/DiagramLines.h"
#include "tests/support/LinkedViewsHarness.h"
#include "views/DiagramPanel.h"
#include "views/DiagramStyle.h"

#include <QCheckBox>
#include <QDockWidget>
#include <QLabel>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

namespace coalesce {
namespace {

constexpr int kJobTimeoutMs = 120000; // indexing, inflating, layouts and the first frame
constexpr std::size_t kFrame = 80;    // late, with many clusters

using Scene = views::EvolutionDiagramScene;

// How far run B's tracks lie from where their molecules are in run A's diagram (their anchors),
// as a fraction of A's height: the mean over B's tracks with an anchor, each track counted once
// (`weighted`: by the molecules it shares, which the few large droplets dominate).
double misalignment(const model::ClusterRun& a, const model::DiagramLayout& layoutA,
                    const model::ClusterRun& b, const model::DiagramLayout& layoutB,
                    bool weighted = false) {
    model::ProgressToken progress;
    const auto anchors = algorithms::trackAnchors(algorithms::LabelledTracks::of(a), layoutA,
                                                  algorithms::LabelledTracks::of(b), progress);
    double sum = 0.0, weight = 0.0;
    for (std::uint32_t t = 0; t < anchors.size(); ++t)
        if (anchors[t].exists() && layoutB.shows(t)) {
            const double w = weighted ? anchors[t].molecules : 1.0;
            sum += w * std::abs(layoutB.centre[t] - anchors[t].centre);
            weight += w;
        }
    return weight > 0.0 ? sum / weight / layoutA.height : 0.0;
}

} // namespace

class DiagramStackTest : public QObject, public tests::LinkedViewsHarness {
    Q_OBJECT

private:
    std::shared_ptr<const model::ClusterRun> a_, b_;
    model::ClusterRunId aId_ = model::kNoClusterRun, bId_ = model::kNoClusterRun;

    views::DiagramPanel& panel() { return window().diagramPanel(); }
    views::DiagramStack& stack() { return panel().stack(); }
    views::EvolutionDiagram& top() { return stack().diagramAt(0); }
    views::EvolutionDiagram& bottom() { return stack().diagramAt(1); }
    void compare(bool aligned) {
        workbench_->setComparison(workbench_->currentDataSetId(),
                                  model::ComparisonSetup{{aId_, bId_}, aligned, {}});
    }
    // Until both diagrams show their runs' laid-out scenes (the layouts run as jobs).
    bool waitForScenes() {
        return tests::eventually(
            [&] {
                return window().jobs().isIdle() && stack().size() == 2 &&
                       &top().scene().tracks() == &a_->tracks() &&
                       &bottom().scene().tracks() == &b_->tracks() &&
                       !top().scene().lines().empty() && !bottom().scene().lines().empty();
            },
            kJobTimeoutMs);
    }
    static QPoint pixelOnLine(const views::EvolutionDiagram& diagram, std::uint32_t track) {
        return tests::pixelOnLine(diagram, track, kFrame);
    }
    // A's track of its largest cluster at kFrame, and B's track holding most of its molecules.
    std::pair<std::uint32_t, std::uint32_t> matchedPair() {
        const std::uint32_t cluster = bySize(*a_, kFrame).front();
        const std::vector<std::int64_t> members =
            a_->clusterMembers(kFrame, std::vector<std::uint32_t>{cluster});
        const std::vector<std::uint32_t> labels = b_->labels().labelsFor(kFrame, members);
        std::vector<std::size_t> held(b_->labels().clusterCount(kFrame) + 1, 0);
        for (const std::uint32_t k : labels)
            ++held[k];
        const auto most =
            std::uint32_t(std::max_element(held.begin() + 1, held.end()) - held.begin());
        return {a_->tracks().trackOf(kFrame, cluster), b_->tracks().trackOf(kFrame, most)};
    }
    static bool sameFrames(const model::DiagramViewport& x, const model::DiagramViewport& y) {
        return x.firstFrame == y.firstFrame && x.lastFrame == y.lastFrame;
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-diagram-stack-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        a_ = tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=geometric");
        aId_ = workbench_->activeClusterRun();
        b_ = tests::addComputedRun(*workbench_, "distance:cutoff=1.5,name=distance");
        bId_ = workbench_->activeClusterRun();
        QVERIFY(a_ && b_ && aId_ != bId_);
        showFrame(kFrame);
        auto* dock = child<QDockWidget>("diagramDock");
        dock->setFloating(true);
        dock->resize(1400, 860);
        dock->raise();
        compare(false);
        QVERIFY(waitForScenes());
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void theDockShowsOneDiagramPerComparedRunUnderItsTitleOnOneTimeAxis() {
        QCOMPARE(stack().size(), std::size_t(2));
        QCOMPARE(stack().runAt(0), aId_);
        QCOMPARE(stack().runAt(1), bId_);
        const model::DiagramFilter filter;
        QCOMPARE(bottom().scene().lines().size(),
                 std::size_t(std::ranges::count(filter.shownTracks(b_->tracks()), true)));
        QStringList titles;
        for (QLabel* label : stack().findChildren<QLabel*>())
            if (label->isVisible())
                titles << label->text();
        QVERIFY2(titles.contains(QString::fromStdString(a_->info().title)) &&
                     titles.contains(QString::fromStdString(b_->info().title)),
                 qPrintable(titles.join(" | ")));
        QVERIFY(!top().isTimeAxisVisible() && bottom().isTimeAxisVisible());
        QVERIFY(top().isVisible() && bottom().isVisible() && top().height() > 200 &&
                bottom().height() > 200);
        // Both fitted, over the same frames, the plots one above the other.
        QVERIFY(sameFrames(top().viewport(), bottom().viewport()));
        QCOMPARE(top().plotRect().left(), bottom().plotRect().left());
        QCOMPARE(top().plotRect().width(), bottom().plotRect().width());
    }

    void wheelZoomingOneDiagramGivesTheOtherTheSameFrames() {
        stack().fit();
        const model::DiagramViewport before = top().viewport();
        const model::DiagramViewport otherBefore = bottom().viewport();
        const QPointF at = top().plotRect().center() + QPointF(-150.0, 0.0);
        QWheelEvent wheel(at, top().mapToGlobal(at), QPoint(), QPoint(0, 2 * 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(&top(), &wheel);
        const model::DiagramViewport zoomed = top().viewport();
        QVERIFY(zoomed.lastFrame - zoomed.firstFrame <
                0.7 * (before.lastFrame - before.firstFrame));
        QVERIFY(sameFrames(bottom().viewport(), zoomed));
        // The other's tracks stay as they were: time is shared, tracks are not.
        QCOMPARE(bottom().viewport().top, otherBefore.top);
        QCOMPARE(bottom().viewport().bottom, otherBefore.bottom);
        // Both kept in their runs' states (sessions save them).
        QVERIFY(sameFrames(*workbench_->diagramState(aId_).viewport, zoomed));
        QVERIFY(sameFrames(*workbench_->diagramState(bId_).viewport, zoomed));
    }

    void panningAlongTimeInOneDiagramPansTheOtherAlike() {
        const model::DiagramViewport before = bottom().viewport();
        const double scale = bottom().transform().scaleX();
        const QPoint from = bottom().plotRect().center().toPoint();
        QTest::mousePress(&bottom(), Qt::MiddleButton, Qt::NoModifier, from);
        for (int i = 1; i <= 6; ++i)
            QTest::mouseMove(&bottom(), from + QPoint(20 * i, 0));
        QTest::mouseRelease(&bottom(), Qt::MiddleButton, Qt::NoModifier, from + QPoint(120, 0));
        const model::DiagramViewport panned = bottom().viewport();
        QVERIFY(std::abs((before.firstFrame - panned.firstFrame) - 120.0 / scale) < 1e-6);
        QVERIFY(sameFrames(top().viewport(), panned));
        QVERIFY(sameFrames(*workbench_->diagramState(aId_).viewport, panned));
        stack().fit();
        QVERIFY(top().isFitted() && bottom().isFitted());
    }

    void theTimeCursorIsAtTheSameFrameInBothAndAClickOnTheAxisSetsIt() {
        const double x = bottom().transform().pixelX(40.0);
        const QPoint onAxis(int(std::lround(x)), int(bottom().axisRect().center().y()));
        QTest::mouseClick(&bottom(), Qt::LeftButton, Qt::NoModifier, onAxis);
        QCOMPARE(workbench_->currentFrameIndex(), std::size_t(40));
        QCOMPARE(top().currentFrame(), std::size_t(40));
        QCOMPARE(bottom().currentFrame(), std::size_t(40));
        // Drawn in both at the same x: a column of cursor blue down each plot.
        for (views::EvolutionDiagram* diagram : {&top(), &bottom()}) {
            const QImage image = diagram->grab().toImage();
            const int column = int(std::lround(diagram->transform().pixelX(40.0)));
            int blue = 0;
            for (int y = int(diagram->plotRect().top()); y < int(diagram->plotRect().bottom()); ++y)
                blue += std::ranges::any_of(std::array{-1, 0}, [&](int dx) {
                    return tests::nearColour(image.pixel(column + dx, y),
                                             views::DiagramStyle::kTimeCursor, 20);
                });
            QVERIFY2(blue > 0.9 * diagram->plotRect().height(),
                     qPrintable(QStringLiteral("%1 blue rows of %2")
                                    .arg(blue)
                                    .arg(diagram->plotRect().height())));
        }
        QCOMPARE(top().transform().pixelX(40.0), bottom().transform().pixelX(40.0));
        showFrame(kFrame);
    }

    void clickingALineInOneRunSelectsItThereAndShadesTheLinesSharingItInTheOther() {
        QCOMPARE(workbench_->activeClusterRun(), bId_);
        workbench_->setSelection({});
        const QImage plain = bottom().grab().toImage();
        const auto [trackA, trackB] = matchedPair();
        const int steps = history().count();
        QTest::mouseClick(&top(), Qt::LeftButton, Qt::NoModifier, pixelOnLine(top(), trackA));

        // A step that makes A active, and one that selects its track.
        QCOMPARE(workbench_->activeClusterRun(), aId_);
        QCOMPARE(history().count(), steps + 2);
        const model::Selection selection = workbench_->selection();
        QCOMPARE(selection,
                 model::Selection::ofTracks(workbench_->currentDataSetId(), aId_, *a_, {trackA}));
        QCOMPARE(top().highlight().selectedTracks, Clusters{trackA});
        QVERIFY(top().highlight().overlap.empty());
        QVERIFY(bottom().highlight().selectedTracks.empty());
        const std::vector<double> expected = model::trackOverlap(selection, *b_);
        QCOMPARE(bottom().highlight().overlap.size(), expected.size());
        for (std::size_t t = 0; t < expected.size(); ++t)
            QVERIFY(std::abs(bottom().highlight().overlap[t] - expected[t]) < 1e-6);
        QVERIFY(bottom().highlight().overlapOf(trackB) > 0.5f);

        // In B's pixels: reddened where its lines share the selection, and only there.
        const QImage shaded = bottom().grab().toImage();
        QRegion shadedLines;
        for (const Scene::Line& line : bottom().scene().lines())
            if (bottom().highlight().overlapOf(line.track) > 0.0f)
                shadedLines += bottom()
                                   .transform()
                                   .toPixel(bottom().scene().boundingBox(line))
                                   .toAlignedRect()
                                   .adjusted(-2, -4, 2, 4);
        int reddened = 0, onShadedLines = 0;
        for (int y = 0; y < shaded.height(); ++y)
            for (int x = 0; x < shaded.width(); ++x) {
                const QRgb now = shaded.pixel(x, y), was = plain.pixel(x, y);
                if (now == was || qRed(now) - qBlue(now) < 30)
                    continue;
                ++reddened;
                onShadedLines += shadedLines.contains(QPoint(x, y));
            }
        QVERIFY2(reddened > 50 && onShadedLines == reddened,
                 qPrintable(QStringLiteral("%1 reddened pixels, %2 on shaded lines")
                                .arg(reddened)
                                .arg(onShadedLines)));
    }

    void aligningTheSecondRunToTheFirstBringsMatchedTracksLevel() {
        const auto layoutA = window().diagramLayout().layoutOf(aId_);
        const auto independent = window().diagramLayout().layoutOf(bId_);
        QVERIFY(layoutA && independent);
        // The dock's box: an undo step of the comparison set-up.
        auto* align = child<QCheckBox>("diagramAlignToFirst");
        QVERIFY(align->isVisible() && !align->isChecked());
        const int steps = history().count();
        align->click();
        QVERIFY(workbench_->comparison(workbench_->currentDataSetId()).alignToFirst);
        QCOMPARE(history().count(), steps + 1);
        history().undo();
        QVERIFY(!workbench_->comparison(workbench_->currentDataSetId()).alignToFirst);
        QVERIFY(!align->isChecked());
        history().redo();
        QVERIFY(align->isChecked());
        QVERIFY(tests::eventually(
            [&] {
                const auto now = window().diagramLayout().layoutOf(bId_);
                return window().jobs().isIdle() && now && !(*now == *independent);
            },
            kJobTimeoutMs));
        QVERIFY(waitForScenes());
        const model::DiagramLayout aligned = *window().diagramLayout().layoutOf(bId_);

        const auto [trackA, trackB] = matchedPair();
        const auto pairGap = [&](const model::DiagramLayout& layoutB) {
            return std::abs(layoutB.centre[trackB] - layoutA->centre[trackA]) / layoutA->height;
        };
        const double before = misalignment(*a_, *layoutA, *b_, *independent);
        const double after = misalignment(*a_, *layoutA, *b_, aligned);
        const model::DiagramFilter filter;
        const std::vector<bool> shown = filter.shownTracks(b_->tracks());
        const std::vector<std::uint32_t> groups = filter.shownGroups(b_->flowGroups(), shown);
        const auto crossings = [&](const model::DiagramLayout& layout) {
            return algorithms::weightedCrossings(b_->tracks(), b_->flowGroups(), groups, layout);
        };
        qInfo("distance run aligned to geometric: misalignment %.4f independent, %.4f aligned "
              "(molecule-weighted %.4f, %.4f); matched pair #%u/#%u %.4f -> %.4f; heights %.0f "
              "(geometric), %.0f independent, %.0f aligned; weighted crossings %.0f independent, "
              "%.0f aligned, %.0f ID order",
              before, after, misalignment(*a_, *layoutA, *b_, *independent, true),
              misalignment(*a_, *layoutA, *b_, aligned, true), trackA, trackB,
              pairGap(*independent), pairGap(aligned), layoutA->height, independent->height,
              aligned.height, crossings(*independent), crossings(aligned),
              crossings(model::idOrderLayout(b_->tracks(), shown)));
        QVERIFY(after < 0.5 * before);
        QVERIFY(pairGap(aligned) < pairGap(*independent));
        QVERIFY(crossings(aligned) <= crossings(model::idOrderLayout(b_->tracks(), shown)));
        // The picture: the third droplet of the geometric run selected.
        std::vector<std::uint32_t> bulk(a_->tracks().trackCount());
        std::iota(bulk.begin(), bulk.end(), 0u);
        const auto molecules = [&](std::uint32_t t) {
            const auto sizes = a_->tracks().track(t).sizes;
            return std::accumulate(sizes.begin(), sizes.end(), std::uint64_t{0});
        };
        std::ranges::sort(bulk, std::greater{}, molecules);
        const std::uint32_t droplet = bulk.at(2);
        workbench_->setSelection(
            model::Selection::ofTracks(workbench_->currentDataSetId(), aId_, *a_, {droplet}));
        // The distance run needs more room for the same droplets (its lines are thicker and it
        // has more of them): its diagram zoomed to the part that holds the matches.
        model::DiagramViewport level = bottom().viewport();
        level.top = top().viewport().top;
        level.bottom = level.top + 1.6 * (top().viewport().bottom - top().viewport().top);
        bottom().setViewport(level);
        keepWidgetScreenshot(panel(), QStringLiteral("stacked-diagrams.png"));
        bottom().fit();
    }

    void withoutAComparisonTheDockShowsTheActiveRunAlone() {
        // The second run active: its scene moves to the single diagram, which showed the first.
        workbench_->setActiveClusterRun(bId_);
        workbench_->setComparison(workbench_->currentDataSetId(), {});
        QCOMPARE(stack().size(), std::size_t(1));
        QCOMPARE(stack().runAt(0), bId_);
        QVERIFY(panel().diagram().isTimeAxisVisible());
        QVERIFY(tests::eventually(
            [&] {
                return window().jobs().isIdle() &&
                       &panel().diagram().scene().tracks() == &b_->tracks();
            },
            kJobTimeoutMs));
        // The first run's selected droplet shades it, as before.
        QVERIFY(panel().diagram().highlight().selectedTracks.empty());
        QCOMPARE(panel().diagram().highlight().overlap.size(), b_->tracks().trackCount());
        QVERIFY(!child<QCheckBox>("diagramAlignToFirst")->isVisible());
    }
};

} // namespace coalesce

int main(int argc, char** argv) {
    return coalesce::tests::runMainWindowTest<coalesce::DiagramStackTest>(argc, argv);
}

#include "DiagramStackTest.moc"

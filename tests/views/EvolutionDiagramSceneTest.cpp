// The evolution diagram's geometry: lines and bands where the layout and the flow groups put
// them, hit tests that find the topmost item and miss empty space, rectangle queries, culling,
// and on a large random graph agreement with a brute-force look at every item.
#include "views/EvolutionDiagramScene.h"

#include "tests/support/RandomDiagramScene.h"
#include "tests/support/SmallDiagram.h"

#include <gtest/gtest.h>
#include <numeric>
#include <random>

using namespace coalesce;
using Scene = views::EvolutionDiagramScene;

namespace {

Scene::Input smallInput() {
    return tests::smallDiagramInput();
}

constexpr QSizeF kExact{0.0, 0.0};

} // namespace

TEST(EvolutionDiagramSceneTest, PlacesLinesAtTheLayoutAndBandsBetweenThem) {
    const Scene scene(smallInput());
    ASSERT_EQ(scene.lines().size(), 3u);
    EXPECT_FLOAT_EQ(scene.lines()[1].centre, 5.5f);
    EXPECT_FLOAT_EQ(scene.halfThickness(scene.lines()[1], 2), 2.0f);
    EXPECT_EQ(scene.lines()[1].start, Scene::LineEnd::Vapour);
    EXPECT_EQ(scene.lines()[2].start, Scene::LineEnd::Track);
    EXPECT_EQ(scene.lines()[2].startPartner, 1u);
    EXPECT_EQ(scene.lines()[1].splits, 1u);
    ASSERT_EQ(scene.bands().size(), 2u);
    const Scene::Band& band = scene.bands()[0];
    EXPECT_FLOAT_EQ(band.y0, 1.5f);
    EXPECT_FLOAT_EQ(band.y1, 5.5f);
    EXPECT_FLOAT_EQ(band.half, 1.0f);
    EXPECT_DOUBLE_EQ(Scene::bandCentreAt(band, 1.5), 3.5);
    EXPECT_EQ(scene.bounds(), QRectF(QPointF(-0.5, 0.0), QPointF(4.5, 10.0)));
    ASSERT_EQ(scene.marks().size(), 1u);
    EXPECT_EQ(scene.marks()[0].kind, Scene::Mark::Kind::Split);
    EXPECT_EQ(scene.marks()[0].frame, 2u);
}

TEST(EvolutionDiagramSceneTest, HitTestFindsTheLineUnderThePoint) {
    const Scene scene(smallInput());
    EXPECT_EQ(scene.hitTest({2.5, 1.5}, kExact), (Scene::Item{Scene::ItemKind::Line, 0}));
    EXPECT_EQ(scene.hitTest({2.0, 7.4}, kExact), (Scene::Item{Scene::ItemKind::Line, 1}));
}

TEST(EvolutionDiagramSceneTest, HitTestFindsABandBetweenLines) {
    const Scene scene(smallInput());
    EXPECT_EQ(scene.hitTest({1.5, 3.3}, kExact), (Scene::Item{Scene::ItemKind::Band, 0}));
}

TEST(EvolutionDiagramSceneTest, HitTestPrefersTheLineDrawnOverABand) {
    const Scene scene(smallInput());
    // Inside band 0 near its end and inside line 1.
    EXPECT_EQ(scene.hitTest({1.9, 5.4}, kExact), (Scene::Item{Scene::ItemKind::Line, 1}));
}

TEST(EvolutionDiagramSceneTest, HitTestMissesEmptySpace) {
    const Scene scene(smallInput());
    EXPECT_FALSE(scene.hitTest({4.2, 5.5}, {0.2, 0.2}));
    EXPECT_FALSE(scene.hitTest({0.0, 5.5}, {0.1, 0.1})); // line 1 begins at x = 0.5
    EXPECT_FALSE(scene.hitTest({2.5, 2.8}, kExact));     // between line 0 and the band's end
    EXPECT_FALSE(scene.hitTest({-3.0, 1.5}, {0.5, 0.5}));
}

TEST(EvolutionDiagramSceneTest, HitTestTakesTheNearestItemWithinTheTolerance) {
    const Scene scene(smallInput());
    // 0.3 below line 0's lower edge (2.5), far from the band at x = 3.2.
    EXPECT_EQ(scene.hitTest({3.2, 2.8}, {0.1, 0.4}), (Scene::Item{Scene::ItemKind::Line, 0}));
    EXPECT_FALSE(scene.hitTest({3.2, 2.8}, {0.1, 0.2}));
}

TEST(EvolutionDiagramSceneTest, RectangleFindsTheTracksWhoseOutlineItMeets) {
    const Scene scene(smallInput());
    EXPECT_EQ(scene.tracksIn(QRectF(0.8, 0.0, 1.0, 10.0)), (std::vector<std::uint32_t>{0, 1}));
    EXPECT_EQ(scene.tracksIn(QRectF(4.0, 10.0, -1.0, -3.0)), (std::vector<std::uint32_t>{1, 2}));
    EXPECT_TRUE(scene.tracksIn(QRectF(0.0, 8.0, 1.0, 2.0)).empty());
}

TEST(EvolutionDiagramSceneTest, CullingKeepsWhatMeetsTheView) {
    const Scene scene(smallInput());
    const Scene::Visible visible = scene.itemsIn(QRectF(3.6, 8.0, 1.0, 2.0));
    EXPECT_EQ(visible.lines, (std::vector<std::uint32_t>{2}));
    EXPECT_EQ(visible.bands, (std::vector<std::uint32_t>{1}));
    const Scene::Visible all = scene.itemsIn(scene.bounds());
    EXPECT_EQ(all.lines.size(), 3u);
    EXPECT_EQ(all.bands.size(), 2u);
}

TEST(EvolutionDiagramSceneTest, LeavesOutTracksTheLayoutHidesAndTheirGroups) {
    Scene::Input input = smallInput();
    input.layout = model::idOrderLayout(*input.tracks, {true, false, true});
    const Scene scene(std::move(input));
    EXPECT_EQ(scene.lines().size(), 2u);
    EXPECT_FALSE(scene.lineOfTrack(1));
    EXPECT_TRUE(scene.bands().empty());
}

TEST(EvolutionDiagramSceneTest, AnEmptySceneHitsNothing) {
    const Scene scene;
    EXPECT_FALSE(scene.hitTest({0.0, 0.0}, {1.0, 1.0}));
    EXPECT_TRUE(scene.tracksIn(QRectF(-10, -10, 20, 20)).empty());
    EXPECT_TRUE(scene.bounds().isNull());
}

// On a graph of thousands of items, the index must not lose any: every point's hit is the
// topmost item whose exact shape contains it, and culling keeps every item whose box meets
// the view.
class LargeSceneTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scene_ = tests::randomDiagramScene({.tracks = 3000, .flowGroups = 12000}, 7).release();
    }
    static void TearDownTestSuite() { delete scene_; }
    static inline Scene* scene_ = nullptr;
};

TEST_F(LargeSceneTest, HitTestAgreesWithEveryItemsExactShape) {
    const Scene& scene = *scene_;
    ASSERT_GT(scene.bands().size(), 10000u);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        // Near a random line or band: a uniform point would mostly land in the empty corners
        // of the ID order's diagonal.
        QPointF p;
        if (i % 2 == 0) {
            const Scene::Line& line = scene.lines()[random() % scene.lines().size()];
            p = QPointF(line.left() - 0.5 + (line.frames + 1) * (unit(random) + 1) / 2,
                        line.centre + 3 * line.maxHalf * unit(random));
        } else {
            const Scene::Band& band = scene.bands()[random() % scene.bands().size()];
            const double x = band.x0 + (band.x1 - band.x0) * (unit(random) + 1) / 2;
            p = QPointF(x, Scene::bandCentreAt(band, x) + 3 * band.half * unit(random));
        }
        std::optional<Scene::Item> topmost;
        for (std::uint32_t b = 0; b < scene.bands().size(); ++b) {
            const Scene::Band& band = scene.bands()[b];
            if (p.x() >= band.x0 && p.x() <= band.x1 &&
                std::abs(p.y() - Scene::bandCentreAt(band, p.x())) <= band.half)
                topmost = Scene::Item{Scene::ItemKind::Band, b};
        }
        for (std::uint32_t l = 0; l < scene.lines().size(); ++l) {
            const Scene::Line& line = scene.lines()[l];
            if (p.x() >= line.left() && p.x() <= line.right() &&
                std::abs(p.y() - line.centre) <= scene.halfThicknessAt(line, p.x()))
                topmost = Scene::Item{Scene::ItemKind::Line, l};
        }
        EXPECT_EQ(scene.hitTest(p, kExact), topmost) << p.x() << ", " << p.y();
        hits += topmost.has_value();
    }
    EXPECT_GT(hits, 200); // the points do land on items, not only in gaps
}

TEST_F(LargeSceneTest, CullingKeepsEveryItemInViewAndNoneWhoseBoxMissesIt) {
    const Scene& scene = *scene_;
    // ID order runs diagonally: tracks at 40 % of the height live around 40 % of the frames.
    const QRectF view(0.4 * scene.frameCount() - 6.3, scene.bounds().height() * 0.4, 12.0, 300.0);
    const Scene::Visible visible = scene.itemsIn(view);
    const auto kept = [](const std::vector<std::uint32_t>& list, std::uint32_t i) {
        return std::ranges::binary_search(list, i);
    };
    const auto overlaps = [&view](double lo, double hi) {
        return hi >= view.top() && lo <= view.bottom();
    };
    std::size_t inView = 0;
    for (std::uint32_t l = 0; l < scene.lines().size(); ++l) {
        const Scene::Line& line = scene.lines()[l];
        const double x0 = std::max(view.left(), line.left());
        const double x1 = std::min(view.right(), line.right());
        const double half = x0 <= x1 ? scene.maxHalfThicknessOver(line, x0, x1) : 0.0;
        const bool shown = x0 <= x1 && overlaps(line.centre - half, line.centre + half);
        EXPECT_TRUE(!shown || kept(visible.lines, l)) << "line " << l;
        EXPECT_TRUE(scene.boundingBox(line).intersects(view) || !kept(visible.lines, l))
            << "line " << l;
        inView += shown;
    }
    for (std::uint32_t b = 0; b < scene.bands().size(); ++b) {
        const Scene::Band& band = scene.bands()[b];
        bool shown = false;
        for (int step = 0; step <= 400 && !shown; ++step) {
            const double x = band.x0 + (band.x1 - band.x0) * step / 400.0;
            const double y = Scene::bandCentreAt(band, x);
            shown = x >= view.left() && x <= view.right() && overlaps(y - band.half, y + band.half);
        }
        EXPECT_TRUE(!shown || kept(visible.bands, b)) << "band " << b;
        EXPECT_TRUE(scene.boundingBox(band).intersects(view) || !kept(visible.bands, b))
            << "band " << b;
        inView += shown;
    }
    EXPECT_GT(inView, 50u);
}

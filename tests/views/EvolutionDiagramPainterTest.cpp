// The evolution diagram's level of detail: at most the allowed number of lines become paths
// and they are the thickest; sub-pixel items beyond the work budget are thinned out and
// none are without a budget; what the rasteriser draws lies where the exact hit test finds
// the items, at any level of detail.
#include "views/EvolutionDiagramPainter.h"

#include "tests/support/GuiApplicationEnvironment.h"
#include "tests/support/RandomDiagramScene.h"

#include <QImage>
#include <QPainter>
#include <gtest/gtest.h>
#include <limits>
#include <numeric>
#include <random>

using namespace coalesce;
using Scene = views::EvolutionDiagramScene;
using views::DiagramDetail;
using views::DiagramTransform;

namespace {

const auto* const environment =
    ::testing::AddGlobalTestEnvironment(new tests::GuiApplicationEnvironment);

class EvolutionDiagramPainterTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scene_ = tests::randomDiagramScene({.tracks = 20000, .flowGroups = 80000}, 5).release();
    }
    static void TearDownTestSuite() { delete scene_; }
    static inline Scene* scene_ = nullptr;

    static DiagramTransform fitted() {
        return {DiagramTransform::fitting(scene_->bounds()), QRectF(0, 0, 1200, 700)};
    }
    // Ten frames and 400 units of mid-run: lines a few pixels thick.
    static DiagramTransform zoomed() {
        const QPointF c = scene_->bounds().center();
        return {{c.x() - 5, c.x() + 5, c.y() - 200, c.y() + 200}, QRectF(0, 0, 1200, 700)};
    }
    static Scene::Visible visible(const DiagramTransform& t) {
        return scene_->itemsIn(t.toDiagram(t.plot));
    }
};

TEST_F(EvolutionDiagramPainterTest, TheThickestLinesBecomePathsUpToTheLimit) {
    const DiagramTransform t = zoomed();
    const Scene::Visible items = visible(t);
    const DiagramDetail detail = DiagramDetail::choose(*scene_, t, items, {10, 0, 0});
    std::vector<double> thickness;
    for (const std::uint32_t i : items.lines)
        thickness.push_back(2.0 * scene_->lines()[i].maxHalf * t.scaleY());
    const auto paths =
        std::ranges::count_if(thickness, [&](double p) { return p >= detail.linePathPixels; });
    ASSERT_GT(thickness.size(), 20u);
    EXPECT_LE(paths, 10);
    EXPECT_GT(paths, 0);
    // The paths are the thickest: none left out is thicker than one kept.
    double thinnestPath = std::numeric_limits<double>::infinity(), thickestOther = 0.0;
    for (const double p : thickness)
        (p >= detail.linePathPixels ? thinnestPath : thickestOther) =
            p >= detail.linePathPixels ? std::min(thinnestPath, p) : std::max(thickestOther, p);
    EXPECT_GE(thinnestPath, thickestOther);
    const DiagramDetail all = DiagramDetail::choose(*scene_, t, items, {100000, 0, 0});
    EXPECT_DOUBLE_EQ(all.linePathPixels, 1.0);
}

TEST_F(EvolutionDiagramPainterTest, SubPixelItemsAreThinnedOutBeyondTheBudgetOnly) {
    const DiagramTransform t = fitted();
    const Scene::Visible items = visible(t);
    const DiagramDetail thinned = DiagramDetail::choose(*scene_, t, items, {2500, 0, 50'000});
    EXPECT_GT(thinned.bandStride, 1u);
    EXPECT_GT(thinned.lineStride, 1u);
    EXPECT_FALSE(thinned.bandPaths);
    const DiagramDetail full = DiagramDetail::choose(*scene_, t, items, {2500, 0, 0});
    EXPECT_EQ(full.bandStride, 1u);
    EXPECT_EQ(full.lineStride, 1u);
    const DiagramDetail vector =
        DiagramDetail::choose(*scene_, zoomed(), visible(zoomed()), DiagramDetail::kVectorFile);
    EXPECT_TRUE(vector.bandPaths);
}

TEST_F(EvolutionDiagramPainterTest, RasterisedLinesLieWhereTheHitTestFindsThem) {
    // Every line rasterised (no paths), none thinned: each hit on a line's centre is ink.
    for (const DiagramTransform& t : {zoomed(), fitted()}) {
        const Scene::Visible items = visible(t);
        const DiagramDetail detail = DiagramDetail::choose(*scene_, t, items, {0, 0, 0});
        QImage image(t.plot.size().toSize(), QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        QPainter painter(&image);
        views::DiagramHighlight none;
        views::EvolutionDiagramPainter(*scene_, t, none)
            .paintItems(painter, t.plot.toAlignedRect(), detail, &items);
        painter.end();
        std::mt19937 random(9);
        int checked = 0;
        for (int attempt = 0; attempt < 20000 && checked < 200; ++attempt) {
            const Scene::Line& line = scene_->lines()[items.lines[random() % items.lines.size()]];
            const double x = line.firstFrame + double(random() % line.frames);
            const QPointF pixel = t.toPixel(QPointF(x, line.centre));
            if (!t.plot.adjusted(1, 1, -1, -1).contains(pixel))
                continue;
            const auto hit = scene_->hitTest(QPointF(x, line.centre), QSizeF(0, 0));
            ASSERT_TRUE(hit);
            ASSERT_EQ(hit->kind, Scene::ItemKind::Line);
            EXPECT_LT(qGray(image.pixel(pixel.toPoint())), 160) << x << ", " << line.centre;
            ++checked;
        }
        EXPECT_EQ(checked, 200);
    }
}

} // namespace

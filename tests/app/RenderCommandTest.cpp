// `coalesce render` as a script would run it: an image of the requested size showing the
// frame's particles, colouring by a named quantity, and errors that name what is wrong.
// Needs an X server with OpenGL 4.5 (ctest under xvfb-run).
#include "tests/support/CoalesceProcess.h"

#include <QImage>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace coalesce;

namespace {

const QString kDemo = QStringLiteral(COALESCE_TEST_DATA_DIR "/dev-small/traj.dump.gz");

class RenderCommand : public ::testing::Test {
protected:
    QTemporaryDir cache;
    tests::ProcessResult run(const QStringList& arguments) {
        return tests::runCoalesce(QStringList{"render"} + arguments, cache.path());
    }
};

// Pixels of the middle third that differ from the corner's background.
int coveredInTheMiddle(const QImage& image) {
    const QRgb background = image.pixel(1, image.height() - 2);
    int covered = 0;
    for (int y = image.height() / 3; y < 2 * image.height() / 3; ++y)
        for (int x = image.width() / 3; x < 2 * image.width() / 3; ++x)
            covered += image.pixel(x, y) != background;
    return covered;
}

} // namespace

TEST_F(RenderCommand, WritesTheFrameAtTheRequestedSize) {
    const QString out = cache.filePath("frame.png");
    const tests::ProcessResult r =
        run({kDemo, "--frame", "100", "--size", "320x180", "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("frame 100 (timestep 160000), 320x180")) << r.out.toStdString();
    const QImage image(out);
    ASSERT_EQ(image.size(), QSize(320, 180));
    EXPECT_GT(coveredInTheMiddle(image), 320 * 180 / 9 / 4);

    // Coloured by vx the particles change colour, the picture stays where it was.
    const QString coloured = cache.filePath("vx.png");
    ASSERT_EQ(
        run({kDemo, "--frame", "100", "--size", "320x180", "--out", coloured, "--colour-by", "vx"})
            .exitCode,
        0);
    const QImage byVx(coloured);
    ASSERT_EQ(byVx.size(), image.size());
    EXPECT_NE(byVx, image);
    EXPECT_GT(coveredInTheMiddle(byVx), 320 * 180 / 9 / 4);
}

// Ambient occlusion darkens by density: at strength 3 no pixel is brighter than at
// strength 0 (the same lighting, nothing occluded), many are darker, the outline is the same.
TEST_F(RenderCommand, AmbientOcclusionDarkensByItsStrength) {
    const QString open = cache.filePath("open.png"), occluded = cache.filePath("ao.png");
    for (const auto& [file, strength] : {std::pair{open, "0"}, std::pair{occluded, "3"}}) {
        const tests::ProcessResult r = run({kDemo, "--frame", "100", "--size", "320x180", "--out",
                                            file, "--ao", "--ao-strength", strength});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    }
    const QImage a(open), b(occluded);
    ASSERT_EQ(a.size(), b.size());
    const QRgb background = a.pixel(1, a.height() - 2);
    int particlePixels = 0, darker = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (a.pixel(x, y) == background) {
                EXPECT_EQ(b.pixel(x, y), background) << x << ", " << y;
                continue;
            }
            ++particlePixels;
            EXPECT_LE(qGray(b.pixel(x, y)), qGray(a.pixel(x, y)) + 1) << x << ", " << y;
            darker += qGray(b.pixel(x, y)) + 2 < qGray(a.pixel(x, y));
        }
    EXPECT_GT(darker, particlePixels / 4) << darker << " of " << particlePixels;
}

TEST_F(RenderCommand, ErrorsNameTheOptionOrTheFile) {
    const QString out = cache.filePath("x.png");
    const tests::ProcessResult column =
        run({kDemo, "--frame", "0", "--size", "64x64", "--out", out, "--colour-by", "colour"});
    EXPECT_EQ(column.exitCode, 1);
    EXPECT_TRUE(column.err.contains("cannot colour by 'colour'; this frame has:") &&
                column.err.contains("vx"))
        << column.err.toStdString();
    const tests::ProcessResult frame =
        run({kDemo, "--frame", "101", "--size", "64x64", "--out", out});
    EXPECT_EQ(frame.exitCode, 1);
    EXPECT_TRUE(frame.err.contains("has 101 frames (0 to 100), not frame 101"))
        << frame.err.toStdString();
    const tests::ProcessResult folder =
        run({kDemo, "--frame", "0", "--size", "64x64", "--out", cache.filePath("no/such/x.png")});
    EXPECT_EQ(folder.exitCode, 1);
    EXPECT_TRUE(folder.err.contains("cannot write the image")) << folder.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));

    for (const QStringList& arguments :
         {QStringList{kDemo, "--frame", "0", "--size", "64x64"},
          QStringList{kDemo, "--frame", "x", "--size", "64x64", "--out", out},
          QStringList{kDemo, "--frame", "0", "--size", "0x64", "--out", out},
          QStringList{kDemo, "--frame", "0", "--size", "64x64", "--out", out, "--ao-resolution",
                      "3"},
          QStringList{kDemo, "--frame", "0", "--size", "64x64", "--out", out, "--ao-strength",
                      "nan"}}) {
        const tests::ProcessResult r = run(arguments);
        EXPECT_EQ(r.exitCode, 2) << arguments.join(' ').toStdString() << "\n"
                                 << r.err.toStdString();
    }
}

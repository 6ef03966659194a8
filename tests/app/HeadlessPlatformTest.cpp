// `coalesce render` with no X server: with DISPLAY and WAYLAND_DISPLAY unset it draws through
// Mesa's surfaceless EGL by itself, the same image as under the X server that ctest runs
// in (xvfb-run); a platform the user chose is kept; without OpenGL 4.5 it says so.
#include "tests/support/CoalesceProcess.h"
#include "tests/support/ImageCoverage.h"

#include <QImage>
#include <QTemporaryDir>
#include <algorithm>
#include <cstdlib>
#include <gtest/gtest.h>

using namespace coalesce;

namespace {

const QString kDemo = QStringLiteral(COALESCE_TEST_DATA_DIR "/dev-small/traj.dump.gz");

void withoutWindowSystem(QProcessEnvironment& environment) {
    environment.remove("DISPLAY");
    environment.remove("WAYLAND_DISPLAY");
    environment.remove("QT_QPA_PLATFORM");
}

class HeadlessPlatform : public ::testing::Test {
protected:
    QTemporaryDir cache;
    tests::ProcessResult render(const QStringList& arguments,
                                const tests::EnvironmentChange& change = {}) {
        return tests::runCoalesce(QStringList{"render"} + arguments, cache.path(), change);
    }
};

// The largest difference of one channel between two images of the same size.
int largestChannelDifference(const QImage& a, const QImage& b) {
    const QImage x = a.convertToFormat(QImage::Format_RGBA8888);
    const QImage y = b.convertToFormat(QImage::Format_RGBA8888);
    int largest = 0;
    for (int row = 0; row < x.height(); ++row) {
        const uchar* p = x.constScanLine(row);
        const uchar* q = y.constScanLine(row);
        for (int i = 0; i < 4 * x.width(); ++i)
            largest = std::max(largest, std::abs(p[i] - q[i]));
    }
    return largest;
}

} // namespace

// Type colours with their legend, and colours by vx with the colour bar and ambient
// occlusion: shading, multisampling, the legend's text and the density volume all match.
TEST_F(HeadlessPlatform, WithoutAnXServerItDrawsTheImageTheXServerDraws) {
    if (qEnvironmentVariableIsEmpty("DISPLAY"))
        GTEST_SKIP() << "the image to compare with needs an X server (run ctest under xvfb-run)";
    const QStringList frame{kDemo, "--frame", "100", "--size", "320x180"};
    for (const QStringList& options : {QStringList{}, QStringList{"--colour-by", "vx", "--ao"}}) {
        const QString underX = cache.filePath("x.png"), withoutX = cache.filePath("egl.png");
        const tests::ProcessResult x = render(frame + QStringList{"--out", underX} + options);
        ASSERT_EQ(x.exitCode, 0) << x.err.toStdString();
        const tests::ProcessResult egl =
            render(frame + QStringList{"--out", withoutX} + options, withoutWindowSystem);
        ASSERT_EQ(egl.exitCode, 0) << egl.err.toStdString();
        EXPECT_TRUE(egl.out.contains("frame 100 (timestep 160000), 320x180"))
            << egl.out.toStdString();
        // No warnings from the EGL platform (eglfs, EGL) among the progress lines.
        EXPECT_FALSE(egl.err.toLower().contains("egl")) << egl.err.toStdString();

        const QImage a(underX), b(withoutX);
        ASSERT_EQ(b.size(), QSize(320, 180));
        EXPECT_GT(tests::coveredInTheMiddle(b), 320 * 180 / 9 / 4);
        EXPECT_LE(largestChannelDifference(a, b), 1) << options.join(' ').toStdString();
    }
}

TEST_F(HeadlessPlatform, APlatformTheUserChoseIsKept) {
    // Qt's offscreen platform has no OpenGL without an X server: the command says so
    // instead of switching to EGL behind the user's back.
    const tests::ProcessResult r =
        render({kDemo, "--frame", "0", "--size", "64x64", "--out", cache.filePath("o.png")},
               [](QProcessEnvironment& environment) {
                   withoutWindowSystem(environment);
                   environment.insert("QT_QPA_PLATFORM", "offscreen");
               });
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("no OpenGL context on the Qt platform offscreen"))
        << r.err.toStdString();
}

TEST_F(HeadlessPlatform, WithoutOpenGl45ItSaysWhatIsMissing) {
    // Mesa then offers OpenGL 3.3 at most, as an old driver would.
    const tests::ProcessResult r =
        render({kDemo, "--frame", "0", "--size", "64x64", "--out", cache.filePath("o.png")},
               [](QProcessEnvironment& environment) {
                   withoutWindowSystem(environment);
                   environment.insert("MESA_GL_VERSION_OVERRIDE", "3.3");
               });
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("no OpenGL 4.5 core context through EGL")) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(cache.filePath("o.png")));
}

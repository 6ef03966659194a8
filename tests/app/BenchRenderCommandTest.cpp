// `coalesce bench render` run as the benchmark driver runs it: one JSON line with the fields
// scripts read, for both scenes; usage errors that name the option. Needs an X server with
// OpenGL 4.5 (ctest under xvfb-run).
#include "tests/support/CoalesceProcess.h"

#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace coalesce;

namespace {

class BenchRenderCommand : public ::testing::Test {
protected:
    QTemporaryDir cache;
    tests::ProcessResult run(const QStringList& arguments) {
        return tests::runCoalesce(QStringList{"bench", "render"} + arguments, cache.path());
    }
};

QJsonObject lastJsonLine(const QByteArray& out) {
    const QList<QByteArray> lines = out.trimmed().split('\n');
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(lines.back(), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << out.toStdString();
    return document.object();
}

} // namespace

// Without options it times what the 3D view draws by default, and says so.
TEST_F(BenchRenderCommand, DrawsWithTheViewsDefaultsUnlessToldOtherwise) {
    const tests::ProcessResult byDefault =
        run({"--spheres", "8000", "--size", "160x90", "--frames", "1", "--scene", "crystal"});
    ASSERT_EQ(byDefault.exitCode, 0) << byDefault.err.toStdString();
    const QJsonObject json = lastJsonLine(byDefault.out);
    EXPECT_EQ(json["culling"].toString(), "on");
    EXPECT_LT(json["spheres_drawn"].toInt(), 8000);
    EXPECT_EQ(json["anti_aliasing"].toString(), "msaa");
    EXPECT_EQ(json["samples"].toInt(), 4);
    EXPECT_FALSE(json["ao"].toBool());

    const tests::ProcessResult plain = run({"--spheres", "8000", "--size", "160x90", "--frames",
                                            "1", "--anti-aliasing", "none", "--culling", "off"});
    ASSERT_EQ(plain.exitCode, 0) << plain.err.toStdString();
    const QJsonObject told = lastJsonLine(plain.out);
    EXPECT_EQ(told["culling"].toString(), "off");
    EXPECT_EQ(told["anti_aliasing"].toString(), "none");
    EXPECT_EQ(told["samples"].toInt(), 0);
}

TEST_F(BenchRenderCommand, PrintsFrameTimesAndTheRendererForBothScenesWithAndWithoutCulling) {
    for (const char* scene : {"random", "crystal"})
        for (const char* culling : {"off", "on"}) {
            const tests::ProcessResult r = run({"--spheres", "8000", "--size", "160x90", "--frames",
                                                "3", "--scene", scene, "--culling", culling});
            ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
            const QJsonObject json = lastJsonLine(r.out);
            EXPECT_EQ(json["tool"].toString(), "coalesce");
            EXPECT_EQ(json["n"].toInt(), 8000);
            EXPECT_EQ(json["scene"].toString(), scene);
            EXPECT_EQ(json["culling"].toString(), culling);
            EXPECT_EQ(json["width"].toInt(), 160);
            EXPECT_EQ(json["height"].toInt(), 90);
            EXPECT_EQ(json["frames"].toInt(), 3);
            EXPECT_GT(json["ms_min"].toDouble(), 0.0);
            EXPECT_LE(json["ms_min"].toDouble(), json["ms_median"].toDouble());
            EXPECT_LE(json["ms_median"].toDouble(), json["ms_max"].toDouble());
            EXPECT_GT(json["t_first_ms"].toDouble(), 0.0);
            EXPECT_FALSE(json["gl_renderer"].toString().isEmpty());
            EXPECT_TRUE(json["gl_version"].toString().startsWith("4.")) << r.out.toStdString();
            // Culling leaves out hidden cells of these dense blocks; without it all is drawn.
            const int drawn = json["spheres_drawn"].toInt();
            if (std::string(culling) == "on")
                EXPECT_LT(drawn, 8000) << scene;
            else
                EXPECT_EQ(drawn, 8000) << scene;
        }
}

// The camera is fitted to the cube: the spheres fill the middle of the image, its corners
// show the background.
TEST_F(BenchRenderCommand, TheLastFrameShowsTheCubeOfSpheresInTheMiddle) {
    const QString image = cache.filePath("frame.png");
    const tests::ProcessResult r =
        run({"--spheres", "20000", "--size", "320x180", "--frames", "1", "--image", image});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QImage frame(image);
    ASSERT_EQ(frame.size(), QSize(320, 180));
    const QRgb background = frame.pixel(1, 1);
    EXPECT_EQ(frame.pixel(318, 178), background);
    EXPECT_NE(frame.pixel(160, 90), background);
    int covered = 0;
    for (int y = 0; y < 180; ++y)
        for (int x = 0; x < 320; ++x)
            covered += frame.pixel(x, y) != background;
    EXPECT_GT(covered, 320 * 180 / 5);
    EXPECT_LT(covered, 320 * 180 * 9 / 10);
}

// Without multisampling occluders claim pixels by their centre ray: the culled image must
// still be the same, pixel for pixel, as the whole scene drawn, after the camera moved.
TEST_F(BenchRenderCommand, CullingDrawsTheSameImageWithoutMultisampling) {
    for (const char* scene : {"random", "crystal"}) {
        QImage images[2];
        for (const int culling : {0, 1}) {
            const QString image = cache.filePath(QStringLiteral("culling%1.png").arg(culling));
            const tests::ProcessResult r = run(
                {"--spheres", "60000", "--size", "320x180", "--frames", "4", "--scene", scene,
                 "--culling", culling ? "on" : "off", "--anti-aliasing", "none", "--image", image});
            ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
            if (culling) {
                EXPECT_LT(lastJsonLine(r.out)["spheres_drawn"].toInt(), 60000 / 2) << scene;
            }
            images[culling] = QImage(image);
        }
        ASSERT_FALSE(images[0].isNull());
        EXPECT_EQ(images[0], images[1]) << scene;
    }
}

// A cold start writes every sphere as occluder: past 4,194,240 of them (65,535 work groups of
// 64, the least GL guarantees along one axis) the groups go in rows.
TEST_F(BenchRenderCommand, MoreOccludersThanOneRowOfWorkGroupsHolds) {
    const tests::ProcessResult r =
        run({"--spheres", "4300000", "--size", "64x36", "--frames", "1", "--culling", "on"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(lastJsonLine(r.out)["n"].toInt(), 4300000);
}

TEST_F(BenchRenderCommand, AmbientOcclusionIsReportedAndDrawn) {
    const QString plain = cache.filePath("plain.png"), occluded = cache.filePath("ao.png");
    ASSERT_EQ(
        run({"--spheres", "20000", "--size", "160x90", "--frames", "1", "--image", plain}).exitCode,
        0);
    const tests::ProcessResult r = run(
        {"--spheres", "20000", "--size", "160x90", "--frames", "1", "--ao", "--image", occluded});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(lastJsonLine(r.out)["ao"].toBool()) << r.out.toStdString();
    EXPECT_NE(QImage(plain), QImage(occluded));
}

TEST_F(BenchRenderCommand, BadOptionsAreUsageErrorsNamingTheOption) {
    const struct {
        QStringList arguments;
        const char* message;
    } cases[] = {
        {{"--spheres", "0"}, "--spheres expects a number of spheres from 1 to 10^9"},
        {{"--spheres", "10", "--size", "640"}, "--size expects WIDTHxHEIGHT"},
        {{"--spheres", "10", "--frames", "-1"}, "--frames expects a number of frames"},
        {{"--spheres", "10", "--scene", "fcc"}, "--scene expects random or crystal"},
        {{"--spheres", "10", "--culling", "maybe"}, "--culling expects on or off"},
        {{"--size", "64x64"}, "--spheres is required"},
        {{"--spheres", "10", "--colour", "red"}, "unknown option --colour"},
    };
    for (const auto& c : cases) {
        const tests::ProcessResult r = run(c.arguments);
        EXPECT_EQ(r.exitCode, 2) << c.arguments.join(' ').toStdString();
        EXPECT_TRUE(r.err.contains(c.message)) << r.err.toStdString();
    }
    EXPECT_EQ(tests::runCoalesce({"bench"}, cache.path()).exitCode, 2);
}

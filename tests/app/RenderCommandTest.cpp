// `coalesce render` as a script would run it: an image of the requested size showing the
// frame's particles, colouring by a named quantity, velocity arrows, radii and ellipsoids from
// the file, PNG / TIFF / OpenEXR read back with OpenImageIO, transparency, tiles beyond the
// tile limit, image sequences with progress and Ctrl-C, errors that name what is wrong, and
// help for every view setting with an option.
// Needs an X server with OpenGL 4.5 (ctest under xvfb-run).
#include "model/ViewSettings.h"
#include "tests/support/CoalesceProcess.h"
#include "tests/support/ImageCoverage.h"

#include <OpenImageIO/imageio.h>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <cmath>
#include <csignal>
#include <gtest/gtest.h>
#include <vector>

using namespace coalesce;
using coalesce::tests::coveredInTheMiddle;

namespace {

const QString kDemo = QStringLiteral(COALESCE_TEST_DATA_DIR "/dev-small/traj.dump.gz");
const QString kPeptide = QStringLiteral(COALESCE_TEST_DATA_DIR "/peptide_in_water.gro");

class RenderCommand : public ::testing::Test {
protected:
    QTemporaryDir cache;
    tests::ProcessResult run(const QStringList& arguments) {
        return tests::runCoalesce(QStringList{"render"} + arguments, cache.path());
    }
};

struct StoredImage {
    int width = 0, height = 0, channels = 0;
    OIIO::TypeDesc format;
    std::vector<float> pixels; // as stored, 0..1 for integer formats
    float at(int x, int y, int c) const {
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
};

StoredImage readWithOpenImageIo(const QString& path) {
    StoredImage image;
    auto input = OIIO::ImageInput::open(path.toStdString());
    EXPECT_TRUE(input) << OIIO::geterror();
    if (!input)
        return image;
    const OIIO::ImageSpec& spec = input->spec();
    image.width = spec.width, image.height = spec.height, image.channels = spec.nchannels;
    image.format = spec.format;
    image.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
    input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
    return image;
}

float linearToSrgb(float c) {
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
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

// A GROMACS file (nm) is drawn with its atoms at atom size in CPK colours: red oxygens,
// white hydrogens, background around the box, and many spheres across each row of the
// middle (Å radii in a nm file once made a few overlapping palette-coloured blobs).
TEST_F(RenderCommand, GromacsWaterShowsRedOxygensAndWhiteHydrogensAtAtomSize) {
    const QString out = cache.filePath("peptide.png");
    const tests::ProcessResult r =
        run({kPeptide, "--frame", "0", "--size", "400x400", "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QImage image = QImage(out).convertToFormat(QImage::Format_RGB32);
    ASSERT_EQ(image.size(), QSize(400, 400));
    const auto isRed = [](QRgb p) {
        return qRed(p) > 140 && qGreen(p) < 0.4 * qRed(p) && qBlue(p) < 0.4 * qRed(p);
    };
    const auto isWhite = [](QRgb p) { return qRed(p) > 180 && qGreen(p) > 180 && qBlue(p) > 180; };
    const QRgb background = image.pixel(1, image.height() - 2);
    int red = 0, white = 0, empty = 0, redSpheresCrossed = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            empty += p == background;
            red += isRed(p);
            white += isWhite(p);
            const bool middle = y >= image.height() / 3 && y < 2 * image.height() / 3 &&
                                x >= image.width() / 3 && x < 2 * image.width() / 3;
            redSpheresCrossed += middle && isRed(p) && !isRed(image.pixel(x - 1, y));
        }
    const int pixels = image.width() * image.height();
    const double perRow = redSpheresCrossed / (image.height() / 3.0);
    const std::string counts = "red " + std::to_string(red) + ", white " + std::to_string(white) +
                               ", background " + std::to_string(empty) + ", red spheres per row " +
                               std::to_string(perRow);
    EXPECT_GT(red, pixels / 12) << counts;   // 15 % when written
    EXPECT_GT(white, pixels / 25) << counts; // 10 %
    EXPECT_GT(empty, pixels / 4) << counts;  // 51 %
    // A middle row 133 pixels wide crosses an oxygen every ~25 pixels at 0.152 nm.
    EXPECT_GT(perRow, 2.0) << counts; // 4.8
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

// The demo's particles are several pixels across at this size: the image changes where
// their confidence is below 1, the background stays.
TEST_F(RenderCommand, ImageSpaceNormalsChangeTheShadingNotTheCoverage) {
    const QString plain = cache.filePath("plain.png"), normals = cache.filePath("normals.png");
    ASSERT_EQ(run({kDemo, "--frame", "100", "--size", "320x180", "--out", plain}).exitCode, 0);
    ASSERT_EQ(run({kDemo, "--frame", "100", "--size", "320x180", "--out", normals,
                   "--image-space-normals"})
                  .exitCode,
              0);
    const QImage a(plain), b(normals);
    ASSERT_EQ(a.size(), b.size());
    const QRgb background = a.pixel(1, a.height() - 2);
    int particlePixels = 0, changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (a.pixel(x, y) == background || b.pixel(x, y) == background)
                continue; // silhouettes: multisampled only without the option
            ++particlePixels;
            changed += std::abs(qGray(a.pixel(x, y)) - qGray(b.pixel(x, y))) > 4;
        }
    EXPECT_GT(particlePixels, 1000);
    EXPECT_GT(changed, particlePixels / 20) << changed << " of " << particlePixels;
}

// Depth cueing only fades: no particle pixel gets further from the background. Without
// anti-aliasing, as an edge pixel's average of spheres faded by different amounts can.
TEST_F(RenderCommand, DepthCueingFadesTowardsTheBackground) {
    const QString plain = cache.filePath("plain.png"), cued = cache.filePath("cued.png");
    ASSERT_EQ(run({kDemo, "--frame", "100", "--size", "320x180", "--anti-aliasing", "none", "--out",
                   plain})
                  .exitCode,
              0);
    ASSERT_EQ(run({kDemo, "--frame", "100", "--size", "320x180", "--anti-aliasing", "none", "--out",
                   cued, "--depth-cueing"})
                  .exitCode,
              0);
    const QImage a(plain), b(cued);
    ASSERT_EQ(a.size(), b.size());
    const QRgb background = a.pixel(1, a.height() - 2);
    const auto distance = [&](QRgb p) {
        return std::abs(qRed(p) - qRed(background)) + std::abs(qGreen(p) - qGreen(background)) +
               std::abs(qBlue(p) - qBlue(background));
    };
    int faded = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            EXPECT_LE(distance(b.pixel(x, y)), distance(a.pixel(x, y)) + 3) << x << ", " << y;
            faded += distance(b.pixel(x, y)) + 10 < distance(a.pixel(x, y));
        }
    EXPECT_GT(faded, 1000);
}

// The demo has velocities: the arrows reach beyond the particles into the background (most
// lie over other particles: the frame is dense), and nothing covered without them is
// uncovered. Without anti-aliasing, so that the background is one exact colour.
TEST_F(RenderCommand, VelocityArrowsReachBeyondTheParticles) {
    const QString plain = cache.filePath("plain.png"), arrows = cache.filePath("arrows.png");
    for (const auto& [file, extra] :
         {std::pair{plain, QStringList{}}, std::pair{arrows, QStringList{"--velocity-arrows"}}}) {
        const tests::ProcessResult r = run(QStringList{kDemo, "--frame", "100", "--size", "640x360",
                                                       "--anti-aliasing", "none", "--out", file} +
                                           extra);
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    }
    const QImage a(plain), b(arrows);
    ASSERT_EQ(a.size(), b.size());
    const QRgb background = a.pixel(1, a.height() - 2);
    int covered = 0, added = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (a.pixel(x, y) == background) {
                added += b.pixel(x, y) != background;
                continue;
            }
            ++covered;
            EXPECT_NE(b.pixel(x, y), background) << x << ", " << y;
        }
    EXPECT_GT(added, covered / 20) << added << " added to " << covered;
}

// A dump's radius column and ellipsoid shapes reach `coalesce render`, which draws through the
// view's renderers: renaming the columns (so that the file has none, and the particles are
// spheres of their type's radius) changes the particles' pixels; box and legend stay.
TEST_F(RenderCommand, ParticleRadiiAndEllipsoidsFromTheFileAreDrawn) {
    const auto changedPixels = [&](const QString& sample, const QByteArray& column) {
        QFile in(QStringLiteral(COALESCE_TEST_DATA_DIR "/samples/") + sample);
        EXPECT_TRUE(in.open(QIODevice::ReadOnly));
        const QByteArray text = in.readAll();
        std::vector<QImage> images;
        for (const bool rename : {false, true}) {
            const QString dump = cache.filePath(QString("%1-%2.dump").arg(sample).arg(rename));
            QFile out(dump);
            EXPECT_TRUE(out.open(QIODevice::WriteOnly));
            out.write(rename ? QByteArray(text).replace(column, "c_" + column) : text);
            out.close();
            const QString png = dump + ".png";
            const tests::ProcessResult r = run({dump, "--frame", "0", "--size", "640x360",
                                                "--anti-aliasing", "none", "--out", png});
            EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
            images.emplace_back(png);
            EXPECT_EQ(images.back().size(), QSize(640, 360));
        }
        int changed = 0;
        for (int y = 0; y < images[0].height(); ++y)
            for (int x = 0; x < images[0].width(); ++x)
                changed += images[0].pixel(x, y) != images[1].pixel(x, y);
        return changed;
    };
    // Diameters 1, 2 and 0.5 against the type radius; two ellipsoids 3 long against spheres.
    EXPECT_GT(changedPixels("granular.dump", "diameter"), 100);
    EXPECT_GT(changedPixels("ellipsoids.lammpstrj", "shapex"), 100);
}

// FXAA and none draw the same particles; FXAA only changes pixels at edges, and not many.
TEST_F(RenderCommand, AntiAliasingFxaaOrNoneWritesTheImage) {
    const QString none = cache.filePath("none.png"), fxaa = cache.filePath("fxaa.png");
    for (const auto& [file, mode] : {std::pair{none, "none"}, std::pair{fxaa, "fxaa"}}) {
        const tests::ProcessResult r = run(
            {kDemo, "--frame", "100", "--size", "320x180", "--out", file, "--anti-aliasing", mode});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    }
    const QImage a(none), b(fxaa);
    ASSERT_EQ(a.size(), QSize(320, 180));
    ASSERT_EQ(b.size(), a.size());
    EXPECT_GT(coveredInTheMiddle(b), 320 * 180 / 9 / 4);
    int changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            changed += a.pixel(x, y) != b.pixel(x, y);
    EXPECT_GT(changed, 100);
    EXPECT_LT(changed, 320 * 180 / 3);
}

TEST_F(RenderCommand, TheHelpDescribesEveryViewSettingWithAnOption) {
    const tests::ProcessResult r = run({"--help"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QString help = QString::fromUtf8(r.out).simplified();
    for (const model::ViewSettingDescriptor& d : model::viewSettingDescriptors())
        if (*d.renderOption) {
            EXPECT_TRUE(help.contains(QStringLiteral("[%1").arg(d.renderOption))) << d.key;
            EXPECT_TRUE(help.contains(QString::fromUtf8(d.tip))) << d.key;
        }
}

TEST_F(RenderCommand, AnOutOfRangeViewSettingIsAUsageErrorNamingItsRange) {
    const tests::ProcessResult r = run({kDemo, "--frame", "0", "--size", "64x64", "--out",
                                        cache.filePath("x.png"), "--ao-resolution", "300"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("--ao-resolution expects a whole number from 4 to 256"))
        << r.err.toStdString();
}

TEST_F(RenderCommand, ABadAntiAliasingIsAUsageError) {
    const tests::ProcessResult r = run({kDemo, "--frame", "0", "--size", "64x64", "--out",
                                        cache.filePath("x.png"), "--anti-aliasing", "smaa"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("--anti-aliasing") && r.err.contains("msaa, fxaa or none") &&
                r.err.contains("'smaa'"))
        << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(cache.filePath("x.png")));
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

TEST_F(RenderCommand, TiffAndOpenExrHoldTheSamePictureAsThePng) {
    const QStringList frame{kDemo, "--frame", "100", "--size", "160x90", "--out"};
    const QString png = cache.filePath("f.png"), tif = cache.filePath("f.tif"),
                  exr = cache.filePath("f.exr");
    ASSERT_EQ(run(frame + QStringList{png}).exitCode, 0);
    const tests::ProcessResult tiff = run(frame + QStringList{tif, "--bits", "16"});
    ASSERT_EQ(tiff.exitCode, 0) << tiff.err.toStdString();
    const tests::ProcessResult openExr = run(frame + QStringList{exr});
    ASSERT_EQ(openExr.exitCode, 0) << openExr.err.toStdString();
    EXPECT_TRUE(openExr.out.contains("f.exr: frame 100 (timestep 160000), 160x90"));

    const QImage reference = QImage(png).convertToFormat(QImage::Format_RGB888);
    const StoredImage t = readWithOpenImageIo(tif), e = readWithOpenImageIo(exr);
    for (const StoredImage* image : {&t, &e}) {
        EXPECT_EQ(image->width, 160);
        EXPECT_EQ(image->height, 90);
        EXPECT_EQ(image->channels, 3);
    }
    EXPECT_EQ(t.format, OIIO::TypeDesc::UINT16);
    EXPECT_EQ(e.format, OIIO::TypeDesc::HALF);
    // 16-bit TIFF is the PNG with finer steps (shading and the multisample resolve round
    // less); OpenEXR is linear light: encoded back to sRGB it matches too.
    int compared = 0;
    for (int y = 0; y < 90; y += 3)
        for (int x = 0; x < 160; x += 3) {
            const uchar* p = reference.constScanLine(y) + 3 * x;
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(t.at(x, y, c) * 255.0f, p[c], 2.0f) << x << "," << y;
                ASSERT_NEAR(linearToSrgb(e.at(x, y, c)) * 255.0f, p[c], 2.0f) << x << "," << y;
            }
            ++compared;
        }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(coveredInTheMiddle(reference), 160 * 90 / 9 / 4);
}

TEST_F(RenderCommand, TransparentBackgroundHasAlphaZeroAroundTheParticles) {
    const QString out = cache.filePath("t.png");
    const tests::ProcessResult r =
        run({kDemo, "--frame", "100", "--size", "200x150", "--out", out, "--transparent"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const StoredImage image = readWithOpenImageIo(out);
    ASSERT_EQ(image.channels, 4);
    int opaque = 0, clear = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            opaque += image.at(x, y, 3) == 1.0f;
            clear += image.at(x, y, 3) == 0.0f;
        }
    EXPECT_EQ(image.at(0, 0, 3), 0.0f);
    EXPECT_GT(opaque, 200 * 150 / 20);
    EXPECT_GT(clear, 200 * 150 / 20);
}

TEST_F(RenderCommand, ImagesWiderThanATileAreDrawnInTiles) {
    // The renderer's tiles are at most 2048 pixels wide: this image takes two, and the data,
    // fitted to the height in the middle, lies on both sides of their border at x = 2048.
    const QString out = cache.filePath("wide.png");
    const tests::ProcessResult r =
        run({kDemo, "--frame", "100", "--size", "4096x100", "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QImage image(out);
    ASSERT_EQ(image.size(), QSize(4096, 100));
    const QRgb background = image.pixel(0, 0);
    int left = 0, right = 0;
    for (int y = 0; y < 100; ++y)
        for (int dx = 0; dx < 40; ++dx) {
            left += image.pixel(2047 - dx, y) != background;
            right += image.pixel(2048 + dx, y) != background;
        }
    EXPECT_GT(left, 400);
    EXPECT_GT(right, 400);
}

TEST_F(RenderCommand, FramesWritesOneNumberedImagePerFrameWithProgress) {
    QDir(cache.path()).mkdir("seq");
    const tests::ProcessResult r = run({kDemo, "--frames", "10:14:2", "--size", "96x64", "--out",
                                        cache.filePath("seq/frame_###.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(QDir(cache.filePath("seq")).entryList(QDir::Files),
              (QStringList{"frame_010.png", "frame_012.png", "frame_014.png"}));
    for (const char* name : {"frame_010.png", "frame_012.png", "frame_014.png"})
        EXPECT_EQ(QImage(cache.filePath(QString("seq/") + name)).size(), QSize(96, 64)) << name;
    EXPECT_TRUE(r.out.contains("frame_012.png: frame 12 (timestep ")) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains("rendering 3 frames: done")) << r.err.toStdString();
    // One camera for the whole sequence: frames differ, the box stays where it was.
    EXPECT_NE(QImage(cache.filePath("seq/frame_010.png")),
              QImage(cache.filePath("seq/frame_014.png")));
}

TEST_F(RenderCommand, CtrlCStopsASequenceBetweenImages) {
    QDir(cache.path()).mkdir("seq");
    QProcess process;
    tests::startCoalesce(process,
                         {"render", kDemo, "--frames", "0:100", "--size", "320x240", "--out",
                          cache.filePath("seq/f_###.png")},
                         cache.path());
    ASSERT_TRUE(process.waitForStarted());
    QByteArray out;
    while (!out.contains("f_000.png") && process.state() == QProcess::Running) {
        process.waitForReadyRead(100);
        out += process.readAllStandardOutput();
    }
    ASSERT_TRUE(out.contains("f_000.png")) << process.readAllStandardError().toStdString();
    ::kill(pid_t(process.processId()), SIGINT);
    ASSERT_TRUE(process.waitForFinished(60000));
    EXPECT_EQ(process.exitCode(), 130) << process.readAllStandardError().toStdString();
    const QStringList files = QDir(cache.filePath("seq")).entryList(QDir::Files);
    EXPECT_LT(files.size(), 101);
    for (const QString& file : files) { // complete images only, no temporary file
        EXPECT_TRUE(file.endsWith(".png")) << file.toStdString();
        EXPECT_EQ(QImage(cache.filePath("seq/" + file)).size(), QSize(320, 240))
            << file.toStdString();
    }
}

TEST_F(RenderCommand, FormatAndSequenceErrorsNameTheOptionOrTheFile) {
    const auto expectUsageError = [&](const QStringList& arguments, const char* message) {
        const tests::ProcessResult r = run(arguments);
        EXPECT_EQ(r.exitCode, 2) << arguments.join(' ').toStdString();
        EXPECT_TRUE(r.err.contains(message)) << r.err.toStdString();
    };
    const QString png = cache.filePath("x.png");
    expectUsageError({kDemo, "--frame", "0", "--size", "64x64", "--out", cache.filePath("x.bmp")},
                     "x.bmp: unknown image format '.bmp'; valid: .png, .tif, .tiff, .exr, .jpg");
    expectUsageError({kDemo, "--frame", "0", "--size", "64x64", "--out", cache.filePath("x.jpg"),
                      "--transparent"},
                     "JPEG has no alpha channel");
    expectUsageError({kDemo, "--frame", "0", "--size", "64x64", "--out", png, "--bits", "12"},
                     "--bits expects 8 or 16");
    expectUsageError({kDemo, "--frames", "0:2", "--size", "64x64", "--out", png},
                     "x.png: an image sequence needs a run of '#'");
    expectUsageError({kDemo, "--frames", "3:1", "--size", "64x64", "--out", "f_#.png"},
                     "expects FIRST:LAST[:STEP]");
    expectUsageError({kDemo, "--frames", "0:2:0", "--size", "64x64", "--out", "f_#.png"},
                     "expects FIRST:LAST[:STEP]");
    expectUsageError(
        {kDemo, "--frame", "0", "--frames", "0:2", "--size", "64x64", "--out", "f_#.png"},
        "--frame and --frames exclude each other");
    expectUsageError({kDemo, "--frame", "0", "--size", "40000x64", "--out", png},
                     "each 1 to 32768");
    const tests::ProcessResult range =
        run({kDemo, "--frames", "99:101", "--size", "64x64", "--out", cache.filePath("f_#.png")});
    EXPECT_EQ(range.exitCode, 1);
    EXPECT_TRUE(range.err.contains("has 101 frames (0 to 100), not frame 101"))
        << range.err.toStdString();
    EXPECT_TRUE(QDir(cache.path()).entryList({"*.png", "*.tmp-*"}, QDir::Files).isEmpty());
}

// Images written through OpenImageIO and read back with it: channels, bit depth, the
// colour encoding each format promises, transparency, atomic replacement and errors that
// name the file.
#include "views/image/ImageFileWriter.h"

#include "model/data/Error.h"

#include <OpenImageIO/imageio.h>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using coalesce::model::Error;
using coalesce::views::image::ImageFileOptions;
using coalesce::views::image::ImageFileWriter;

namespace {

// 4 × 2: opaque red, green, blue and mid grey on top; below, a transparent pixel, a red at
// half coverage (premultiplied: 128, 0, 0, 128) and two opaque ones.
QImage testImage(QImage::Format format = QImage::Format_RGBA8888_Premultiplied) {
    QImage image(4, 2, QImage::Format_RGBA8888_Premultiplied);
    const QRgb pixels[8] = {qRgba(255, 0, 0, 255),  qRgba(0, 255, 0, 255),
                            qRgba(0, 0, 255, 255),  qRgba(128, 128, 128, 255),
                            qRgba(0, 0, 0, 0),      qRgba(128, 0, 0, 128),
                            qRgba(10, 20, 30, 255), qRgba(200, 100, 50, 255)};
    for (int i = 0; i < 8; ++i) {
        uchar* p = image.scanLine(i / 4) + 4 * (i % 4);
        p[0] = uchar(qRed(pixels[i])), p[1] = uchar(qGreen(pixels[i]));
        p[2] = uchar(qBlue(pixels[i])), p[3] = uchar(qAlpha(pixels[i]));
    }
    return image.convertToFormat(format);
}

struct ReadBack {
    int width = 0, height = 0, channels = 0;
    OIIO::TypeDesc format;
    std::vector<float> pixels; // 0..1 as stored (OpenImageIO's conversion of integers)
    float at(int x, int y, int c) const {
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
};

ReadBack readBack(const std::string& path) {
    // As stored: OpenImageIO would premultiply straight alpha (PNG) on reading.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path, &config);
    EXPECT_TRUE(input) << OIIO::geterror();
    ReadBack r;
    if (!input)
        return r;
    const OIIO::ImageSpec& spec = input->spec();
    r.width = spec.width, r.height = spec.height, r.channels = spec.nchannels;
    r.format = spec.format;
    r.pixels.resize(std::size_t(r.width) * r.height * r.channels);
    input->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::FLOAT, r.pixels.data());
    return r;
}

ImageFileOptions transparent() {
    ImageFileOptions options;
    options.transparent = true;
    return options;
}

ImageFileOptions bits(int bitsPerChannel) {
    ImageFileOptions options;
    options.bitsPerChannel = bitsPerChannel;
    return options;
}

std::string errorOf(const std::string& path, ImageFileOptions options,
                    const QImage& image = testImage()) {
    try {
        ImageFileWriter(path, options).write(image);
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

class ImageFileWriterTest : public ::testing::Test {
protected:
    QTemporaryDir dir;
    std::string file(const char* name) { return dir.filePath(name).toStdString(); }
    // Only the named files, no temporary left behind.
    QStringList files() { return QDir(dir.path()).entryList(QDir::Files); }
};

} // namespace

TEST_F(ImageFileWriterTest, OpaquePngHasThreeEightBitChannelsAsGiven) {
    ImageFileWriter(file("a.png"), {}).write(testImage());
    const ReadBack r = readBack(file("a.png"));
    EXPECT_EQ(r.width, 4);
    EXPECT_EQ(r.height, 2);
    EXPECT_EQ(r.channels, 3);
    EXPECT_EQ(r.format, OIIO::TypeDesc::UINT8);
    EXPECT_FLOAT_EQ(r.at(0, 0, 0), 1.0f);
    EXPECT_FLOAT_EQ(r.at(1, 0, 1), 1.0f);
    EXPECT_FLOAT_EQ(r.at(2, 0, 2), 1.0f);
    EXPECT_FLOAT_EQ(r.at(3, 1, 0), 200.0f / 255.0f);
    EXPECT_EQ(files(), QStringList{"a.png"});
}

TEST_F(ImageFileWriterTest, TransparentPngStoresStraightAlpha) {
    ImageFileWriter(file("a.png"), transparent()).write(testImage());
    const ReadBack r = readBack(file("a.png"));
    ASSERT_EQ(r.channels, 4);
    EXPECT_FLOAT_EQ(r.at(0, 1, 3), 0.0f);
    EXPECT_FLOAT_EQ(r.at(0, 0, 3), 1.0f);
    // Premultiplied (128, 0, 0, 128) is full red at half coverage in a PNG.
    EXPECT_NEAR(r.at(1, 1, 0), 1.0f, 1.0f / 255.0f);
    EXPECT_NEAR(r.at(1, 1, 3), 128.0f / 255.0f, 1e-6f);
}

TEST_F(ImageFileWriterTest, SixteenBitTiffKeepsSixteenBits) {
    QImage image(3, 1, QImage::Format_RGBA64_Premultiplied);
    image.setPixelColor(0, 0, QColor::fromRgba64(1000, 30000, 65535));
    image.setPixelColor(1, 0, QColor::fromRgba64(1, 2, 3));
    image.setPixelColor(2, 0, QColor::fromRgba64(65535, 0, 32768));
    const ImageFileWriter writer(file("a.tif"), bits(16));
    EXPECT_TRUE(writer.wantsSixteenBits());
    writer.write(image);
    const ReadBack r = readBack(file("a.tif"));
    EXPECT_EQ(r.format, OIIO::TypeDesc::UINT16);
    ASSERT_EQ(r.channels, 3);
    EXPECT_FLOAT_EQ(r.at(0, 0, 0), 1000.0f / 65535.0f);
    EXPECT_FLOAT_EQ(r.at(0, 0, 1), 30000.0f / 65535.0f);
    EXPECT_FLOAT_EQ(r.at(1, 0, 2), 3.0f / 65535.0f);
}

TEST_F(ImageFileWriterTest, EightBitTiffWithAlpha) {
    ImageFileWriter(file("a.tiff"), transparent()).write(testImage());
    const ReadBack r = readBack(file("a.tiff"));
    EXPECT_EQ(r.format, OIIO::TypeDesc::UINT8);
    ASSERT_EQ(r.channels, 4);
    EXPECT_FLOAT_EQ(r.at(0, 1, 3), 0.0f);
    EXPECT_FLOAT_EQ(r.at(2, 0, 2), 1.0f);
}

TEST_F(ImageFileWriterTest, OpenExrIsHalfFloatInLinearLightPremultiplied) {
    const ImageFileWriter writer(file("a.exr"), transparent());
    EXPECT_TRUE(writer.wantsSixteenBits());
    writer.write(testImage(QImage::Format_RGBA64_Premultiplied));
    const ReadBack r = readBack(file("a.exr"));
    EXPECT_EQ(r.format, OIIO::TypeDesc::HALF);
    ASSERT_EQ(r.channels, 4);
    EXPECT_NEAR(r.at(0, 0, 0), 1.0f, 1e-3f);
    // sRGB 128/255 is 0.2158 in linear light.
    EXPECT_NEAR(r.at(3, 0, 0), 0.2158f, 1e-3f);
    // Full red at half coverage stays premultiplied: 0.5 red, alpha 0.5.
    EXPECT_NEAR(r.at(1, 1, 0), 128.0f / 255.0f, 2e-3f);
    EXPECT_NEAR(r.at(1, 1, 3), 128.0f / 255.0f, 1e-3f);
    EXPECT_FLOAT_EQ(r.at(0, 1, 3), 0.0f);
}

TEST_F(ImageFileWriterTest, JpegHasThreeChannelsCloseToTheImage) {
    QImage flat(16, 16, QImage::Format_RGBA8888_Premultiplied);
    flat.fill(QColor(200, 100, 50));
    ImageFileWriter(file("a.JPG"), {}).write(flat);
    const ReadBack r = readBack(file("a.JPG"));
    ASSERT_EQ(r.channels, 3);
    EXPECT_NEAR(r.at(8, 8, 0), 200.0f / 255.0f, 0.02f);
    EXPECT_NEAR(r.at(8, 8, 2), 50.0f / 255.0f, 0.02f);
}

TEST_F(ImageFileWriterTest, ReplacesAnExistingFile) {
    ImageFileWriter(file("a.png"), {}).write(testImage());
    QImage small(2, 3, QImage::Format_RGBA8888_Premultiplied);
    small.fill(Qt::white);
    ImageFileWriter(file("a.png"), {}).write(small);
    EXPECT_EQ(readBack(file("a.png")).height, 3);
    EXPECT_EQ(files(), QStringList{"a.png"});
}

TEST_F(ImageFileWriterTest, BadNamesAndOptionsAreRefusedNamingTheFile) {
    const std::string bmp = file("a.bmp");
    EXPECT_EQ(errorOf(bmp, {}), bmp + ": unknown image format '.bmp'; valid: .png, .tif, .tiff, "
                                      ".exr, .jpg, .jpeg");
    EXPECT_NE(errorOf(file("noextension"), {}).find("unknown image format ''"), std::string::npos);
    EXPECT_NE(errorOf(file("a.jpg"), transparent()).find("JPEG has no alpha channel"),
              std::string::npos);
    EXPECT_NE(errorOf(file("a.jpg"), bits(16)).find("JPEG stores 8 bits"), std::string::npos);
    EXPECT_NE(errorOf(file("a.exr"), bits(8)).find("16-bit half float"), std::string::npos);
    EXPECT_NE(errorOf(file("a.png"), bits(12)).find("must be 8 or 16, not 12"), std::string::npos);
    EXPECT_TRUE(files().isEmpty());
}

TEST_F(ImageFileWriterTest, AnUnwritableFolderIsNamedAndNothingIsLeft) {
    const std::string path = file("no/such/a.png");
    const std::string message = errorOf(path, {});
    EXPECT_EQ(message.rfind(path + ": cannot write the image: cannot create a file in ", 0), 0u)
        << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
    EXPECT_NE(errorOf(file("a.png"), {}, QImage()).find("nothing was rendered"), std::string::npos);
    EXPECT_TRUE(files().isEmpty());
}

#include "views/image/ImageFileWriter.h"

#include "model/data/Error.h"
#include "model/io/AtomicFileWriter.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <vector>

namespace coalesce::views::image {
namespace {

struct Extension {
    const char* suffix;
    ImageFileFormat format;
};
constexpr std::array<Extension, 6> kExtensions{{{".png", ImageFileFormat::Png},
                                                {".tif", ImageFileFormat::Tiff},
                                                {".tiff", ImageFileFormat::Tiff},
                                                {".exr", ImageFileFormat::OpenExr},
                                                {".jpg", ImageFileFormat::Jpeg},
                                                {".jpeg", ImageFileFormat::Jpeg}}};

model::Error fileError(const std::string& path, const std::string& message) {
    return model::Error(message, model::ErrorContext::inFile(path));
}

float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// OpenEXR holds linear light with premultiplied alpha: un-premultiply, decode the sRGB
// curve, premultiply again.
std::vector<float> linearPixels(const QImage& image, int channels) {
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA64_Premultiplied);
    std::vector<float> out(std::size_t(rgba.width()) * rgba.height() * channels);
    float* to = out.data();
    for (int y = 0; y < rgba.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgba64*>(rgba.constScanLine(y));
        for (int x = 0; x < rgba.width(); ++x) {
            const float a = row[x].alpha() / 65535.0f;
            const float rgb[3] = {row[x].red() / 65535.0f, row[x].green() / 65535.0f,
                                  row[x].blue() / 65535.0f};
            for (int c = 0; c < 3; ++c)
                *to++ = a > 0.0f ? a * srgbToLinear(std::min(rgb[c] / a, 1.0f)) : 0.0f;
            if (channels == 4)
                *to++ = a;
        }
    }
    return out;
}

} // namespace

std::string ImageFileWriter::validExtensions() {
    std::string list;
    for (const Extension& e : kExtensions)
        list += (list.empty() ? "" : ", ") + std::string(e.suffix);
    return list;
}

std::optional<ImageFileFormat> ImageFileWriter::formatOf(const std::string& path) {
    std::string suffix = std::filesystem::path(path).extension().string();
    std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const Extension& e : kExtensions)
        if (suffix == e.suffix)
            return e.format;
    return std::nullopt;
}

ImageFileWriter::ImageFileWriter(std::string path, ImageFileOptions options)
    : path_(std::move(path)), options_(options) {
    const std::optional<ImageFileFormat> format = formatOf(path_);
    if (!format)
        throw fileError(path_, "unknown image format '" +
                                   std::filesystem::path(path_).extension().string() +
                                   "'; valid: " + validExtensions());
    format_ = *format;
    if (format_ == ImageFileFormat::Jpeg && options_.transparent)
        throw fileError(path_, "JPEG has no alpha channel for a transparent background; use "
                               ".png, .tif or .exr");
    if (const std::optional<int> bits = options_.bitsPerChannel) {
        if (format_ == ImageFileFormat::OpenExr)
            throw fileError(path_, "OpenEXR is always written as 16-bit half float; no bit "
                                   "depth applies");
        if (*bits != 8 && (*bits != 16 || format_ == ImageFileFormat::Jpeg))
            throw fileError(path_,
                            format_ == ImageFileFormat::Jpeg
                                ? "JPEG stores 8 bits per channel"
                                : "bits per channel must be 8 or 16, not " + std::to_string(*bits));
    }
}

bool ImageFileWriter::wantsSixteenBits() const {
    return format_ == ImageFileFormat::OpenExr || options_.bitsPerChannel.value_or(8) == 16;
}

void ImageFileWriter::write(const QImage& image) const {
    if (image.isNull())
        throw fileError(path_, "cannot write the image: nothing was rendered");
    const int channels = options_.transparent ? 4 : 3;
    OIIO::ImageSpec spec(image.width(), image.height(), channels, OIIO::TypeDesc::UINT8);
    if (options_.transparent)
        spec.alpha_channel = 3;
    spec.attribute("Software", "Coalesce");
    // Not for TIFF: OpenImageIO 2.4 stores it as an Exif tag, and writing Exif data
    // through an in-memory proxy corrupts the TIFF directory. TIFF readers assume sRGB.
    if (format_ != ImageFileFormat::Tiff)
        spec.attribute("oiio:ColorSpace", format_ == ImageFileFormat::OpenExr ? "Linear" : "sRGB");
    if (format_ == ImageFileFormat::Jpeg)
        spec.attribute("Compression", "jpeg:95");

    // The pixels as OpenImageIO reads them: the alpha byte is skipped by the stride when
    // the file has no alpha channel. It takes colours as premultiplied by alpha and stores
    // what the format wants (PNG un-premultiplies).
    QImage converted;
    std::vector<float> linear;
    const void* pixels = nullptr;
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    OIIO::stride_t pixelBytes = 0, rowBytes = 0;
    if (format_ == ImageFileFormat::OpenExr) {
        spec.set_format(OIIO::TypeDesc::HALF);
        linear = linearPixels(image, channels);
        pixels = linear.data();
        type = OIIO::TypeDesc::FLOAT;
        pixelBytes = channels * sizeof(float);
        rowBytes = pixelBytes * image.width();
    } else {
        const bool sixteen = wantsSixteenBits();
        converted = image.convertToFormat(sixteen ? QImage::Format_RGBA64_Premultiplied
                                                  : QImage::Format_RGBA8888_Premultiplied);
        type = sixteen ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
        spec.set_format(type);
        pixels = converted.constBits();
        pixelBytes = sixteen ? 8 : 4;
        rowBytes = converted.bytesPerLine();
    }

    // Encoded in memory, then written through the project's atomic file writer.
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    void* proxy = &memory;
    spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    const std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(path_);
    if (!output)
        throw fileError(path_, "cannot write the image: OpenImageIO has no writer for it (" +
                                   OIIO::geterror() + ")");
    if (!output->open(path_, spec) || !output->write_image(type, pixels, pixelBytes, rowBytes) ||
        !output->close())
        throw fileError(path_, "cannot encode the image: " + output->geterror());
    try {
        model::io::AtomicFileWriter file(path_);
        file.append(encoded.data(), encoded.size());
        file.commit();
    } catch (const model::Error& error) {
        throw fileError(path_, "cannot write the image: " + error.message());
    }
}

} // namespace coalesce::views::image

#pragma once
// Saves a rendered image as PNG, TIFF, OpenEXR or JPEG through OpenImageIO, the format
// chosen by the file name's extension. The file appears atomically (temporary file +
// rename): on any error an existing file is unchanged and no partial file is left. Errors
// are model::Error naming the file. Images come as the renderer makes them: sRGB-encoded
// colours with premultiplied alpha. Cheap to construct; no state besides its settings.

#include <QImage>
#include <optional>
#include <string>

namespace coalesce::views::image {

enum class ImageFileFormat { Png, Tiff, OpenExr, Jpeg };

struct ImageFileOptions {
    // Keep the alpha channel (transparent background); JPEG has none and is refused.
    bool transparent = false;
    // 8 or 16 for PNG and TIFF (default 8), 8 for JPEG. OpenEXR is always 16-bit half float
    // in linear light, so it takes no bit depth.
    std::optional<int> bitsPerChannel;
};

class ImageFileWriter {
public:
    // Checks the name and the options without touching the disk: an unknown extension (the
    // message lists the valid ones), a bit depth or transparency the format cannot store.
    ImageFileWriter(std::string path, ImageFileOptions options);

    const std::string& path() const { return path_; }
    ImageFileFormat format() const { return format_; }
    // Whether the file keeps more than 8 bits per channel (16-bit PNG / TIFF, OpenEXR), so
    // the image handed to write() should have 16 (QImage::Format_RGBA64_Premultiplied).
    bool wantsSixteenBits() const;

    // Writes `image` in any QImage format (converted as needed; without transparency the
    // alpha channel is left out).
    void write(const QImage& image) const;

    static std::string validExtensions(); // ".png, .tif, ..." for messages and help
    // The format of a file name's extension (case-insensitive); nullopt for none of them.
    static std::optional<ImageFileFormat> formatOf(const std::string& path);

private:
    std::string path_;
    ImageFileOptions options_;
    ImageFileFormat format_;
};

} // namespace coalesce::views::image

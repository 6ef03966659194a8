#pragma once
// What File ▸ Export Image / Export Image Sequence asks for: the file (or, for a sequence,
// a name with a run of '#' for the frame number), the image size, transparency and the
// frames. A plain value type.

#include "views/image/ImageFileWriter.h"

#include <QSize>
#include <QString>
#include <cstddef>

namespace coalesce::app {

struct ImageExportSettings {
    QString path;
    QSize size;
    bool transparent = false;
    // A sequence only: frame indices first to last (inclusive), every step-th.
    std::size_t first = 0;
    std::size_t last = 0;
    std::size_t step = 1;

    // The files' options: the format follows the name, 8 bits per channel (OpenEXR: half).
    views::image::ImageFileOptions fileOptions() const {
        views::image::ImageFileOptions options;
        options.transparent = transparent;
        return options;
    }
};

} // namespace coalesce::app

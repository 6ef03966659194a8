#pragma once
// The dialog of File ▸ Export Image… and File ▸ Export Image Sequence…: file name (the
// format follows its extension), width and height, transparent background and, for a
// sequence, the frame range and step. OK checks the name and options first and says
// inline what is wrong instead of closing. GUI thread only.

#include "app/ImageExportSettings.h"

#include <QDialog>

class QCheckBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace coalesce::app {

class ImageExportDialog : public QDialog {
    Q_OBJECT

public:
    enum class Mode { Image, Sequence };

    // `initial` fills the fields; a sequence offers frames 0 to frameCount − 1.
    ImageExportDialog(Mode mode, const ImageExportSettings& initial, std::size_t frameCount,
                      QWidget* parent = nullptr);

    ImageExportSettings settings() const;

    void accept() override;

private:
    void browse();

    Mode mode_;
    QLineEdit* path_;
    QSpinBox* width_;
    QSpinBox* height_;
    QCheckBox* transparent_;
    QSpinBox* first_ = nullptr;
    QSpinBox* last_ = nullptr;
    QSpinBox* step_ = nullptr;
    QLabel* problem_;
};

} // namespace coalesce::app

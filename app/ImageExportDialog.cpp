#include "app/ImageExportDialog.h"

#include "app/FrameFilePattern.h"
#include "model/data/Error.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <algorithm>
#include <climits>

namespace coalesce::app {
namespace {

// As `coalesce render`: tiles make any size possible, this bounds one image's memory.
constexpr int kMaxSide = 32768;

QSpinBox* spinBox(QWidget* parent, const char* name, int low, int high, int value) {
    auto* box = new QSpinBox(parent);
    box->setObjectName(name);
    box->setRange(low, high);
    box->setValue(std::clamp(value, low, high));
    return box;
}

} // namespace

ImageExportDialog::ImageExportDialog(Mode mode, const ImageExportSettings& initial,
                                     std::size_t frameCount, QWidget* parent)
    : QDialog(parent), mode_(mode) {
    const bool sequence = mode == Mode::Sequence;
    setObjectName(sequence ? "exportSequenceDialog" : "exportImageDialog");
    setWindowTitle(sequence ? tr("Export Image Sequence") : tr("Export Image"));
    auto* form = new QFormLayout;

    path_ = new QLineEdit(initial.path, this);
    path_->setObjectName("pathEdit");
    path_->setMinimumWidth(360);
    path_->setToolTip(
        sequence ? tr("A run of # is replaced by the zero-padded frame number, e.g. "
                      "frame_####.png; the extension picks the format")
                 : tr("The extension picks the format: .png, .tif, .exr (16-bit half float, "
                      "linear) or .jpg"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    connect(browse, &QPushButton::clicked, this, &ImageExportDialog::browse);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(path_);
    pathRow->addWidget(browse);
    form->addRow(sequence ? tr("File pattern:") : tr("File:"), pathRow);

    width_ = spinBox(this, "widthSpin", 1, kMaxSide, initial.size.width());
    height_ = spinBox(this, "heightSpin", 1, kMaxSide, initial.size.height());
    for (QSpinBox* box : {width_, height_})
        box->setSuffix(tr(" px"));
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(width_);
    sizeRow->addWidget(new QLabel(QStringLiteral("×"), this));
    sizeRow->addWidget(height_);
    sizeRow->addStretch();
    form->addRow(tr("Size:"), sizeRow);

    if (sequence) {
        const int lastFrame = static_cast<int>(
            std::min<std::size_t>(frameCount > 0 ? frameCount - 1 : 0, std::size_t(INT_MAX)));
        first_ = spinBox(this, "firstFrameSpin", 0, lastFrame, int(initial.first));
        last_ = spinBox(this, "lastFrameSpin", 0, lastFrame, int(initial.last));
        step_ = spinBox(this, "stepSpin", 1, std::max(lastFrame, 1), int(initial.step));
        auto* rangeRow = new QHBoxLayout;
        rangeRow->addWidget(first_);
        rangeRow->addWidget(new QLabel(tr("to"), this));
        rangeRow->addWidget(last_);
        rangeRow->addWidget(new QLabel(tr("every"), this));
        rangeRow->addWidget(step_);
        rangeRow->addStretch();
        form->addRow(tr("Frames:"), rangeRow);
    }

    transparent_ = new QCheckBox(tr("Transparent background"), this);
    transparent_->setObjectName("transparentCheck");
    transparent_->setChecked(initial.transparent);
    transparent_->setToolTip(tr("Alpha 0 where no particle or box is drawn (not for JPEG)"));
    form->addRow(QString(), transparent_);

    problem_ = new QLabel(this);
    problem_->setObjectName("problemLabel");
    problem_->setWordWrap(true);
    problem_->setStyleSheet(QStringLiteral("color: #c0392b"));
    problem_->hide();

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(problem_);
    layout->addWidget(buttons);
}

ImageExportSettings ImageExportDialog::settings() const {
    ImageExportSettings s;
    s.path = path_->text().trimmed();
    s.size = QSize(width_->value(), height_->value());
    s.transparent = transparent_->isChecked();
    if (mode_ == Mode::Sequence) {
        s.first = std::size_t(first_->value());
        s.last = std::size_t(last_->value());
        s.step = std::size_t(step_->value());
    }
    return s;
}

void ImageExportDialog::accept() {
    const ImageExportSettings s = settings();
    try {
        const std::string path = s.path.toStdString();
        // Constructing them checks name and options.
        views::image::ImageFileWriter(path, s.fileOptions());
        if (mode_ == Mode::Sequence) {
            FrameFilePattern{path};
            if (s.first > s.last)
                throw model::Error("the first frame comes after the last");
        }
    } catch (const model::Error& error) {
        problem_->setText(QString::fromStdString(error.what()));
        problem_->show();
        return;
    }
    QDialog::accept();
}

void ImageExportDialog::browse() {
    const QString chosen = QFileDialog::getSaveFileName(
        this, windowTitle(), path_->text(), tr("Images (*.png *.tif *.tiff *.exr *.jpg *.jpeg)"),
        nullptr, QFileDialog::DontConfirmOverwrite);
    if (!chosen.isEmpty())
        path_->setText(chosen);
}

} // namespace coalesce::app

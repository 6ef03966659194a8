#include "app/ImageExportController.h"

#include "app/FrameFilePattern.h"
#include "app/ImageExportDialog.h"
#include "model/data/Error.h"
#include "views/ParticleView.h"
#include "views/image/ImageFileWriter.h"

#include <QDialog>
#include <QDir>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::app {
namespace {

const char* const kImagePathKey = "export/imagePath";
const char* const kSequencePathKey = "export/sequencePath";

} // namespace

ImageExportController::ImageExportController(model::Workbench& workbench, views::ParticleView& view,
                                             QWidget* dialogParent)
    : QObject(dialogParent), workbench_(workbench), view_(view), dialogParent_(dialogParent) {
    // A new frame on screen may be the one the sequence waits for.
    connect(&workbench_, &model::Workbench::shownFrameChanged, this, [this] {
        if (sequence_)
            scheduleStep();
    });
    connect(&workbench_, &model::Workbench::frameLoadFailed, this, [this](const QString& message) {
        if (!sequence_)
            return;
        const std::size_t frame = frameOfStep(sequence_->written);
        endSequence();
        Q_EMIT failed(tr("Image sequence stopped at frame %1: %2").arg(frame).arg(message));
    });
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this, [this] {
        if (!sequence_ || workbench_.currentDataSetId() == sequence_->dataSet)
            return;
        endSequence();
        Q_EMIT failed(tr("Image sequence stopped: another data set was made current"));
    });
}

ImageExportController::~ImageExportController() = default;

ImageExportSettings ImageExportController::defaultSettings() const {
    ImageExportSettings settings;
    settings.size = QSize(2 * view_.camera().viewportWidth(), 2 * view_.camera().viewportHeight());
    if (const model::DataSet* dataSet = workbench_.currentDataSet()) {
        settings.first = 0;
        settings.last = dataSet->frameCount() > 0 ? dataSet->frameCount() - 1 : 0;
    }
    return settings;
}

void ImageExportController::showImageDialog() {
    ImageExportSettings initial = defaultSettings();
    initial.path =
        QSettings().value(kImagePathKey, QDir::home().filePath("coalesce.png")).toString();
    auto* dialog = new ImageExportDialog(ImageExportDialog::Mode::Image, initial, 0, dialogParent_);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        QSettings().setValue(kImagePathKey, dialog->settings().path);
        exportImage(dialog->settings());
    });
    dialog->open();
}

void ImageExportController::showSequenceDialog() {
    const model::DataSet* dataSet = workbench_.currentDataSet();
    if (dataSet == nullptr) {
        Q_EMIT failed(tr("Export Image Sequence needs an open trajectory"));
        return;
    }
    ImageExportSettings initial = defaultSettings();
    initial.path =
        QSettings().value(kSequencePathKey, QDir::home().filePath("frame_####.png")).toString();
    auto* dialog = new ImageExportDialog(ImageExportDialog::Mode::Sequence, initial,
                                         dataSet->frameCount(), dialogParent_);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        QSettings().setValue(kSequencePathKey, dialog->settings().path);
        exportSequence(dialog->settings());
    });
    dialog->open();
}

void ImageExportController::render(const ImageExportSettings& settings, const std::string& path) {
    const views::image::ImageFileWriter writer(path, settings.fileOptions());
    views::ImageRequest request;
    request.width = settings.size.width();
    request.height = settings.size.height();
    request.transparent = settings.transparent;
    request.sixteenBits = writer.wantsSixteenBits();
    // Box lines and legend keep their share of the picture, as in an enlarged screenshot.
    request.overlayScale = double(request.height) / view_.camera().viewportHeight();
    writer.write(view_.renderImage(request));
}

void ImageExportController::exportImage(const ImageExportSettings& settings) {
    try {
        render(settings, settings.path.toStdString());
    } catch (const model::Error& error) {
        Q_EMIT failed(QString::fromStdString(error.what()));
        return;
    }
    Q_EMIT finished(tr("Exported %1 (%2×%3)")
                        .arg(settings.path)
                        .arg(settings.size.width())
                        .arg(settings.size.height()));
}

void ImageExportController::exportSequence(const ImageExportSettings& settings) {
    const model::DataSet* dataSet = workbench_.currentDataSet();
    QString problem;
    std::optional<FrameFilePattern> files;
    if (sequence_)
        problem = tr("An image sequence is being written already");
    else if (dataSet == nullptr)
        problem = tr("Export Image Sequence needs an open trajectory");
    else if (settings.step == 0 || settings.first > settings.last ||
             settings.last >= dataSet->frameCount())
        problem = tr("Frames %1 to %2 every %3 are not a range of %4's %5 frames")
                      .arg(settings.first)
                      .arg(settings.last)
                      .arg(settings.step)
                      .arg(QString::fromStdString(dataSet->displayName()))
                      .arg(dataSet->frameCount());
    else
        try {
            files.emplace(settings.path.toStdString());
        } catch (const model::Error& error) {
            problem = QString::fromStdString(error.what());
        }
    if (!problem.isEmpty()) {
        Q_EMIT failed(problem);
        return;
    }
    workbench_.setPlaying(false);
    sequence_ = Sequence{settings, *files, dataSet->id(), workbench_.currentFrameIndex(),
                         (settings.last - settings.first) / settings.step + 1};

    auto* dialog = new QDialog(dialogParent_);
    dialog->setObjectName("imageSequenceProgress");
    dialog->setWindowTitle(tr("Export Image Sequence"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowModality(Qt::WindowModal); // no frame changes behind the export's back
    auto* label =
        new QLabel(tr("Writing %1 images to %2").arg(sequence_->total).arg(settings.path), dialog);
    auto* bar = new QProgressBar(dialog);
    bar->setObjectName("progressBar");
    bar->setRange(0, int(sequence_->total));
    auto* cancelButton = new QPushButton(tr("Cancel"), dialog);
    cancelButton->setObjectName("cancelButton");
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(label);
    layout->addWidget(bar);
    layout->addWidget(cancelButton, 0, Qt::AlignRight);
    connect(cancelButton, &QPushButton::clicked, dialog, &QDialog::reject);
    connect(dialog, &QDialog::rejected, this, &ImageExportController::cancel);
    connect(this, &ImageExportController::progressChanged, bar,
            [bar](std::size_t written) { bar->setValue(int(written)); });
    progress_ = dialog;
    dialog->open();

    workbench_.setCurrentFrameIndex(settings.first);
    scheduleStep();
}

std::size_t ImageExportController::frameOfStep(std::size_t written) const {
    return sequence_->settings.first + written * sequence_->settings.step;
}

void ImageExportController::scheduleStep() {
    if (sequence_->stepScheduled)
        return;
    sequence_->stepScheduled = true;
    // After every slot of this turn has run: the view has the shown frame and its colours.
    QTimer::singleShot(0, this, &ImageExportController::step);
}

void ImageExportController::step() {
    if (!sequence_)
        return; // ended while this turn was queued
    sequence_->stepScheduled = false;
    const std::size_t frame = frameOfStep(sequence_->written);
    model::io::FrameCache& cache = workbench_.dataSet(sequence_->dataSet)->frames();
    // Only the frame itself will do, not the nearest stand-in the view may show meanwhile;
    // until it is loaded, shownFrameChanged() brings us back.
    const std::vector<std::size_t> loaded = cache.loadedFrames();
    if (!std::binary_search(loaded.begin(), loaded.end(), frame) ||
        view_.frame() != cache.nearest(frame))
        return;
    try {
        render(sequence_->settings, sequence_->files.fileFor(frame));
    } catch (const model::Error& error) {
        endSequence();
        Q_EMIT failed(QString::fromStdString(error.what()));
        return;
    }
    const std::size_t written = ++sequence_->written, total = sequence_->total;
    Q_EMIT progressChanged(written, total);
    if (written == total) {
        const QString path = sequence_->settings.path;
        endSequence();
        Q_EMIT finished(tr("Exported %1 images (%2)").arg(total).arg(path));
        return;
    }
    workbench_.setCurrentFrameIndex(frameOfStep(written));
    scheduleStep();
}

void ImageExportController::cancel() {
    if (!sequence_)
        return;
    const std::size_t written = sequence_->written, total = sequence_->total;
    endSequence();
    Q_EMIT cancelled(tr("Image sequence cancelled after %1 of %2 images").arg(written).arg(total));
}

void ImageExportController::endSequence() {
    const Sequence ended = *sequence_;
    sequence_.reset();
    if (workbench_.currentDataSetId() == ended.dataSet)
        workbench_.setCurrentFrameIndex(ended.returnTo);
    if (progress_) {
        progress_->disconnect(this); // closing it is no cancel
        progress_->close();
    }
}

} // namespace coalesce::app

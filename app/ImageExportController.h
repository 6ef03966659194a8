#pragma once
// File ▸ Export Image and Export Image Sequence: renders the 3D view as it is (camera,
// colours, box, legend) at any size through ParticleView::renderImage and writes PNG, TIFF,
// OpenEXR or JPEG files. GL must stay on the GUI thread, so a sequence renders one frame
// per event-loop turn: it asks the Workbench for each frame, which the frame cache loads
// in the background as during playback, and draws it once the view shows exactly that
// frame; a progress dialog with Cancel stays responsive meanwhile. The frame the user was
// at is restored afterwards. GUI thread only; Workbench and view must outlive it.

#include "app/FrameFilePattern.h"
#include "app/ImageExportSettings.h"
#include "model/Workbench.h"

#include <QObject>
#include <QPointer>
#include <QString>
#include <optional>

class QDialog;
class QWidget;

namespace coalesce::views {
class ParticleView;
}

namespace coalesce::app {

class ImageExportController : public QObject {
    Q_OBJECT

public:
    // Dialogs open over `dialogParent`.
    ImageExportController(model::Workbench& workbench, views::ParticleView& view,
                          QWidget* dialogParent);
    ~ImageExportController() override;

    // The dialogs, which end in exportImage() / exportSequence().
    void showImageDialog();
    void showSequenceDialog();

    // Writes one image of the view now; emits finished() or failed().
    void exportImage(const ImageExportSettings& settings);
    // Starts writing settings.first..last of the current data set; emits progressChanged()
    // per image and at the end finished(), failed() or cancelled(). Refused (failed())
    // while a sequence runs.
    void exportSequence(const ImageExportSettings& settings);
    // Stops a running sequence after the image being written; nothing is left half-written.
    void cancel();
    bool isExporting() const { return sequence_.has_value(); }

Q_SIGNALS:
    void progressChanged(std::size_t written, std::size_t total);
    void finished(const QString& message);
    void failed(const QString& message);
    void cancelled(const QString& message);

private:
    struct Sequence {
        ImageExportSettings settings;
        FrameFilePattern files;
        model::DataSetId dataSet;
        std::size_t returnTo; // the frame the user was at
        std::size_t total;
        std::size_t written = 0;
        bool stepScheduled = false;
    };

    // The size the dialogs offer: the view's, doubled.
    ImageExportSettings defaultSettings() const;
    // Renders the view's current picture into `path`; throws model::Error.
    void render(const ImageExportSettings& settings, const std::string& path);
    std::size_t frameOfStep(std::size_t written) const;
    // Next event-loop turn: write the current frame if the view shows it, else wait for it.
    void scheduleStep();
    void step();
    // Ends the sequence: back to the user's frame, progress dialog closed.
    void endSequence();

    model::Workbench& workbench_;
    views::ParticleView& view_;
    QWidget* dialogParent_;
    std::optional<Sequence> sequence_;
    QPointer<QDialog> progress_;
};

} // namespace coalesce::app

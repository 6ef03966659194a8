// File ▸ Export Image and Export Image Sequence on the real main window (xvfb-run, Mesa
// llvmpipe): the written files have the chosen size and show what the view shows, the
// dialog checks the name before closing, a sequence loads its frames in the background,
// writes one file per frame and returns to the user's frame, and Cancel stops it.

#include "app/ImageExportController.h"
#include "app/ImageExportDialog.h"
#include "tests/support/MainWindowHarness.h"

#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <cmath>

using namespace coalesce;
using app::ImageExportController;
using app::ImageExportSettings;

class ImageExportTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

    ImageExportController& controller() { return window().imageExport(); }

    static ImageExportSettings settings(const QString& path, QSize size, std::size_t first = 0,
                                        std::size_t last = 0, std::size_t step = 1) {
        ImageExportSettings s;
        s.path = path;
        s.size = size;
        s.first = first, s.last = last, s.step = step;
        return s;
    }

    QStringList filesIn(const QString& folder) {
        return QDir(temp_.filePath(folder)).entryList(QDir::Files);
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-image-export-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QVERIFY(tests::eventually([&] { return workbench_->currentDataSet() != nullptr; },
                                  kRenderTimeoutMs));
        QVERIFY(waitForCurrentFrame());
        for (const char* folder : {"seq", "cancel"})
            QVERIFY(QDir(temp_.path()).mkdir(folder));
    }

    void theFileMenuOffersBothExports() {
        QVERIFY(child<QAction>("exportImageAction") != nullptr);
        QVERIFY(child<QAction>("exportSequenceAction") != nullptr);
    }

    void anImageAtTwiceTheViewSizeShowsWhatTheViewShows() {
        const QImage screen = view().grabFramebuffer().convertToFormat(QImage::Format_RGB888);
        QSignalSpy finished(&controller(), &ImageExportController::finished);
        const QString path = temp_.filePath("view.png");
        controller().exportImage(settings(path, 2 * screen.size()));
        QCOMPARE(finished.count(), 1);
        const QImage image = QImage(path).convertToFormat(QImage::Format_RGB888);
        QCOMPARE(image.size(), 2 * screen.size());
        // Halved, the export is the screen picture up to edge anti-aliasing: compare the mean
        // difference with that between the screen and a flat background.
        const QImage halved =
            image.scaled(screen.size(), Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
        const QColor background = view().backgroundColour();
        double differs = 0.0, fromBackground = 0.0;
        for (int y = 0; y < screen.height(); ++y)
            for (int x = 0; x < screen.width(); ++x) {
                const uchar* a = screen.constScanLine(y) + 3 * x;
                const uchar* b = halved.constScanLine(y) + 3 * x;
                const int flat[3] = {background.red(), background.green(), background.blue()};
                for (int c = 0; c < 3; ++c) {
                    differs += std::abs(a[c] - b[c]);
                    fromBackground += std::abs(a[c] - flat[c]);
                }
            }
        QVERIFY2(fromBackground > 10.0 * screen.width() * screen.height(),
                 "the view shows too little to compare");
        QVERIFY2(differs < 0.15 * fromBackground,
                 qPrintable(QStringLiteral("mean difference %1, screen vs background %2")
                                .arg(differs / (3.0 * screen.width() * screen.height()))
                                .arg(fromBackground / (3.0 * screen.width() * screen.height()))));
    }

    void theDialogChecksTheNameAndWritesATransparentImage() {
        controller().showImageDialog();
        auto* dialog = window().findChild<app::ImageExportDialog*>("exportImageDialog");
        QVERIFY(dialog != nullptr);
        QCOMPARE(dialog->findChild<QSpinBox*>("widthSpin")->value(),
                 2 * view().camera().viewportWidth());
        dialog->findChild<QSpinBox*>("widthSpin")->setValue(300);
        dialog->findChild<QSpinBox*>("heightSpin")->setValue(200);
        dialog->findChild<QCheckBox*>("transparentCheck")->setChecked(true);
        auto* path = dialog->findChild<QLineEdit*>("pathEdit");
        path->setText(temp_.filePath("view.jpg"));
        dialog->accept(); // JPEG cannot be transparent: the dialog stays and says why
        QVERIFY(dialog->isVisible());
        QVERIFY(dialog->findChild<QLabel*>("problemLabel")->text().contains("JPEG has no alpha"));

        QSignalSpy finished(&controller(), &ImageExportController::finished);
        path->setText(temp_.filePath("dialog.png"));
        dialog->accept();
        QTRY_COMPARE(finished.count(), 1);
        const QImage image(temp_.filePath("dialog.png"));
        QCOMPARE(image.size(), QSize(300, 200));
        QVERIFY(image.hasAlphaChannel());
        QCOMPARE(image.pixelColor(0, image.height() - 1).alpha(), 0);
        QCOMPARE(image.pixelColor(150, 100).alpha(), 255); // the data in the middle
    }

    void aSequenceWritesEachFrameAndReturnsToTheUsersFrame() {
        workbench_->setCurrentFrameIndex(50);
        QVERIFY(waitForCurrentFrame());
        QSignalSpy finished(&controller(), &ImageExportController::finished);
        QSignalSpy progress(&controller(), &ImageExportController::progressChanged);
        controller().exportSequence(
            settings(temp_.filePath("seq/f_###.png"), QSize(160, 120), 10, 20, 5));
        QVERIFY(controller().isExporting());
        QVERIFY(window().findChild<QDialog*>("imageSequenceProgress") != nullptr);
        QVERIFY(tests::eventually([&] { return finished.count() == 1; }, kRenderTimeoutMs));
        QCOMPARE(progress.count(), 3);
        QCOMPARE(filesIn("seq"), (QStringList{"f_010.png", "f_015.png", "f_020.png"}));
        for (const QString& name : filesIn("seq"))
            QCOMPARE(QImage(temp_.filePath("seq/" + name)).size(), QSize(160, 120));
        QVERIFY(QImage(temp_.filePath("seq/f_010.png")) != QImage(temp_.filePath("seq/f_020.png")));
        QVERIFY(!controller().isExporting());
        QCOMPARE(workbench_->currentFrameIndex(), std::size_t(50));
        QVERIFY(tests::eventually(
            [&] { return !window().findChild<QDialog*>("imageSequenceProgress"); }, 5000));
    }

    void cancelStopsASequence() {
        QSignalSpy progress(&controller(), &ImageExportController::progressChanged);
        QSignalSpy cancelled(&controller(), &ImageExportController::cancelled);
        controller().exportSequence(
            settings(temp_.filePath("cancel/f_###.png"), QSize(160, 120), 0, 100));
        QVERIFY(tests::eventually([&] { return progress.count() >= 1; }, kRenderTimeoutMs));
        auto* dialog = window().findChild<QDialog*>("imageSequenceProgress");
        QVERIFY(dialog != nullptr);
        QTest::mouseClick(dialog->findChild<QPushButton*>("cancelButton"), Qt::LeftButton);
        QCOMPARE(cancelled.count(), 1);
        QVERIFY(!controller().isExporting());
        const qsizetype written = filesIn("cancel").size();
        QVERIFY(written >= 1 && written < 101);
        QTest::qWait(500); // nothing more is written afterwards
        QCOMPARE(filesIn("cancel").size(), written);
        for (const QString& name : filesIn("cancel"))
            QVERIFY2(name.endsWith(".png"), qPrintable(name)); // no temporary file
    }

    void cleanupTestCase() {
        QVERIFY2(logged(views::LogPanel::Severity::Error, {}).isEmpty(),
                 qPrintable(logged(views::LogPanel::Severity::Error, {}).join('\n')));
        window_.reset();
    }
};

int main(int argc, char** argv) {
    return tests::runMainWindowTest<ImageExportTest>(argc, argv);
}

#include "ImageExportTest.moc"

#pragma once
// The fixture of the GUI tests that drive the real main window (xvfb-run, Mesa llvmpipe): a
// Workbench and a shown MainWindow on it, children found by object name, the log, waits with a
// wall-clock limit, particles projected to pixels, and screenshots kept on request. A test
// class derives from QObject and this; everything runs on the GUI thread.

#include "app/MainWindow.h"
#include "model/Workbench.h"
#include "tests/support/GuiTestSupport.h"
#include "views/ParticleView.h"

#include <QApplication>
#include <QComboBox>
#include <QCursor>
#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QPixmap>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace coalesce::tests {

// Like QTRY_VERIFY, but the limit is wall-clock time: QTRY counts only its sleeps, and a
// condition that renders a frame takes far longer than the sleep.
inline bool eventually(const std::function<bool()>& condition, int timeoutMs) {
    QDeadlineTimer deadline(timeoutMs);
    while (!condition()) {
        if (deadline.hasExpired())
            return false;
        QTest::qWait(50);
    }
    return true;
}

inline QRgb pixelAt(const QImage& image, const glm::dvec2& p) {
    return image.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
}

// A particle of the shown frame as the camera sees it.
struct ProjectedParticle {
    std::size_t index;
    glm::dvec2 centre;
    double depth; // window depth, 0 near .. 1 far
    double radiusPixels;
};

class MainWindowHarness {
protected:
    static constexpr int kRenderTimeoutMs = 60000; // the first frame includes shader JIT
    static inline const QString kDemo =
        QStringLiteral(COALESCE_TEST_DATA_DIR "/dev-small/traj.dump.gz");

    QTemporaryDir temp_; // for files a test writes
    std::unique_ptr<model::Workbench> workbench_;
    std::unique_ptr<app::MainWindow> window_;

    // An empty Workbench, with settings and the index cache in a throw-away test location
    // named after the test; false when temp_ or the demo trajectory is missing.
    bool startWorkbench(const QString& applicationName) {
        QStandardPaths::setTestModeEnabled(true);
        QApplication::setOrganizationName("Coalesce");
        QApplication::setApplicationName(applicationName);
        QSettings().clear();
        workbench_ = std::make_unique<model::Workbench>();
        return temp_.isValid() && QFile::exists(kDemo);
    }

    app::MainWindow& window() { return *window_; }
    views::ParticleView& view() { return window_->particleView(); }

    // Fails the test function (and returns nullptr) when the window has no such child.
    template <typename T> T* child(const char* name) {
        T* widget = window_->findChild<T*>(QString::fromLatin1(name));
        if (widget == nullptr)
            QTest::qFail(qPrintable(QStringLiteral("no child named %1").arg(name)), __FILE__,
                         __LINE__);
        return widget;
    }

    // Steps a combo box with the keyboard, as a user would, to the entry starting with `text`;
    // false when there is none or the box is disabled.
    static bool chooseEntry(QComboBox* combo, const QString& text) {
        const int target = combo->findText(text, Qt::MatchStartsWith);
        if (target < 0 || !combo->isEnabled())
            return false;
        while (combo->currentIndex() != target)
            QTest::keyClick(combo, combo->currentIndex() < target ? Qt::Key_Down : Qt::Key_Up);
        return true;
    }

    // The entries of the menu bar's menu with this title ("&View"); empty when there is none.
    QList<QAction*> menuEntries(const QString& title) {
        for (QAction* menu : window_->menuBar()->actions())
            if (menu->text() == title && menu->menu() != nullptr)
                return menu->menu()->actions();
        return {};
    }

    // Rows of the log with this severity whose message contains `text`.
    QStringList logged(views::LogPanel::Severity severity, const QString& text) {
        return loggedMessages(window_->logPanel(), severity, text);
    }

    // A new main window on workbench_ in place of the old one, shown; false when it is not
    // exposed in time.
    bool showNewWindow() {
        // Xvfb's pointer rests at the screen centre: over the 3D view it would hover a particle
        // (tooltip, hover halo) and change the pixels the tests check.
        QCursor::setPos(QGuiApplication::primaryScreen()->geometry().bottomRight());
        window_ = std::make_unique<app::MainWindow>(*workbench_);
        window_->show();
        return QTest::qWaitForWindowExposed(window_.get(), kRenderTimeoutMs);
    }

    // Whether the view comes to show the workbench's current frame (it arrives from the
    // cache's loader thread) in time.
    bool waitForCurrentFrame() {
        const std::int64_t step = workbench_->currentDataSet()->trajectory().frames->timestep(
            workbench_->currentFrameIndex());
        return eventually([&] { return view().frame() && view().frame()->timestep == step; },
                          kRenderTimeoutMs);
    }

    // The particles of the frame the view draws whose centres project inside `image`, at
    // least `marginPixels` from its edges.
    std::vector<ProjectedParticle> projectParticles(const QImage& image, int marginPixels = 0) {
        std::vector<ProjectedParticle> out;
        const auto frame = view().frame();
        const views::Camera& camera = view().camera();
        const model::ParticleTypes& types = view().particleTypes();
        for (std::size_t i = 0; i < frame->size(); ++i) {
            const glm::dvec3 p = frame->positions[i];
            const auto type = types.find(frame->typeName(i));
            const double radius = type ? types[*type].radius : 0.5;
            const glm::dvec3 s = camera.project(p);
            const glm::dvec3 edge = camera.project(p + radius * camera.right());
            if (s.z <= 0.0 || s.z >= 1.0 || s.x < marginPixels || s.y < marginPixels ||
                s.x >= image.width() - marginPixels || s.y >= image.height() - marginPixels)
                continue;
            out.push_back({i, glm::dvec2(s), s.z, glm::length(glm::dvec2(edge - s))});
        }
        return out;
    }

    // Saves an image of `widget` as COALESCE_SCREENSHOT_DIR/fileName when that is set.
    static void keepWidgetScreenshot(QWidget& widget, const QString& fileName) {
        saveScreenshot(fileName, [&] { return widget.grab(); });
    }

    // The same for the whole window: QWidget::grab() leaves out what the GL widget paints with
    // QPainter (the legend), so the view's own framebuffer is laid over its place.
    void keepWindowScreenshot(const QString& fileName) {
        saveScreenshot(fileName, [&] {
            QPixmap image = window().grab();
            QPainter painter(&image);
            painter.drawImage(QRect(view().mapTo(window_.get(), QPoint(0, 0)), view().size()),
                              view().grabFramebuffer());
            painter.end();
            return image;
        });
    }

private:
    static void saveScreenshot(const QString& fileName, const std::function<QPixmap()>& grab) {
        const QByteArray dir = qgetenv("COALESCE_SCREENSHOT_DIR");
        if (dir.isEmpty())
            return;
        QTest::qWait(200); // let pending layout requests settle first
        grab().save(QDir(QString::fromLocal8Bit(dir)).filePath(fileName));
    }
};

// main() of a test class driving the main window.
template <typename Test> int runMainWindowTest(int argc, char** argv) {
    // The default format must be set before the application exists (Qt requirement).
    QSurfaceFormat::setDefaultFormat(views::ParticleView::defaultSurfaceFormat());
    QApplication application(argc, argv);
    Test test;
    return QTest::qExec(&test, argc, argv);
}

} // namespace coalesce::tests

#include "app/HeadlessPlatform.h"

#include "app/CliSupport.h"
#include "model/data/Error.h"
#include "views/render/OffscreenGlContext.h"

#include <QByteArray>
#include <QtGlobal>
#include <cstdlib>

namespace coalesce::app {
namespace {

// Qt 6.4 has one EGL platform that starts without a window system: eglfs with its base
// device integration ("none"; the others need a DRM device, X or Qt's emulator).
// minimalegl aborts creating a window surface, which surfaceless EGL has not.
constexpr const char* kEglfsEnvironment[][2] = {
    {"QT_QPA_PLATFORM", "eglfs"},
    {"QT_QPA_EGLFS_INTEGRATION", "none"},
    // The base integration opens a framebuffer device only to ask for the screen's size and
    // aborts without one; /dev/null opens, and the size is given below instead.
    {"QT_QPA_EGLFS_FB", "/dev/null"},
    // The screen is never shown: 960×480 pixels on 254×127 mm, 96 dpi as under X.
    {"QT_QPA_EGLFS_WIDTH", "960"},
    {"QT_QPA_EGLFS_HEIGHT", "480"},
    {"QT_QPA_EGLFS_PHYSICAL_WIDTH", "254"},
    {"QT_QPA_EGLFS_PHYSICAL_HEIGHT", "127"},
    {"QT_QPA_EGLFS_DEPTH", "32"},
    // The legend's font as xcb gives it (Sans Serif 9 pt at 96 dpi), so images are the
    // ones drawn under xvfb-run.
    {"QT_QPA_PLATFORMTHEME", "generic"},
    {"QT_FONT_DPI", "96"},
    // Nothing to read input from; Ctrl-C stays with the command (eglfs would deliver it
    // through an event loop this command does not run); the terminal stays as it is.
    {"QT_QPA_EGLFS_DISABLE_INPUT", "1"},
    {"QT_QPA_NO_SIGNAL_HANDLER", "1"},
    {"QT_QPA_ENABLE_TERMINAL_KEYBOARD", "1"},
    {"QT_QPA_PRESERVE_CONSOLE_STATE", "1"},
};

bool isSet(const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0';
}

QtMessageHandler gQtHandler = nullptr;

// What eglfs says on every start of this route and is no news here: the one framebuffer
// query the environment cannot answer (the refresh rate), and that llvmpipe renders in
// software. Everything else passes.
void dropExpectedEglfsNotes(QtMsgType type, const QMessageLogContext& context,
                            const QString& message) {
    if (message.startsWith(QLatin1String("eglconvenience: Could not")) ||
        message.startsWith(QLatin1String("Running on a software rasterizer (LLVMpipe)")))
        return;
    gQtHandler(type, context, message);
}

// The EGL route where neither a window system nor the user's platform choice is there.
void setUpEglRoute() {
    if (isSet("DISPLAY") || isSet("WAYLAND_DISPLAY") || isSet("QT_QPA_PLATFORM"))
        return;
    // Mesa's EGL takes the platform of the default display, the one eglfs opens, from here.
    qputenv("EGL_PLATFORM", "surfaceless");
    try {
        views::render::OffscreenGlContext::requireEglDisplay();
    } catch (const model::Error& error) {
        throw model::Error("no X server (DISPLAY unset) and " + error.message() +
                           ", or run under xvfb-run");
    }
    for (const auto& [name, value] : kEglfsEnvironment)
        qputenv(name, value);
    gQtHandler = qInstallMessageHandler(dropExpectedEglfsNotes);
}

} // namespace

int chooseHeadlessPlatform() {
    return guarded([] {
        setUpEglRoute();
        return int(kExitOk);
    });
}

} // namespace coalesce::app

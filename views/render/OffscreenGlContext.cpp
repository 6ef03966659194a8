#include "views/render/OffscreenGlContext.h"

#include "model/data/Error.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <QGuiApplication>
#include <algorithm>
#include <cstdio>
#include <string>

namespace coalesce::views::render {
namespace {

bool is45Core(const QSurfaceFormat& format) {
    return format.version() >= qMakePair(4, 5) && format.profile() == QSurfaceFormat::CoreProfile;
}

std::string eglFailure(const char* call) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
    return std::string(call) + " failed with EGL error " + code;
}

// eglfs draws on EGL's default display (Mesa's surfaceless one when EGL_PLATFORM says so);
// an adopted context must live there too.
EGLDisplay defaultDisplay() {
    const EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr))
        throw model::Error("EGL cannot open a display (" + eglFailure("eglInitialize") +
                           "); Mesa's EGL (libegl-mesa0, libgl1-mesa-dri) opens one without a "
                           "window system");
    return display;
}

std::string platformName() {
    return QGuiApplication::platformName().toStdString();
}

// Qt 6.4's eglfs looks for configs with EGL_WINDOW_BIT to make a context, which Mesa's
// surfaceless platform has none of (only pbuffer configs).
bool onSurfacelessEgl() {
    return QGuiApplication::platformName() == QLatin1String("eglfs") &&
           qgetenv("EGL_PLATFORM") == "surfaceless";
}

} // namespace

OffscreenGlContext::OffscreenGlContext(QSurfaceFormat format) {
    format.setSamples(0);
    if (onSurfacelessEgl()) {
        adoptFromEgl(format);
    } else {
        context_ = std::make_unique<QOpenGLContext>();
        context_->setFormat(format);
        if (!context_->create())
            throw model::Error("no OpenGL context on the Qt platform " + platformName() +
                               ": it needs an X server with OpenGL 4.5 (xvfb-run with Mesa); with "
                               "no X server and QT_QPA_PLATFORM unset, Mesa's surfaceless EGL "
                               "gives one");
    }
    if (!is45Core(context_->format()))
        throw model::Error("the OpenGL context on the Qt platform " + platformName() + " offers " +
                           std::to_string(context_->format().majorVersion()) + "." +
                           std::to_string(context_->format().minorVersion()) +
                           ", not 4.5 core: Mesa's llvmpipe gives 4.5 core");
    surface_.setFormat(context_->format());
    surface_.create();
    if (!surface_.isValid() || !context_->makeCurrent(&surface_))
        throw model::Error("cannot make the OpenGL context current on an offscreen surface of "
                           "the Qt platform " +
                           platformName());
    context_->doneCurrent();
}

OffscreenGlContext::EglContext::~EglContext() {
    if (context != nullptr)
        eglDestroyContext(display, context);
}

void OffscreenGlContext::requireEglDisplay() {
    // Left initialised: eglfs initialises the same display again, which is then a no-op.
    defaultDisplay();
}

void OffscreenGlContext::adoptFromEgl(const QSurfaceFormat& format) {
    const EGLDisplay display = defaultDisplay();
    if (!eglBindAPI(EGL_OPENGL_API))
        throw model::Error("EGL has no desktop OpenGL: " + eglFailure("eglBindAPI"));
    // A pbuffer config: the context draws into framebuffer objects only, and Qt derives the
    // context's format from its config.
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                       EGL_PBUFFER_BIT,
                                       EGL_RENDERABLE_TYPE,
                                       EGL_OPENGL_BIT,
                                       EGL_DEPTH_SIZE,
                                       std::max(format.depthBufferSize(), 0),
                                       EGL_STENCIL_SIZE,
                                       std::max(format.stencilBufferSize(), 0),
                                       EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &configs) || configs == 0)
        throw model::Error("EGL offers no OpenGL pbuffer config with depth and stencil");
    const EGLint debug = format.testOption(QSurfaceFormat::DebugContext) ? EGL_TRUE : EGL_FALSE;
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        format.majorVersion(),
                                        EGL_CONTEXT_MINOR_VERSION,
                                        format.minorVersion(),
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_CONTEXT_OPENGL_DEBUG,
                                        debug,
                                        EGL_NONE};
    const EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT)
        throw model::Error("no OpenGL " + std::to_string(format.majorVersion()) + "." +
                           std::to_string(format.minorVersion()) +
                           " core context through EGL: " + eglFailure("eglCreateContext") +
                           " (Mesa's llvmpipe, libgl1-mesa-dri, gives one)");
    adopted_.display = display;
    adopted_.context = context;
    context_.reset(QNativeInterface::QEGLContext::fromNative(context, display));
    if (!context_)
        throw model::Error("the Qt platform " + platformName() + " cannot adopt an EGL context");
}

} // namespace coalesce::views::render

#pragma once
// An OpenGL 4.5 core context that can be made current on an offscreen surface, for drawing
// with no window: made by Qt (xcb: X servers, xvfb-run), or on the eglfs platform over Mesa's
// surfaceless EGL (EGL_PLATFORM=surfaceless), whose configs Qt 6.4's eglfs rejects (they lack
// EGL_WINDOW_BIT), created with EGL and adopted by Qt. Needs the QGuiApplication; GUI thread.
// Owns the context and the surface; whatever draws with them must be gone before this.

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <memory>

namespace coalesce::views::render {

class OffscreenGlContext {
public:
    // `format` asks for 4.5 core (and, with QSurfaceFormat::DebugContext, KHR_debug output);
    // its samples are ignored, drawing goes to framebuffer objects with their own. Throws
    // model::Error naming the platform and what is missing when no such context can be made.
    explicit OffscreenGlContext(QSurfaceFormat format);

    // Before the QApplication, for the EGL route: throws model::Error with the EGL error
    // when EGL cannot open its default display (the one eglfs draws on), as eglfs would
    // abort then.
    static void requireEglDisplay();

    QOpenGLContext& context() { return *context_; }
    QOffscreenSurface& surface() { return surface_; }

private:
    void adoptFromEgl(const QSurfaceFormat& format);

    // Qt does not destroy a context it adopted: this does, after context_ is gone.
    struct EglContext {
        void* display = nullptr; // EGLDisplay, EGLContext
        void* context = nullptr;
        EglContext() = default;
        EglContext(const EglContext&) = delete;
        EglContext& operator=(const EglContext&) = delete;
        ~EglContext();
    };

    EglContext adopted_; // empty unless adopted from EGL
    std::unique_ptr<QOpenGLContext> context_;
    QOffscreenSurface surface_;
};

} // namespace coalesce::views::render

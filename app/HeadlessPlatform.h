#pragma once
// How `coalesce render` and `coalesce bench render` reach OpenGL 4.5, decided before the
// QApplication exists: through the window system when there is one (DISPLAY or
// WAYLAND_DISPLAY set; xvfb-run) or the Qt platform the user chose (QT_QPA_PLATFORM); else,
// with no X server at all, through Qt's eglfs platform on Mesa's surfaceless EGL
// (views::render::OffscreenGlContext makes the context there). The user needs no
// environment variables for either.

namespace coalesce::app {

// A subcommand's first step: sets up the process environment for the EGL route where it
// applies. Returns kExitOk to go on, or kExitError after printing what is missing when EGL
// cannot open a display without a window system either.
int chooseHeadlessPlatform();

} // namespace coalesce::app

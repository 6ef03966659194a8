#pragma once
// Whether the GUI can open a window, asked before the QApplication exists: Qt's xcb platform
// aborts the process when it finds no X server, which is no way to tell a user on an ssh
// session or a login node what to do instead.

#include <optional>
#include <string>

namespace coalesce::app {

// Why no window can open here (no DISPLAY or WAYLAND_DISPLAY set, or no X server answering
// at DISPLAY), as a clause for a message; nullopt when one can, or when the user chose a Qt
// platform other than xcb (QT_QPA_PLATFORM), which reports its own problems.
std::optional<std::string> whyNoDisplay();

} // namespace coalesce::app

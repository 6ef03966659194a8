#include "app/DisplayProbe.h"

#include <cstdlib>
#include <string_view>
#include <xcb/xcb.h>

namespace coalesce::app {
namespace {

std::string_view environment(const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr ? value : "";
}

} // namespace

std::optional<std::string> whyNoDisplay() {
    const std::string_view platform = environment("QT_QPA_PLATFORM");
    if (!platform.empty() && !platform.starts_with("xcb"))
        return std::nullopt;
    const std::string_view display = environment("DISPLAY");
    if (display.empty()) {
        // Without a platform named, Qt takes Wayland where a compositor announces itself.
        if (platform.empty() && !environment("WAYLAND_DISPLAY").empty())
            return std::nullopt;
        return "no display (DISPLAY is not set)";
    }
    // The connection Qt would make, made once more: a failed one is all xcb tells about why.
    xcb_connection_t* connection = xcb_connect(nullptr, nullptr);
    const bool failed = xcb_connection_has_error(connection) != 0;
    xcb_disconnect(connection);
    if (failed)
        return "cannot connect to the X server at DISPLAY=" + std::string(display);
    return std::nullopt;
}

} // namespace coalesce::app

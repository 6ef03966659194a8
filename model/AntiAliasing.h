#pragma once
// How the 3D view smooths the staircase along glyph silhouettes and lines, on screen and in
// exported images alike. A model type: sessions and the command line name the modes too.

#include <optional>
#include <string>
#include <string_view>

namespace coalesce::model {

enum class AntiAliasing {
    // The surface format's 4× multisampling: edges from the glyphs' analytic sample masks,
    // each glyph pixel ray cast once per sample (the default).
    Msaa,
    // One sample per pixel, then FXAA over the image (views/render/FxaaPass.h): one ray cast
    // per pixel, edges judged from the colours only.
    Fxaa,
    // One sample per pixel as drawn: hard edges.
    None,
};

inline constexpr AntiAliasing kAntiAliasingModes[] = {AntiAliasing::Msaa, AntiAliasing::Fxaa,
                                                      AntiAliasing::None};

// Each mode for people, declared once: the View ▸ Anti-Aliasing entries are made from these.
struct AntiAliasingDescription {
    const char* label;      // the menu's text, '&' before the mnemonic
    const char* tip;        // the status bar's text
    const char* actionName; // the menu action's object name
};
constexpr AntiAliasingDescription describe(AntiAliasing mode) {
    switch (mode) {
    case AntiAliasing::Msaa:
        return {"&Multisampling (MSAA 4×)",
                "Smooth edges from four samples per pixel: the most exact",
                "antiAliasingMsaaAction"};
    case AntiAliasing::Fxaa:
        return {"&FXAA",
                "One sample per pixel, edges smoothed afterwards from the colours: less work "
                "per pixel",
                "antiAliasingFxaaAction"};
    case AntiAliasing::None:
        break;
    }
    return {"&None", "One sample per pixel, hard edges", "antiAliasingNoneAction"};
}

// "msaa", "fxaa", "none": the command line's and the session file's names.
constexpr std::string_view nameOf(AntiAliasing mode) {
    return mode == AntiAliasing::Msaa ? "msaa" : mode == AntiAliasing::Fxaa ? "fxaa" : "none";
}
constexpr std::optional<AntiAliasing> antiAliasingNamed(std::string_view name) {
    for (const AntiAliasing mode : kAntiAliasingModes)
        if (nameOf(mode) == name)
            return mode;
    return std::nullopt;
}
// "msaa, fxaa or none", for messages that list the names.
inline std::string antiAliasingChoices() {
    std::string text;
    for (const AntiAliasing mode : kAntiAliasingModes)
        text.append(text.empty()                 ? ""
                    : mode == AntiAliasing::None ? " or "
                                                 : ", ")
            .append(nameOf(mode));
    return text;
}

} // namespace coalesce::model

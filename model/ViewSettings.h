#pragma once
// Every setting of the 3D view the user chooses in the View menu, as one plain value, and one
// table that describes each of them once: the menu's actions, the session file's fields and
// `coalesce render`'s options are all made from it. Qt-free; the table never changes.

#include "model/AntiAliasing.h"

#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace coalesce::model {

struct ViewSettings {
    bool showBox = true;
    bool colourBoxAxes = true; // periodic cell axes red, green, blue; others grey
    bool showLegend = true;
    bool showAxes = true; // the gizmo in the bottom-right corner
    bool clusterEllipsoids = false;
    // The ellipsoids in the colours of their clusters' tendency (views/ClusterTendency.h)
    // instead of their cluster or track colours. sRGB in [0, 1].
    bool tendencyColours = false;
    glm::vec3 steadyColour{0.95f, 0.80f, 0.15f};   // yellow
    glm::vec3 growingColour{0.20f, 0.75f, 0.25f};  // green
    glm::vec3 decayingColour{0.85f, 0.20f, 0.15f}; // red
    bool flowArrows = false; // the flow groups the run's diagram shows, as moving arrows
    // On from the start: a new user's first run should show its clusters at once. The
    // window's, not the renderer's: it decides what a finished run does to the colouring.
    bool colourByFinishedRun = true;
    bool velocityArrows = false;
    bool occlusionCulling = true; // the same image, faster: on by default
    bool ambientOcclusion = false;
    int occlusionResolution = 64; // cells along the data's longest axis
    double occlusionStrength = 1.0;
    bool depthCueing = false;
    AntiAliasing antiAliasing = AntiAliasing::Msaa;
    bool imageSpaceNormals = false;
    bool statistics = false;

    bool operator==(const ViewSettings&) const = default;
};

// Where a setting lives in ViewSettings; the type decides how the menu (a checkable entry for
// bool, a colour chooser for a colour), the session file (JSON bool, integer, number, name or
// [r, g, b] from 0 to 1) and the command line (a flag for bool, else an option with a value;
// a colour as hex RRGGBB) present it.
using ViewSettingField =
    std::variant<bool ViewSettings::*, int ViewSettings::*, double ViewSettings::*,
                 AntiAliasing ViewSettings::*, glm::vec3 ViewSettings::*>;

// One setting, declared once. Its default is what ViewSettings{} holds.
struct ViewSettingDescriptor {
    const char* key;   // unique; its menu action's object name is key + "Action"
    const char* label; // the menu's text, '&' before the mnemonic
    const char* tip;   // the status bar's text, and the command line's help
    ViewSettingField field;
    double minimum = 0.0; // the range of an int or double setting, inclusive
    double maximum = 0.0;
    // Its JSON path below the session's "view" object ("switches.showBox"); empty when sessions
    // do not keep it.
    const char* sessionField = "";
    const char* renderOption = ""; // `coalesce render`'s option ("--ao"); empty: none
    const char* renderValue = "";  // the option's value in the help ("CELLS"); flags have none
};

// In the View menu's order.
std::span<const ViewSettingDescriptor> viewSettingDescriptors();
// nullptr when no setting has that key.
const ViewSettingDescriptor* viewSettingDescriptor(std::string_view key);

// "4 to 256": an int or double setting's range, for messages and help.
std::string viewSettingRange(const ViewSettingDescriptor& d);
// The setting's value in `settings` as the command line writes it: "on" / "off", "64", "2.5",
// "msaa", "f2cc26".
std::string viewSettingText(const ViewSettingDescriptor& d, const ViewSettings& settings);

// A colour as the command line writes it: six hex digits RRGGBB, optionally after a '#'.
std::string hexColour(const glm::vec3& colour);
// nullopt for text that is not such a colour.
std::optional<glm::vec3> colourFromHex(std::string_view text);

// `current` with every setting a session keeps taken from `session`: applying a session leaves
// the others as the user has them.
ViewSettings withSessionSettings(ViewSettings current, const ViewSettings& session);

} // namespace coalesce::model

#include "model/ViewSettings.h"

#include "model/Overloaded.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace coalesce::model {
namespace {

using S = ViewSettings;

// The session names and the render options are files' and scripts' contracts: never rename.
const std::array kDescriptors = {
    ViewSettingDescriptor{.key = "showBox",
                          .label = "Show &Box",
                          .tip = "Draw the simulation cell's outline",
                          .field = &S::showBox,
                          .sessionField = "switches.showBox"},
    ViewSettingDescriptor{.key = "boxAxes",
                          .label = "Colour Box &Axes",
                          .tip = "Periodic cell axes in red, green, blue; others grey",
                          .field = &S::colourBoxAxes,
                          .sessionField = "switches.colourBoxAxes"},
    ViewSettingDescriptor{.key = "showLegend",
                          .label = "Show Colour &Legend",
                          .tip = "The colour map's scale beside the particles",
                          .field = &S::showLegend,
                          .sessionField = "switches.showLegend"},
    ViewSettingDescriptor{.key = "showAxes",
                          .label = "Show A&xes",
                          .tip = "The x, y, z directions in the bottom-right corner",
                          .field = &S::showAxes,
                          .sessionField = "switches.showAxes"},
    ViewSettingDescriptor{.key = "clusterEllipsoids",
                          .label = "Cluster &Ellipsoids",
                          .tip = "Draw each cluster as its ellipsoid instead of its particles "
                                 "(colouring by cluster or track)",
                          .field = &S::clusterEllipsoids,
                          .sessionField = "switches.clusterEllipsoids",
                          .renderOption = "--cluster-ellipsoids"},
    ViewSettingDescriptor{.key = "tendencyColours",
                          .label = "Colour Ellipsoids by &Tendency",
                          .tip = "Colour each cluster ellipsoid by how its size changed since the "
                                 "previous frame: growing, steady, decaying (the full colour "
                                 "from 20 % a frame on)",
                          .field = &S::tendencyColours,
                          .sessionField = "switches.tendencyColours",
                          .renderOption = "--tendency"},
    ViewSettingDescriptor{.key = "steadyColour",
                          .label = "&Steady Colour…",
                          .tip = "The colour of a cluster ellipsoid of the same size as in the "
                                 "previous frame, or born in this one",
                          .field = &S::steadyColour,
                          .sessionField = "tendency.steady",
                          .renderOption = "--steady-colour",
                          .renderValue = "RRGGBB"},
    ViewSettingDescriptor{.key = "growingColour",
                          .label = "&Growing Colour…",
                          .tip = "The colour of a cluster ellipsoid that grew since the previous "
                                 "frame",
                          .field = &S::growingColour,
                          .sessionField = "tendency.growing",
                          .renderOption = "--growing-colour",
                          .renderValue = "RRGGBB"},
    ViewSettingDescriptor{.key = "decayingColour",
                          .label = "&Decaying Colour…",
                          .tip = "The colour of a cluster ellipsoid that shrank since the "
                                 "previous frame",
                          .field = &S::decayingColour,
                          .sessionField = "tendency.decaying",
                          .renderOption = "--decaying-colour",
                          .renderValue = "RRGGBB"},
    ViewSettingDescriptor{.key = "flowArrows",
                          .label = "&Flow-Group Arrows",
                          .tip = "Draw each flow group the run's diagram shows as an arrow moving "
                                 "from where its molecules left a cluster to where they joined "
                                 "the next, sized by the cube root of its count, red to blue by "
                                 "the share of its source cluster it carries",
                          .field = &S::flowArrows,
                          .sessionField = "switches.flowArrows",
                          .renderOption = "--flow-arrows"},
    ViewSettingDescriptor{.key = "colourByFinishedRun",
                          .label = "Colour by &Finished Run",
                          .tip = "When a cluster run finishes, colour the particles by its "
                                 "clusters",
                          .field = &S::colourByFinishedRun},
    ViewSettingDescriptor{.key = "velocityArrows",
                          .label = "Velocity &Arrows",
                          .tip = "Draw an arrow along each particle's velocity (frames with "
                                 "velocities), 3 radii of the largest particle long at the "
                                 "root-mean-square speed",
                          .field = &S::velocityArrows,
                          .sessionField = "switches.velocityArrows",
                          .renderOption = "--velocity-arrows"},
    ViewSettingDescriptor{.key = "culling",
                          .label = "Occlusion &Culling",
                          .tip = "Skip grid cells hidden behind others: the same image, faster "
                                 "on dense data",
                          .field = &S::occlusionCulling,
                          .sessionField = "switches.occlusionCulling"},
    ViewSettingDescriptor{.key = "ambientOcclusion",
                          .label = "&Ambient Occlusion",
                          .tip = "Darken what dense surroundings shut in: shows cavities and "
                                 "depth",
                          .field = &S::ambientOcclusion,
                          .sessionField = "switches.ambientOcclusion",
                          .renderOption = "--ao"},
    ViewSettingDescriptor{.key = "occlusionResolution",
                          .label = "Ambient Occlusion &Resolution",
                          .tip = "Cells of the ambient occlusion's density volume along the "
                                 "data's longest axis",
                          .field = &S::occlusionResolution,
                          .minimum = 4,
                          .maximum = 256,
                          .sessionField = "ambientOcclusion.resolution",
                          .renderOption = "--ao-resolution",
                          .renderValue = "CELLS"},
    ViewSettingDescriptor{.key = "occlusionStrength",
                          .label = "Ambient Occlusion &Strength",
                          .tip = "How strongly ambient occlusion darkens",
                          .field = &S::occlusionStrength,
                          .minimum = 0,
                          .maximum = 10,
                          .sessionField = "ambientOcclusion.strength",
                          .renderOption = "--ao-strength",
                          .renderValue = "S"},
    ViewSettingDescriptor{.key = "depthCueing",
                          .label = "&Depth Cueing",
                          .tip = "Fade particles towards the background with distance",
                          .field = &S::depthCueing,
                          .sessionField = "switches.depthCueing",
                          .renderOption = "--depth-cueing"},
    ViewSettingDescriptor{.key = "antiAliasing",
                          .label = "Anti-&Aliasing",
                          .tip = "Smooth edges by 4x multisampling (msaa), by FXAA over the "
                                 "image (fxaa) or not at all (none)",
                          .field = &S::antiAliasing,
                          .sessionField = "antiAliasing",
                          .renderOption = "--anti-aliasing",
                          .renderValue = "MODE"},
    ViewSettingDescriptor{.key = "imageSpaceNormals",
                          .label = "Image-space &Normals",
                          .tip = "Shade particles of a pixel or less by the surface they form, "
                                 "not their own noise",
                          .field = &S::imageSpaceNormals,
                          .sessionField = "switches.imageSpaceNormals",
                          .renderOption = "--image-space-normals"},
    ViewSettingDescriptor{.key = "statistics",
                          .label = "Rendering &Statistics",
                          .tip = "Show what each frame draws and how long it takes",
                          .field = &S::statistics,
                          .sessionField = "switches.statistics"},
};

// Without trailing zeros: 4, 2.5.
std::string numberText(double x) {
    std::string text = std::to_string(x);
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.')
        text.pop_back();
    return text;
}

} // namespace

std::span<const ViewSettingDescriptor> viewSettingDescriptors() {
    return kDescriptors;
}

const ViewSettingDescriptor* viewSettingDescriptor(std::string_view key) {
    const auto it = std::ranges::find(
        kDescriptors, key, [](const ViewSettingDescriptor& d) { return std::string_view(d.key); });
    return it == kDescriptors.end() ? nullptr : &*it;
}

std::string viewSettingRange(const ViewSettingDescriptor& d) {
    return numberText(d.minimum) + " to " + numberText(d.maximum);
}

std::string viewSettingText(const ViewSettingDescriptor& d, const ViewSettings& settings) {
    return std::visit(
        Overloaded{[&](bool ViewSettings::*m) { return std::string(settings.*m ? "on" : "off"); },
                   [&](int ViewSettings::*m) { return std::to_string(settings.*m); },
                   [&](double ViewSettings::*m) { return numberText(settings.*m); },
                   [&](AntiAliasing ViewSettings::*m) { return std::string(nameOf(settings.*m)); },
                   [&](glm::vec3 ViewSettings::*m) { return hexColour(settings.*m); }},
        d.field);
}

std::string hexColour(const glm::vec3& colour) {
    constexpr char kDigits[] = "0123456789abcdef";
    std::string text;
    for (int c = 0; c < 3; ++c) {
        const int byte = int(std::lround(std::clamp(colour[c], 0.0f, 1.0f) * 255.0f));
        text += kDigits[byte / 16];
        text += kDigits[byte % 16];
    }
    return text;
}

std::optional<glm::vec3> colourFromHex(std::string_view text) {
    if (text.starts_with('#'))
        text.remove_prefix(1);
    if (text.size() != 6)
        return std::nullopt;
    glm::vec3 colour;
    for (int c = 0; c < 3; ++c) {
        unsigned byte = 0;
        const char* first = text.data() + 2 * c;
        const auto [end, error] = std::from_chars(first, first + 2, byte, 16);
        if (error != std::errc() || end != first + 2)
            return std::nullopt;
        colour[c] = float(byte) / 255.0f;
    }
    return colour;
}

ViewSettings withSessionSettings(ViewSettings current, const ViewSettings& session) {
    for (const ViewSettingDescriptor& d : kDescriptors)
        if (*d.sessionField)
            std::visit([&](auto member) { current.*member = session.*member; }, d.field);
    return current;
}

} // namespace coalesce::model

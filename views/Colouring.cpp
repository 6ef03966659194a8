#include "views/Colouring.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace coalesce::views {
namespace {

// Categorical palette parameters (OKLCH: lightness 0..1, chroma, hue in turns).
constexpr double kGoldenTurn = 0.38196601125010515; // 1 − 1/φ: the golden angle, in turns
constexpr double kHueOffset = 0.07;                 // id 1 starts at a warm red-orange
constexpr double kLightness[3] = {0.74, 0.60, 0.86};
constexpr double kChroma = 0.15; // reduced where the sRGB gamut is narrower
constexpr double kDimGrey = 0.7; // share of grey in a dimmed colour
// Vapour's OKLab lightness: well below the palette's darkest level (0.60), which with the
// palette's chroma keeps every category colour far from it, shown or dimmed, and still
// well above a dark background.
constexpr double kVapourLightness = 0.48;
constexpr double kDimBackground = 0.75;

// OKLab to linear sRGB (Ottosson's published matrices).
glm::dvec3 oklabToLinearSrgb(double lightness, double a, double b) {
    const double l = std::pow(lightness + 0.3963377774 * a + 0.2158037573 * b, 3.0);
    const double m = std::pow(lightness - 0.1055613458 * a - 0.0638541728 * b, 3.0);
    const double s = std::pow(lightness - 0.0894841775 * a - 1.2914855480 * b, 3.0);
    return {4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s,
            -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s,
            -0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s};
}

bool inGamut(const glm::dvec3& linear) {
    constexpr double eps = 1e-9;
    return glm::all(glm::greaterThanEqual(linear, glm::dvec3(-eps))) &&
           glm::all(glm::lessThanEqual(linear, glm::dvec3(1.0 + eps)));
}

float encodeSrgb(double linear) {
    const double c = std::clamp(linear, 0.0, 1.0);
    return static_cast<float>(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

} // namespace

Colouring Colouring::byColumn(std::string name, ColourMap::Kind map) {
    Colouring c;
    c.source = Source::Column;
    c.column = std::move(name);
    c.map = ColourMap(map);
    return c;
}

Colouring Colouring::byQuantity(Source source, ColourMap::Kind map) {
    Colouring c;
    c.source = source;
    c.map = ColourMap(map);
    return c;
}

Colouring Colouring::byClusters(Source source, std::string runTitle, VapourStyle vapour) {
    Colouring c;
    c.source = source;
    c.runTitle = std::move(runTitle);
    c.vapour = vapour;
    return c;
}

std::string Colouring::label() const {
    switch (source) {
    case Source::Type:
        return "type";
    case Source::Column:
        return column;
    case Source::VelocityMagnitude:
        return "|v|";
    case Source::VelocityX:
        return "vx";
    case Source::VelocityY:
        return "vy";
    case Source::VelocityZ:
        return "vz";
    case Source::Cluster:
    case Source::Track: {
        const std::string name = source == Source::Cluster ? "cluster" : "track";
        return runTitle.empty() ? name : name + " (" + runTitle + ")";
    }
    }
    return {};
}

std::vector<Colouring> Colouring::available(const model::ParticleFrame& frame,
                                            const model::ClusterRun* run) {
    std::vector<Colouring> out{byType()};
    if (frame.hasVelocities())
        for (const Source s :
             {Source::VelocityMagnitude, Source::VelocityX, Source::VelocityY, Source::VelocityZ})
            out.push_back(byQuantity(s));
    for (const auto& column : frame.columns)
        out.push_back(byColumn(column.name));
    if (run != nullptr)
        for (const Source s : {Source::Cluster, Source::Track})
            out.push_back(byClusters(s, run->info().title));
    return out;
}

std::vector<float> Colouring::values(const model::ParticleFrame& frame) const {
    std::vector<float> out;
    if (source == Source::Column) {
        if (const model::FloatColumn* c = frame.column(column))
            out = c->values;
        return out;
    }
    if (source == Source::Type || usesClusters() || !frame.hasVelocities())
        return out;
    out.resize(frame.velocities.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const glm::dvec3& v = frame.velocities[i];
        switch (source) {
        case Source::VelocityX:
            out[i] = static_cast<float>(v.x);
            break;
        case Source::VelocityY:
            out[i] = static_cast<float>(v.y);
            break;
        case Source::VelocityZ:
            out[i] = static_cast<float>(v.z);
            break;
        default:
            out[i] = static_cast<float>(glm::length(v));
            break;
        }
    }
    return out;
}

std::optional<ValueRange> Colouring::effectiveRange(const std::vector<float>& values) const {
    if (range)
        return range;
    float low = std::numeric_limits<float>::infinity();
    float high = -low;
    for (const float v : values)
        if (std::isfinite(v)) {
            low = std::min(low, v);
            high = std::max(high, v);
        }
    if (low > high)
        return std::nullopt;
    return ValueRange{low, high};
}

std::optional<std::vector<std::uint32_t>>
Colouring::categories(const model::ParticleFrame& frame, const model::ClusterRun& run) const {
    if (!usesClusters())
        return std::nullopt;
    const auto runFrame = run.frameOfTimestep(frame.timestep);
    if (!runFrame)
        return std::nullopt;
    std::vector<std::uint32_t> out = run.labels().labelsFor(*runFrame, frame.ids);
    if (source == Source::Track) {
        const auto tracks = run.tracks().tracksOfFrame(*runFrame);
        for (std::uint32_t& label : out)
            label = label != 0 && label <= tracks.size() ? tracks[label - 1] + 1 : 0;
    }
    return out;
}

glm::vec3 Colouring::categoryColour(std::uint32_t id) {
    double turns = kHueOffset + kGoldenTurn * static_cast<double>(id);
    turns -= std::floor(turns);
    const double hue = 2.0 * std::numbers::pi * turns;
    const double lightness = kLightness[id % 3];
    const auto atChroma = [&](double chroma) {
        return oklabToLinearSrgb(lightness, chroma * std::cos(hue), chroma * std::sin(hue));
    };
    // The largest chroma up to kChroma that sRGB can show at this lightness and hue: keeps
    // the hue exact instead of clipping channels (which shifts it).
    glm::dvec3 linear = atChroma(kChroma);
    if (!inGamut(linear)) {
        double low = 0.0, high = kChroma;
        for (int i = 0; i < 24; ++i) {
            const double mid = 0.5 * (low + high);
            (inGamut(atChroma(mid)) ? low : high) = mid;
        }
        linear = atChroma(low);
    }
    return {encodeSrgb(linear.r), encodeSrgb(linear.g), encodeSrgb(linear.b)};
}

glm::vec3 Colouring::vapourColour() {
    const glm::dvec3 linear = oklabToLinearSrgb(kVapourLightness, 0.0, 0.0);
    return {encodeSrgb(linear.r), encodeSrgb(linear.g), encodeSrgb(linear.b)};
}

glm::vec3 Colouring::dimmed(const glm::vec3& colour, const glm::vec3& background) {
    const float grey = glm::dot(colour, glm::vec3(0.2126f, 0.7152f, 0.0722f));
    const glm::vec3 faded = glm::mix(colour, glm::vec3(grey), static_cast<float>(kDimGrey));
    return glm::mix(faded, background, static_cast<float>(kDimBackground));
}

} // namespace coalesce::views

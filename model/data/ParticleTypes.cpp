#include "model/data/ParticleTypes.h"

#include "model/data/Error.h"
#include "model/data/ParticleFrame.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace coalesce::model {
namespace {

struct ElementDefaults {
    std::string_view symbol;
    double radius; // van der Waals radius, Å
    glm::vec3 colour;
    double mass; // g/mol
};

// Radii: Bondi van der Waals radii; colours: Jmol CPK scheme; masses: IUPAC.
constexpr std::array<ElementDefaults, 24> kElements{{
    {"H", 1.20, {1.00f, 1.00f, 1.00f}, 1.008},   {"He", 1.40, {0.85f, 1.00f, 1.00f}, 4.0026},
    {"Li", 1.82, {0.80f, 0.50f, 1.00f}, 6.94},   {"C", 1.70, {0.56f, 0.56f, 0.56f}, 12.011},
    {"N", 1.55, {0.19f, 0.31f, 0.97f}, 14.007},  {"O", 1.52, {1.00f, 0.05f, 0.05f}, 15.999},
    {"F", 1.47, {0.56f, 0.88f, 0.31f}, 18.998},  {"Ne", 1.54, {0.70f, 0.89f, 0.96f}, 20.180},
    {"Na", 2.27, {0.67f, 0.36f, 0.95f}, 22.990}, {"Mg", 1.73, {0.54f, 1.00f, 0.00f}, 24.305},
    {"Al", 1.84, {0.75f, 0.65f, 0.65f}, 26.982}, {"Si", 2.10, {0.94f, 0.78f, 0.63f}, 28.085},
    {"P", 1.80, {1.00f, 0.50f, 0.00f}, 30.974},  {"S", 1.80, {1.00f, 1.00f, 0.19f}, 32.06},
    {"Cl", 1.75, {0.12f, 0.94f, 0.12f}, 35.45},  {"Ar", 1.88, {0.50f, 0.82f, 0.89f}, 39.948},
    {"K", 2.75, {0.56f, 0.25f, 0.83f}, 39.098},  {"Ca", 2.31, {0.24f, 1.00f, 0.00f}, 40.078},
    {"Fe", 2.04, {0.88f, 0.40f, 0.20f}, 55.845}, {"Cu", 1.40, {0.78f, 0.50f, 0.20f}, 63.546},
    {"Zn", 1.39, {0.49f, 0.50f, 0.69f}, 65.38},  {"Kr", 2.02, {0.36f, 0.72f, 0.82f}, 83.798},
    {"Xe", 2.16, {0.26f, 0.62f, 0.69f}, 131.29}, {"Au", 1.66, {1.00f, 0.82f, 0.14f}, 196.97},
}};

// Distinct, colour-blind-friendly palette (Okabe–Ito) for numbered types.
constexpr std::array<glm::vec3, 8> kPalette{{
    {0.90f, 0.62f, 0.00f},
    {0.34f, 0.71f, 0.91f},
    {0.00f, 0.62f, 0.45f},
    {0.94f, 0.89f, 0.26f},
    {0.00f, 0.45f, 0.70f},
    {0.84f, 0.37f, 0.00f},
    {0.80f, 0.47f, 0.65f},
    {0.60f, 0.60f, 0.60f},
}};

} // namespace

ParticleType ParticleTypes::defaultsFor(std::string_view name, std::size_t ordinal) {
    const auto element = std::find_if(kElements.begin(), kElements.end(),
                                      [&](const ElementDefaults& e) { return e.symbol == name; });
    if (element != kElements.end())
        return {std::string(name), element->radius, element->colour, element->mass};
    return {std::string(name), 0.5, kPalette[ordinal % kPalette.size()], 1.0};
}

std::optional<std::size_t> ParticleTypes::find(std::string_view name) const {
    for (std::size_t i = 0; i < types_.size(); ++i)
        if (types_[i].name == name)
            return i;
    return std::nullopt;
}

std::size_t ParticleTypes::ensure(std::string_view name) {
    if (const auto index = find(name))
        return *index;
    types_.push_back(defaultsFor(name, types_.size()));
    return types_.size() - 1;
}

std::vector<double> ParticleTypes::massesOf(const ParticleFrame& frame,
                                            const std::string& source) const {
    std::vector<double> masses;
    masses.reserve(frame.typeNames.size());
    for (const std::string& name : frame.typeNames) {
        const std::optional<std::size_t> index = find(name);
        if (!index)
            throw Error("particle type missing from the type table",
                        ErrorContext::inFile(source, "type", name));
        const double mass = types_[*index].mass;
        if (!std::isfinite(mass) || mass <= 0.0)
            throw Error("particle type has no positive mass",
                        ErrorContext::inFile(source, "mass of type " + name, std::to_string(mass)));
        masses.push_back(mass);
    }
    return masses;
}

} // namespace coalesce::model

#include "model/data/ParticleTypes.h"

#include "model/data/Elements.h"
#include "model/data/Error.h"
#include "model/data/ParticleFrame.h"

#include <array>
#include <cmath>

namespace coalesce::model {
namespace {

// A default radius for a type whose element is unknown, in a physical unit: an atom's
// size, so a nm-sized system does not turn into overlapping blobs.
constexpr double kUnknownElementRadiusAngstrom = 1.5;
// In σ (and as written) the size of an LJ particle.
constexpr double kUnknownElementRadius = 0.5;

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

ParticleType ParticleTypes::defaultsFor(std::string_view name, std::size_t ordinal, LengthUnit unit,
                                        std::string_view element) {
    const std::optional<double> angstroms = angstromsPer(unit);
    if (const Element* e = elementOf(element.empty() ? name : element))
        return {std::string(name), e->radiusAngstrom / angstroms.value_or(1.0), e->colour, e->mass};
    const double radius =
        angstroms ? kUnknownElementRadiusAngstrom / *angstroms : kUnknownElementRadius;
    return {std::string(name), radius, kPalette[ordinal % kPalette.size()], 1.0};
}

ParticleType ParticleTypes::builtInDefault(std::size_t index) const {
    return defaultsFor(types_.at(index).name, index, unit_, elements_.at(index));
}

std::optional<std::size_t> ParticleTypes::find(std::string_view name) const {
    for (std::size_t i = 0; i < types_.size(); ++i)
        if (types_[i].name == name)
            return i;
    return std::nullopt;
}

std::size_t ParticleTypes::ensure(std::string_view name, std::string_view element) {
    if (const auto index = find(name))
        return *index;
    types_.push_back(defaultsFor(name, types_.size(), unit_, element));
    elements_.emplace_back(element);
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

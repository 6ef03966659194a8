#pragma once
// The per-type constants of a trajectory (name, display radius, colour, mass), looked
// up by type name. Defaults come from the element table when the name is an element
// symbol, else from a palette with LJ reduced-unit radius 0.5 σ and mass 1.

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace coalesce::model {

struct ParticleFrame;

struct ParticleType {
    std::string name;
    double radius = 0.5; // display radius, length units of the trajectory
    glm::vec3 colour{0.8f};
    double mass = 1.0;

    bool operator==(const ParticleType&) const = default;
};

class ParticleTypes {
public:
    // The default for a name: element data for element symbols ("Ar", "C"), otherwise
    // a palette colour chosen by ordinal so types 1, 2, 3 ... stay distinguishable.
    static ParticleType defaultsFor(std::string_view name, std::size_t ordinal);

    // Index of a type by name, adding it with defaults when new.
    std::size_t ensure(std::string_view name);
    std::optional<std::size_t> find(std::string_view name) const;

    std::size_t size() const { return types_.size(); }
    const ParticleType& operator[](std::size_t index) const { return types_.at(index); }
    void set(std::size_t index, ParticleType type) { types_.at(index) = std::move(type); }
    const std::vector<ParticleType>& all() const { return types_; }
    // The mass of each of `frame`'s types, indexed like frame.typeIndices. Throws Error
    // naming `source` when a type is missing from the table or has no positive finite mass.
    std::vector<double> massesOf(const ParticleFrame& frame, const std::string& source) const;

    bool operator==(const ParticleTypes&) const = default;

private:
    std::vector<ParticleType> types_;
};

} // namespace coalesce::model

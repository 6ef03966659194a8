#pragma once
// The per-type constants of a trajectory (name, display radius, colour, mass), looked
// up by type name, with the length unit the radii are in. Defaults come from the type's
// element (the reader's guess, or the name when it is a symbol), else from a palette.

#include "model/data/LengthUnit.h"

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
    explicit ParticleTypes(LengthUnit unit = LengthUnit::Unknown) : unit_(unit) {}

    // The default for a type: the data of `element`, or of the element the name is the
    // symbol of ("Ar", "C"), its Å radius scaled into `unit`; otherwise a palette colour
    // chosen by ordinal so types 1, 2, 3 ... stay distinguishable, mass 1 and radius
    // 0.5 (σ, or as written) or 1.5 Å in a physical unit. In σ and Unknown, element radii
    // are used as written in Å (what a user of those files has always seen).
    static ParticleType defaultsFor(std::string_view name, std::size_t ordinal,
                                    LengthUnit unit = LengthUnit::Unknown,
                                    std::string_view element = {});

    // Index of a type by name, adding it with defaults when new; `element` is the
    // reader's guess of its element ("" when it has none).
    std::size_t ensure(std::string_view name, std::string_view element = {});
    // The built-in default of the type at `index` (what ensure() gave it).
    ParticleType builtInDefault(std::size_t index) const;
    // The reader's guess of the element of the type at `index`; "" when it made none.
    const std::string& element(std::size_t index) const { return elements_.at(index); }
    LengthUnit lengthUnit() const { return unit_; }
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
    std::vector<std::string> elements_; // per type: the reader's guess, "" none
    LengthUnit unit_;
};

} // namespace coalesce::model

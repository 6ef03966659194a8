#pragma once
// Hand-made frames and type tables for algorithm tests: particles at given positions with
// consecutive IDs, and types with given masses (LJ reduced units, like the rest of the model).

#include "model/data/Box.h"
#include "model/data/ParticleFrame.h"
#include "model/data/ParticleTypes.h"

#include <cstdint>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace coalesce::tests {

// Particles with IDs firstId, firstId + 1, ...; all of type "A" unless `typeIndices` says
// otherwise.
inline model::ParticleFrame frameOfParticles(const model::Box& box,
                                             std::vector<glm::dvec3> positions,
                                             std::int64_t firstId,
                                             std::vector<std::uint32_t> typeIndices = {},
                                             std::vector<std::string> typeNames = {"A"}) {
    model::ParticleFrame frame;
    frame.box = box;
    frame.positions = std::move(positions);
    frame.ids.resize(frame.positions.size());
    std::iota(frame.ids.begin(), frame.ids.end(), firstId);
    frame.typeIndices =
        typeIndices.empty() ? std::vector<std::uint32_t>(frame.size(), 0) : std::move(typeIndices);
    frame.typeNames = std::move(typeNames);
    return frame;
}

inline model::ParticleTypes
typesWithMasses(const std::vector<std::pair<std::string, double>>& masses) {
    model::ParticleTypes types;
    for (const auto& [name, mass] : masses) {
        const std::size_t index = types.ensure(name);
        model::ParticleType type = types[index];
        type.mass = mass;
        types.set(index, type);
    }
    return types;
}

} // namespace coalesce::tests

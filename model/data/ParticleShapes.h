#pragma once
// Per-particle glyph sizes and orientations a file carries as float columns, read in place
// (valid while the frame lives): spheres from "radius" or "diameter", ellipsoids from LAMMPS's
// "shapex shapey shapez" (diameters) with "quatw quati quatj quatk", or OVITO's export names.

#include "model/data/ParticleFrame.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>

namespace coalesce::model {

class ParticleShapes {
public:
    ParticleShapes() = default; // no frame: neither radii nor ellipsoids
    explicit ParticleShapes(const ParticleFrame& frame);

    bool hasRadii() const { return radius_ != nullptr; }
    // The particle's sphere radius; only with hasRadii().
    float radius(std::size_t particle) const { return radius_->values[particle] * radiusFactor_; }

    bool hasEllipsoids() const { return shape_[0] != nullptr; }
    // With hasEllipsoids(): whether the particle is one (all three axes > 0). LAMMPS writes
    // shape 0 0 0 for the point particles of a mixed system; they stay spheres.
    bool isEllipsoid(std::size_t particle) const;
    // Semi-axes along the body x, y, z axes.
    glm::vec3 semiAxes(std::size_t particle) const;
    // Unit quaternion rotating the body axes into the box's frame.
    glm::quat orientation(std::size_t particle) const;

    // Throws Error at the first value that cannot be drawn (a negative or non-finite size,
    // the zero quaternion of an ellipsoid), naming the line `firstRowLine + particle`, as in
    // the text formats where each particle has its row.
    void requireDrawable(const std::string& file, std::uint64_t firstRowLine) const;

private:
    const FloatColumn* radius_ = nullptr;
    float radiusFactor_ = 1.0f; // 0.5 for a diameter column
    std::array<const FloatColumn*, 3> shape_{};
    float shapeFactor_ = 1.0f;                 // 0.5 for LAMMPS's diameters
    std::array<const FloatColumn*, 4> quat_{}; // w, x, y, z
};

} // namespace coalesce::model

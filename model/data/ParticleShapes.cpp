#include "model/data/ParticleShapes.h"

#include "model/data/Error.h"

#include <charconv>
#include <cmath>

namespace coalesce::model {
namespace {

// All named columns, or none: a shape needs its every component.
template <std::size_t N>
std::array<const FloatColumn*, N> allOf(const ParticleFrame& frame,
                                        const std::array<const char*, N>& names) {
    std::array<const FloatColumn*, N> found{};
    for (std::size_t k = 0; k < N; ++k)
        if (!(found[k] = frame.column(names[k])))
            return {};
    return found;
}

} // namespace

ParticleShapes::ParticleShapes(const ParticleFrame& frame) {
    if ((radius_ = frame.column("radius")) == nullptr && (radius_ = frame.column("diameter")))
        radiusFactor_ = 0.5f;
    // LAMMPS (compute property/atom, dump custom): diameters; OVITO's exports: semi-axes.
    shape_ = allOf<3>(frame, {"shapex", "shapey", "shapez"});
    if (shape_[0]) {
        shapeFactor_ = 0.5f;
        quat_ = allOf<4>(frame, {"quatw", "quati", "quatj", "quatk"});
    } else {
        shape_ = allOf<3>(frame, {"AsphericalShapeX", "AsphericalShapeY", "AsphericalShapeZ"});
        quat_ = allOf<4>(frame, {"OrientationW", "OrientationX", "OrientationY", "OrientationZ"});
    }
}

bool ParticleShapes::isEllipsoid(std::size_t particle) const {
    return shape_[0]->values[particle] > 0.0f && shape_[1]->values[particle] > 0.0f &&
           shape_[2]->values[particle] > 0.0f;
}

glm::vec3 ParticleShapes::semiAxes(std::size_t particle) const {
    return shapeFactor_ * glm::vec3(shape_[0]->values[particle], shape_[1]->values[particle],
                                    shape_[2]->values[particle]);
}

glm::quat ParticleShapes::orientation(std::size_t particle) const {
    if (!quat_[0])
        return glm::quat(1.0f, 0.0f, 0.0f, 0.0f); // shapes without orientation: body = box axes
    const glm::quat q(quat_[0]->values[particle], quat_[1]->values[particle],
                      quat_[2]->values[particle], quat_[3]->values[particle]);
    return glm::normalize(q);
}

void ParticleShapes::requireDrawable(const std::string& file, std::uint64_t firstRowLine) const {
    const auto fail = [&](std::size_t particle, const FloatColumn& column,
                          const std::string& message) {
        char value[32];
        const auto written =
            std::to_chars(value, value + sizeof value, column.values[particle]).ptr;
        throw Error(message,
                    ErrorContext::atLine(file, static_cast<std::int64_t>(firstRowLine + particle),
                                         column.name, std::string(value, written)));
    };
    const auto checkSize = [&](std::size_t particle, const FloatColumn& column) {
        const float v = column.values[particle];
        if (!std::isfinite(v) || v < 0.0f)
            fail(particle, column, "is not a size (a finite number >= 0)");
    };
    const std::size_t n = radius_     ? radius_->values.size()
                          : shape_[0] ? shape_[0]->values.size()
                                      : 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (radius_)
            checkSize(i, *radius_);
        if (!shape_[0])
            continue;
        for (const FloatColumn* axis : shape_)
            checkSize(i, *axis);
        if (!quat_[0] || !isEllipsoid(i))
            continue;
        float norm = 0.0f;
        for (const FloatColumn* component : quat_) {
            if (!std::isfinite(component->values[i]))
                fail(i, *component, "is not finite");
            norm += component->values[i] * component->values[i];
        }
        if (!(norm > 1e-12f))
            fail(i, *quat_[0], "the orientation quaternion of this ellipsoid has zero length");
    }
}

} // namespace coalesce::model

#pragma once
// Where a 3D view looks from, as plain data: what the views' orbit camera works with and
// what a session saves and restores (ARCHITECTURE.md §9). Lives in the model so sessions need no
// view code.

#include <glm/glm.hpp>

namespace coalesce::model {

enum class Projection { Perspective, Orthographic };

// Everything a session needs to restore a view exactly. Angles in radians; distance in
// the trajectory's length units. Orthographic views show a height of
// 2 · distance · tan(fovY / 2) at any depth, so switching projection keeps the scale.
struct CameraState {
    glm::dvec3 target{0.0};
    double distance = 10.0; // eye to target
    // Default: an oblique view from above with +x to the right, +y into the screen.
    double yaw = 1.9198621771937625;   // around +z; 0 looks along +x (here 110°)
    double pitch = 0.4363323129985824; // positive looks down, |pitch| ≤ π/2 (here 25°)
    double fovY = 0.6108652381980153;  // 35°
    Projection projection = Projection::Perspective;

    bool operator==(const CameraState&) const = default;
};

} // namespace coalesce::model

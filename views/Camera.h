#pragma once
// Orbit camera of the 3D views: a turntable around a target point with +z up, zoom and
// pan, fit to a set of points, ±x/±y/±z presets, perspective or orthographic. Pure math
// in double precision (no GL, no Qt Gui): unit-testable, cheap to copy, not thread-safe.

#include "model/CameraState.h"

#include <glm/glm.hpp>
#include <optional>
#include <span>

namespace coalesce::views {

using model::CameraState;
using model::Projection;

// The direction the camera looks along, e.g. AlongMinusZ looks down from +z onto xy.
enum class ViewPreset { AlongPlusX, AlongMinusX, AlongPlusY, AlongMinusY, AlongPlusZ, AlongMinusZ };

// A rectangle of viewport pixels, origin at the top left (rows counted downwards, as in
// an image), e.g. one tile of an image too large to render at once.
struct PixelRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;

    bool operator==(const PixelRect&) const = default;
};

class Camera {
public:
    const CameraState& state() const { return state_; }
    void setState(const CameraState& state); // clamps pitch, distance and fovY to valid ranges

    // Viewport in device-independent or device pixels; the caller chooses consistently.
    void setViewport(int width, int height);
    int viewportWidth() const { return width_; }
    int viewportHeight() const { return height_; }
    double aspect() const;

    // World-space bounds of everything drawn; near and far planes enclose them.
    void setSceneBounds(const glm::dvec3& low, const glm::dvec3& high);

    void setProjection(Projection projection) { state_.projection = projection; }
    Projection projection() const { return state_.projection; }

    glm::dvec3 forward() const; // unit, eye → target
    glm::dvec3 right() const;   // unit, screen +x
    glm::dvec3 up() const;      // unit, screen +y
    glm::dvec3 eye() const;

    glm::dmat4 viewMatrix() const; // world → eye space (right-handed, looking down −z)
    // Eye → clip space (OpenGL conventions) of what is rendered: the whole viewport, or
    // the tile set by setTile().
    glm::dmat4 projectionMatrix() const;
    // The off-centre sub-frustum of the whole viewport's projection that maps `tile` (in
    // viewport pixels) onto the full clip square: rendering every tile of a viewport with
    // its matrix into a target of the tile's size and placing the results side by side
    // gives the image of the whole viewport.
    glm::dmat4 tileProjectionMatrix(const PixelRect& tile) const;
    // Renders only `tile` of the viewport (projectionMatrix() becomes its sub-frustum,
    // renderedRect() the tile); nullopt renders the whole viewport. Everything else —
    // pixel scale, project(), pan and zoom — still refers to the whole viewport.
    void setTile(std::optional<PixelRect> tile) { tile_ = tile; }
    // The part of the viewport the render target holds (its size is the GL viewport's).
    PixelRect renderedRect() const;
    double nearPlane() const;
    double farPlane() const;

    // World point → window pixel (x right, y down, origin top-left) and depth in [0, 1].
    glm::dvec3 project(const glm::dvec3& world) const;
    // The view ray through a window pixel (x right, y down, origin top-left, as project()):
    // from the eye (perspective) or the image plane (orthographic), unit direction.
    struct Ray {
        glm::dvec3 origin;
        glm::dvec3 direction;
    };
    Ray rayThrough(double xPixel, double yPixel) const;
    // World length of one pixel at the target's depth (pan and zoom speeds).
    double worldPerPixelAtTarget() const;

    // Turntable: yaw around +z, pitch around the screen's horizontal axis, distance kept.
    void orbit(double yawRadians, double pitchRadians);
    // Moves the target (and eye) so the scene follows the cursor by (dx, dy) pixels.
    void pan(double dxPixels, double dyPixels);
    // Scales the distance by `factor` (< 1 zooms in) keeping the point under
    // (xPixel, yPixel) on the target's depth plane fixed on screen.
    void zoom(double factor, double xPixel, double yPixel);
    // Keeps the orientation and puts all points inside the view with a small margin.
    void fit(std::span<const glm::dvec3> points);
    // Sets the orientation of a preset; target and distance are kept.
    void setPreset(ViewPreset preset);

private:
    glm::dmat4 fullProjectionMatrix() const; // of the whole viewport

    CameraState state_;
    int width_ = 1;
    int height_ = 1;
    glm::dvec3 sceneLow_{-1.0};
    glm::dvec3 sceneHigh_{1.0};
    std::optional<PixelRect> tile_;
};

} // namespace coalesce::views

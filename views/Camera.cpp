#include "views/Camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

namespace coalesce::views {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;
constexpr double kFitMargin = 1.05; // 5 % border around fitted data
// Perspective near plane never closer than this fraction of the far plane: keeps
// 24-bit depth precise when the eye is inside the scene.
constexpr double kMinNearOverFar = 1e-3;
constexpr double kMinDistance = 1e-9;

} // namespace

void Camera::setState(const CameraState& state) {
    state_ = state;
    state_.pitch = std::clamp(state_.pitch, -kHalfPi, kHalfPi);
    state_.distance = std::max(state_.distance, kMinDistance);
    state_.fovY = std::clamp(state_.fovY, 0.01, std::numbers::pi - 0.01);
}

void Camera::setViewport(int width, int height) {
    width_ = std::max(width, 1);
    height_ = std::max(height, 1);
}

double Camera::aspect() const {
    return static_cast<double>(width_) / static_cast<double>(height_);
}

void Camera::setSceneBounds(const glm::dvec3& low, const glm::dvec3& high) {
    sceneLow_ = glm::min(low, high);
    sceneHigh_ = glm::max(low, high);
}

glm::dvec3 Camera::forward() const {
    const double cp = std::cos(state_.pitch);
    return {cp * std::cos(state_.yaw), cp * std::sin(state_.yaw), -std::sin(state_.pitch)};
}

glm::dvec3 Camera::right() const {
    // From the yaw alone, so it stays defined when looking straight along ±z.
    return {std::sin(state_.yaw), -std::cos(state_.yaw), 0.0};
}

glm::dvec3 Camera::up() const {
    return glm::cross(right(), forward());
}

glm::dvec3 Camera::eye() const {
    return state_.target - state_.distance * forward();
}

glm::dmat4 Camera::viewMatrix() const {
    const glm::dvec3 r = right(), u = up(), b = -forward(), e = eye();
    glm::dmat4 view(1.0);
    for (int column = 0; column < 3; ++column) {
        view[column][0] = r[column];
        view[column][1] = u[column];
        view[column][2] = b[column];
    }
    view[3] = glm::dvec4(-glm::dot(r, e), -glm::dot(u, e), -glm::dot(b, e), 1.0);
    return view;
}

double Camera::farPlane() const {
    const glm::dvec3 centre = 0.5 * (sceneLow_ + sceneHigh_);
    const double radius = 0.5 * glm::length(sceneHigh_ - sceneLow_);
    const double depth = glm::dot(centre - eye(), forward());
    // Slack so geometry exactly on the bounding sphere is not clipped by rounding.
    const double slack = 1e-3 * (radius + state_.distance);
    const double far = depth + radius + slack;
    return far > 0.0 ? far : state_.distance + slack;
}

double Camera::nearPlane() const {
    const glm::dvec3 centre = 0.5 * (sceneLow_ + sceneHigh_);
    const double radius = 0.5 * glm::length(sceneHigh_ - sceneLow_);
    const double depth = glm::dot(centre - eye(), forward());
    const double slack = 1e-3 * (radius + state_.distance);
    const double near = depth - radius - slack;
    const double far = farPlane();
    if (state_.projection == Projection::Orthographic)
        return std::min(near, far - slack); // may lie behind the eye: fine without a w divide
    return std::max(near, far * kMinNearOverFar);
}

glm::dmat4 Camera::projectionMatrix() const {
    return tile_ ? tileProjectionMatrix(*tile_) : fullProjectionMatrix();
}

glm::dmat4 Camera::tileProjectionMatrix(const PixelRect& tile) const {
    // The tile's interval of normalised device coordinates, [low, high] per axis (y up),
    // scaled and shifted onto [-1, 1] in clip space (applied before the w divide).
    const double lowX = 2.0 * tile.x / width_ - 1.0;
    const double highX = 2.0 * (tile.x + tile.width) / width_ - 1.0;
    const double highY = 1.0 - 2.0 * tile.y / height_;
    const double lowY = 1.0 - 2.0 * (tile.y + tile.height) / height_;
    glm::dmat4 window(1.0);
    window[0][0] = 2.0 / (highX - lowX);
    window[1][1] = 2.0 / (highY - lowY);
    window[3][0] = -(highX + lowX) / (highX - lowX);
    window[3][1] = -(highY + lowY) / (highY - lowY);
    return window * fullProjectionMatrix();
}

PixelRect Camera::renderedRect() const {
    return tile_.value_or(PixelRect{0, 0, width_, height_});
}

glm::dmat4 Camera::fullProjectionMatrix() const {
    const double near = nearPlane(), far = farPlane();
    if (state_.projection == Projection::Perspective)
        return glm::perspective(state_.fovY, aspect(), near, far);
    const double halfHeight = state_.distance * std::tan(0.5 * state_.fovY);
    const double halfWidth = halfHeight * aspect();
    return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, near, far);
}

glm::dvec3 Camera::project(const glm::dvec3& world) const {
    const glm::dvec4 clip = fullProjectionMatrix() * viewMatrix() * glm::dvec4(world, 1.0);
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x + 1.0) * 0.5 * width_, (1.0 - ndc.y) * 0.5 * height_, (ndc.z + 1.0) * 0.5};
}

Camera::Ray Camera::rayThrough(double xPixel, double yPixel) const {
    const double tanY = std::tan(0.5 * state_.fovY);
    const double x = (2.0 * xPixel / width_ - 1.0) * tanY * aspect();
    const double y = (1.0 - 2.0 * yPixel / height_) * tanY;
    if (state_.projection == Projection::Orthographic)
        return {eye() + state_.distance * (x * right() + y * up()), forward()};
    return {eye(), glm::normalize(forward() + x * right() + y * up())};
}

double Camera::worldPerPixelAtTarget() const {
    return 2.0 * state_.distance * std::tan(0.5 * state_.fovY) / height_;
}

void Camera::orbit(double yawRadians, double pitchRadians) {
    state_.yaw = std::remainder(state_.yaw + yawRadians, 2.0 * std::numbers::pi);
    state_.pitch = std::clamp(state_.pitch + pitchRadians, -kHalfPi, kHalfPi);
}

void Camera::pan(double dxPixels, double dyPixels) {
    const double step = worldPerPixelAtTarget();
    state_.target += (-dxPixels * step) * right() + (dyPixels * step) * up();
}

void Camera::zoom(double factor, double xPixel, double yPixel) {
    if (!(factor > 0.0) || !std::isfinite(factor))
        return;
    const double step = worldPerPixelAtTarget();
    // The point under the cursor on the target's depth plane; both the distance and the
    // cursor's offset from the target scale by `factor`, so it stays under the cursor.
    const glm::dvec3 anchor = state_.target + ((xPixel - 0.5 * width_) * step) * right() +
                              ((0.5 * height_ - yPixel) * step) * up();
    const double newDistance = std::max(state_.distance * factor, kMinDistance);
    const double applied = newDistance / state_.distance;
    state_.target = anchor + (state_.target - anchor) * applied;
    state_.distance = newDistance;
}

void Camera::fit(std::span<const glm::dvec3> points) {
    if (points.empty())
        return;
    glm::dvec3 low(points[0]), high(points[0]);
    for (const auto& p : points) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    state_.target = 0.5 * (low + high);
    if (low == high)
        return; // nothing to frame; keep the distance

    const glm::dvec3 r = right(), u = up(), back = -forward();
    const double tanY = std::tan(0.5 * state_.fovY);
    const double tanX = tanY * aspect();
    double distance = 0.0;
    for (const auto& p : points) {
        const glm::dvec3 q = p - state_.target;
        const double x = std::abs(glm::dot(q, r)) * kFitMargin;
        const double y = std::abs(glm::dot(q, u)) * kFitMargin;
        if (state_.projection == Projection::Perspective) {
            // The eye at `distance` behind the target sees x within (distance - z)·tanX.
            const double z = glm::dot(q, back);
            distance = std::max({distance, z + x / tanX, z + y / tanY});
        } else {
            distance = std::max({distance, x / tanX, y / tanY});
        }
    }
    state_.distance = std::max(distance, kMinDistance);
}

void Camera::setPreset(ViewPreset preset) {
    // Side views keep +z up; the views along ±z keep +y up.
    switch (preset) {
    case ViewPreset::AlongPlusX:
        state_.yaw = 0.0, state_.pitch = 0.0;
        break;
    case ViewPreset::AlongMinusX:
        state_.yaw = std::numbers::pi, state_.pitch = 0.0;
        break;
    case ViewPreset::AlongPlusY:
        state_.yaw = kHalfPi, state_.pitch = 0.0;
        break;
    case ViewPreset::AlongMinusY:
        state_.yaw = -kHalfPi, state_.pitch = 0.0;
        break;
    case ViewPreset::AlongPlusZ:
        state_.yaw = -kHalfPi, state_.pitch = -kHalfPi;
        break;
    case ViewPreset::AlongMinusZ:
        state_.yaw = kHalfPi, state_.pitch = kHalfPi;
        break;
    }
}

} // namespace coalesce::views

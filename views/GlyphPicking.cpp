#include "views/GlyphPicking.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <limits>

namespace coalesce::views {
namespace {

bool drawn(const render::Ellipsoid& e) {
    const glm::quat& q = e.orientation;
    for (const float v : {e.centre.x, e.centre.y, e.centre.z, q.x, q.y, q.z, q.w})
        if (!std::isfinite(v))
            return false;
    for (const float r : {e.radii.x, e.radii.y, e.radii.z})
        if (!(r > 0.0f && std::isfinite(r)))
            return false;
    return true;
}

// The view ray in the glyphs' coordinates (where their float centres are exact), and the
// depth range a hit must lie in.
struct PickRay {
    glm::dvec3 origin, direction, eye, forward;
    double nearPlane, farPlane;

    PickRay(const Camera& camera, const glm::dvec3& offset, double xPixel, double yPixel) {
        const Camera::Ray ray = camera.rayThrough(xPixel, yPixel);
        origin = ray.origin - offset;
        direction = ray.direction;
        eye = camera.eye() - offset;
        forward = camera.forward();
        nearPlane = camera.nearPlane();
        farPlane = camera.farPlane();
    }

    // Whether the point at `distance` along the ray lies between the planes, where the
    // shaders keep a fragment.
    bool shows(double distance) const {
        const double depth = glm::dot(origin + distance * direction - eye, forward);
        return depth >= nearPlane && depth <= farPlane;
    }
};

// Where a ray (origin o, unit direction d, both in the arrow's frame: base at 0, axis z up
// to `length`) first meets the arrow, as arrow.frag: the nearest of its surfaces at t > 0.
std::optional<double> arrowEntry(const glm::dvec3& o, const glm::dvec3& d, double length,
                                 double shaftRadius, double headRadius, double headLength) {
    std::optional<double> nearest;
    const auto consider = [&](double t) {
        if (t > 0.0 && (!nearest || t < *nearest))
            nearest = t;
    };
    // A disc of the plane z = height between radii `inner` and `outer`.
    const auto considerRing = [&](double height, double inner, double outer) {
        if (d.z == 0.0)
            return;
        const double t = (height - o.z) / d.z;
        const glm::dvec2 p = glm::dvec2(o) + t * glm::dvec2(d);
        const double rr = glm::dot(p, p);
        if (rr >= inner * inner && rr <= outer * outer)
            consider(t);
    };
    const double shaftEnd = length - headLength;
    const glm::dvec2 oSide(o), dSide(d);
    const double aSide = glm::dot(dSide, dSide);
    if (aSide > 0.0 && shaftEnd > 0.0) {
        const double closest = -glm::dot(oSide, dSide) / aSide;
        const glm::dvec2 perpendicular = oSide + closest * dSide;
        const double h = shaftRadius * shaftRadius - glm::dot(perpendicular, perpendicular);
        if (h >= 0.0) {
            const double t = closest - std::sqrt(h / aSide);
            const double z = o.z + t * d.z;
            if (z >= 0.0 && z <= shaftEnd)
                consider(t);
        }
    }
    considerRing(0.0, 0.0, shaftRadius);
    if (headLength > 0.0) {
        // Cone with apex at z = length: |side| = k (length − z), k = head radius / length.
        const double k2 = (headRadius / headLength) * (headRadius / headLength);
        const double q = length - o.z;
        const double a = aSide - k2 * d.z * d.z;
        const double b = glm::dot(oSide, dSide) + k2 * q * d.z;
        const double c = glm::dot(oSide, oSide) - k2 * q * q;
        const double disc = b * b - a * c;
        if (disc >= 0.0 && a != 0.0)
            for (const double root : {-std::sqrt(disc), std::sqrt(disc)}) {
                const double t = (-b + root) / a;
                const double z = o.z + t * d.z;
                if (z >= shaftEnd && z <= length)
                    consider(t);
            }
        considerRing(shaftEnd, std::min(shaftRadius, headRadius),
                     std::max(shaftRadius, headRadius));
    } else {
        considerRing(length, 0.0, shaftRadius);
    }
    return nearest;
}

// The glyph nearest along the ray that shows there: `entryOf(glyph)` gives the distance at
// which the ray enters it, if it does.
template <class Glyph, class EntryOf>
std::optional<RayHit> nearestShown(std::span<const Glyph> glyphs, const PickRay& ray,
                                   EntryOf entryOf) {
    std::optional<RayHit> best;
    for (std::size_t i = 0; i < glyphs.size(); ++i) {
        const std::optional<double> entry = entryOf(glyphs[i]);
        if (entry && (!best || *entry < best->distance) && ray.shows(*entry))
            best = RayHit{i, *entry};
    }
    return best;
}

} // namespace

bool isDrawnSphere(const glm::vec4& sphere) {
    return sphere.w > 0.0f && std::isfinite(sphere.w) && std::isfinite(sphere.x) &&
           std::isfinite(sphere.y) && std::isfinite(sphere.z);
}

std::optional<RayHit> firstSphereHit(std::span<const glm::vec4> spheres, const glm::dvec3& offset,
                                     const Camera& camera, double xPixel, double yPixel) {
    const PickRay ray(camera, offset, xPixel, yPixel);
    return nearestShown(spheres, ray, [&ray](const glm::vec4& s) -> std::optional<double> {
        if (!isDrawnSphere(s))
            return std::nullopt;
        // As the shader: the centre's perpendicular offset from the ray, not b² − c.
        const glm::dvec3 toCentre = glm::dvec3(s) - ray.origin;
        const double along = glm::dot(toCentre, ray.direction);
        const glm::dvec3 perpendicular = toCentre - along * ray.direction;
        const double radius = s.w;
        const double h = radius * radius - glm::dot(perpendicular, perpendicular);
        if (h < 0.0)
            return std::nullopt;
        return along - std::sqrt(h);
    });
}

std::optional<RayHit> firstEllipsoidHit(std::span<const render::Ellipsoid> ellipsoids,
                                        const glm::dvec3& offset, const Camera& camera,
                                        double xPixel, double yPixel) {
    const PickRay ray(camera, offset, xPixel, yPixel);
    return nearestShown(
        ellipsoids, ray, [&ray](const render::Ellipsoid& e) -> std::optional<double> {
            if (!drawn(e))
                return std::nullopt;
            const glm::dvec3 radii(e.radii), centre(e.centre);
            // Into the body frame scaled to the unit sphere, where the ray meets |o + t d| = 1.
            const glm::dquat toBody = glm::conjugate(glm::normalize(glm::dquat(e.orientation)));
            const glm::dvec3 o = (toBody * (ray.origin - centre)) / radii;
            const glm::dvec3 d = (toBody * ray.direction) / radii;
            const double dd = glm::dot(d, d);
            const double closest = -glm::dot(o, d) / dd;
            const glm::dvec3 perpendicular = o + closest * d;
            const double h = 1.0 - glm::dot(perpendicular, perpendicular);
            if (h < 0.0)
                return std::nullopt;
            // With the eye inside, the entry lies behind it and, as in the shader, nothing
            // shows.
            return closest - std::sqrt(h / dd);
        });
}

std::optional<RayHit> firstArrowHit(std::span<const render::Arrow> arrows, const glm::dvec3& offset,
                                    const Camera& camera, double xPixel, double yPixel) {
    const PickRay ray(camera, offset, xPixel, yPixel);
    return nearestShown(arrows, ray, [&ray](const render::Arrow& a) -> std::optional<double> {
        const glm::dvec3 base(a.base), axis = glm::dvec3(a.tip) - base;
        const double length = glm::length(axis);
        // As arrow.vert: negative radii count as 0, the head is at most the whole arrow.
        const double shaftRadius = std::max(double(a.shaftRadius), 0.0);
        const double headRadius = std::max(double(a.headRadius), 0.0);
        const double headLength = std::clamp(double(a.headLength), 0.0, length);
        if (!(length > 0.0 && std::isfinite(length) && std::max(shaftRadius, headRadius) > 0.0 &&
              std::isfinite(shaftRadius + headRadius + headLength)))
            return std::nullopt;
        // The arrow's frame: z along the axis, x and y across it.
        const glm::dvec3 z = axis / length;
        const glm::dvec3 helper = std::abs(z.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        const glm::dvec3 x = glm::normalize(glm::cross(helper, z)), y = glm::cross(z, x);
        const glm::dvec3 relative = ray.origin - base;
        const glm::dvec3 o(glm::dot(relative, x), glm::dot(relative, y), glm::dot(relative, z));
        const glm::dvec3 d(glm::dot(ray.direction, x), glm::dot(ray.direction, y),
                           glm::dot(ray.direction, z));
        return arrowEntry(o, d, length, shaftRadius, headRadius, headLength);
    });
}

std::vector<std::size_t> spheresCentredIn(std::span<const glm::vec4> spheres,
                                          const glm::dvec3& offset, const Camera& camera,
                                          const glm::dvec2& low, const glm::dvec2& high) {
    std::vector<std::size_t> inside;
    const glm::dvec3 eye = camera.eye(), forward = camera.forward();
    const double nearPlane = camera.nearPlane(), farPlane = camera.farPlane();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const glm::vec4& s = spheres[i];
        if (!isDrawnSphere(s))
            continue;
        const glm::dvec3 centre = glm::dvec3(s) + offset;
        // Between the planes; behind the eye project() would mirror a centre into the view.
        const double depth = glm::dot(centre - eye, forward);
        if (depth < nearPlane || depth > farPlane)
            continue;
        const glm::dvec3 window = camera.project(centre);
        if (window.x >= low.x && window.x <= high.x && window.y >= low.y && window.y <= high.y)
            inside.push_back(i);
    }
    return inside;
}

} // namespace coalesce::views

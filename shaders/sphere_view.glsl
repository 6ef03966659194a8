// The camera and geometry that the sphere shaders share (sphere.vert, sphere.frag,
// occluderdepth.comp), so that the occluders of culling are computed exactly as the drawn
// spheres are. A library without #version (see ShaderProgram.h).

uniform mat4 projection;   // frustum or box, possibly off-centre (a tile of a larger image)
uniform vec2 viewportSize; // pixels
uniform bool orthographic;

// NDC depth of eye-space z; below −1 in front of the near plane (or behind the eye).
float ndcDepthOf(float z) {
    if (orthographic)
        return projection[2][2] * z + projection[3][2];
    return z < 0.0 ? (projection[2][2] * z + projection[3][2]) / -z : -2.0;
}

// NDC interval [lo, hi] of one screen axis. `a` is the centre's eye-space coordinate on
// that axis, `d` > r its distance in front of the eye, `scale` the projection factor.
// The tangent lines through the eye make angles atan(a/d) ± asin(r/L) with the view
// axis; an angle past 90° means the silhouette is unbounded on that side.
vec2 perspectiveInterval(float a, float d, float r, float scale) {
    float t = sqrt(max(a * a + d * d - r * r, 0.0));
    float denLo = d * t + a * r;
    float denHi = d * t - a * r;
    float lo = denLo > 0.0 ? scale * (a * t - r * d) / denLo : -1e30;
    float hi = denHi > 0.0 ? scale * (a * t + r * d) / denHi : 1e30;
    return vec2(lo, hi);
}

// The tight NDC rectangle [lo, hi] of the silhouette of the eye-space sphere (c, r): tangent
// planes through the eye for perspective, centre ± radius for orthographic. False when
// nothing of it can be seen (no radius, behind the eye, or the eye inside it).
bool silhouetteRectangle(vec3 c, float r, out vec2 lo, out vec2 hi) {
    lo = vec2(-1.0);
    hi = vec2(1.0);
    if (!(r > 0.0))
        return false;
    if (orthographic) {
        vec2 scale = vec2(projection[0][0], projection[1][1]);
        vec2 shift = vec2(projection[3][0], projection[3][1]);
        lo = (c.xy - r) * scale + shift;
        hi = (c.xy + r) * scale + shift;
        return true;
    }
    float d = -c.z;
    if (d <= -r || dot(c, c) <= r * r)
        return false;
    if (d <= r)
        return true; // reaches behind the eye plane: the silhouette is unbounded on screen
    vec2 x = perspectiveInterval(c.x, d, r, projection[0][0]);
    vec2 y = perspectiveInterval(c.y, d, r, projection[1][1]);
    // An off-centre frustum (one tile of a larger image) shifts NDC by −[2].xy.
    vec2 shift = -vec2(projection[2][0], projection[2][1]);
    lo = vec2(x.x, y.x) + shift;
    hi = vec2(x.y, y.y) + shift;
    return true;
}

// The rectangle a sphere's sprite covers: its silhouette's, a quarter pixel wider to absorb
// float rounding (sprites cover the pixels or samples whose centres lie inside them), cut
// to the viewport.
void spriteRectangle(inout vec2 lo, inout vec2 hi) {
    vec2 pixel = 2.0 / viewportSize;
    lo = max(lo - 0.25 * pixel, vec2(-1.0));
    hi = min(hi + 0.25 * pixel, vec2(1.0));
}

// Spheres whose silhouette is less than a pixel wide and high are splats: a 1-pixel sprite
// drawn whole, whatever its rays hit, so that sub-pixel particles neither vanish between
// pixel centres nor flicker as the camera moves. Without multisampling that is one pixel;
// with it, the samples of up to four pixels that the sprite's square covers.
bool isSplat(vec2 silhouetteLo, vec2 silhouetteHi) {
    return all(lessThan((silhouetteHi - silhouetteLo) * 0.5 * viewportSize, vec2(1.0)));
}

// The eye-space view ray through a window position in pixels (gl_FragCoord.xy convention:
// pixel centres at half-integers); `direction` has unit length.
void viewRay(vec2 windowPosition, out vec3 origin, out vec3 direction) {
    vec2 ndc = windowPosition / viewportSize * 2.0 - 1.0;
    if (orthographic) {
        origin = vec3((ndc - vec2(projection[3][0], projection[3][1])) /
                          vec2(projection[0][0], projection[1][1]),
                      0.0);
        direction = vec3(0.0, 0.0, -1.0);
    } else {
        origin = vec3(0.0);
        vec2 shift = vec2(projection[2][0], projection[2][1]); // 0 for a centred frustum
        direction = normalize(vec3((ndc + shift) / vec2(projection[0][0], projection[1][1]), -1.0));
    }
}

// A view ray against a sphere. The centre's distance from the ray comes from the
// perpendicular offset, not b² − c: the latter cancels catastrophically in float for small
// spheres far from the eye.
struct RayAndSphere {
    float along;        // the centre's coordinate along the ray
    vec3 perpendicular; // centre minus its projection onto the ray
    float inside;       // radius minus the centre's distance from the ray: > 0 on a hit
};

RayAndSphere traceSphere(vec3 origin, vec3 direction, vec3 centre, float radius) {
    RayAndSphere trace;
    vec3 toCentre = centre - origin;
    trace.along = dot(toCentre, direction);
    trace.perpendicular = toCentre - trace.along * direction;
    trace.inside = radius - length(trace.perpendicular);
    return trace;
}

// Where the ray enters the sphere (its nearest point to the ray where it misses).
vec3 frontHit(RayAndSphere trace, vec3 origin, vec3 direction, float radius) {
    float h = max(radius * radius - dot(trace.perpendicular, trace.perpendicular), 0.0);
    return origin + (trace.along - sqrt(h)) * direction;
}

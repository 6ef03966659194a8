// Vertex stage of the instanced-quad glyphs (ellipsoids, arrows, tube segments): each glyph
// is one instance of a 4-vertex triangle strip that covers the glyph's screen-space bound
// at the glyph's front depth. A library without #version (see ShaderProgram.h).

uniform mat4 modelView;
uniform mat4 projection;
uniform vec2 viewportSize; // pixels
uniform bool orthographic;

struct ScreenBound {
    vec2 lo, hi;      // NDC
    float frontDepth; // NDC depth of the glyph's nearest point (or a nearer one)
    bool unbounded;   // reaches in front of the near plane: lo, hi are the whole viewport
};

// NDC depth of eye-space z; below -1 in front of the near plane (or behind the eye).
float ndcDepth(float z) {
    if (orthographic)
        return projection[2][2] * z + projection[3][2];
    return z < 0.0 ? (projection[2][2] * z + projection[3][2]) / -z : -2.0;
}

// Two unit vectors completing the unit vector n to an orthonormal basis (Duff et al. 2017).
void completeBasis(vec3 n, out vec3 b1, out vec3 b2) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    b1 = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
    b2 = vec3(b, s + n.y * n.y * a, -n.y);
}

// The screen bound of the eye-space box centre ± half0 ± half1 ± half2 (any three vectors):
// the bounding rectangle of its 8 projected corners.
ScreenBound boundOfBox(vec3 centre, vec3 half0, vec3 half1, vec3 half2) {
    ScreenBound bound;
    float front = centre.z + abs(half0.z) + abs(half1.z) + abs(half2.z);
    bound.frontDepth = ndcDepth(front);
    bound.unbounded = bound.frontDepth < -1.0;
    if (bound.unbounded) {
        // Corners behind the eye would project through infinity: take the whole view.
        bound.lo = vec2(-1.0);
        bound.hi = vec2(1.0);
        bound.frontDepth = -1.0;
        return bound;
    }
    bound.lo = vec2(1e30);
    bound.hi = vec2(-1e30);
    for (int i = 0; i < 8; ++i) {
        vec3 corner = centre + ((i & 1) != 0 ? half0 : -half0) + ((i & 2) != 0 ? half1 : -half1) +
                      ((i & 4) != 0 ? half2 : -half2);
        vec4 clip = projection * vec4(corner, 1.0);
        vec2 ndc = clip.xy / clip.w;
        bound.lo = min(bound.lo, ndc);
        bound.hi = max(bound.hi, ndc);
    }
    return bound;
}

// This vertex of the instance's quad over `bound`, grown by a quarter pixel against float
// rounding and clipped to the viewport; outside the clip volume when nothing is visible.
void emitQuad(ScreenBound bound) {
    vec2 pixel = 2.0 / viewportSize;
    vec2 lo = max(bound.lo - 0.25 * pixel, vec2(-1.0));
    vec2 hi = min(bound.hi + 0.25 * pixel, vec2(1.0));
    if (any(greaterThan(lo, hi))) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
        return;
    }
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    gl_Position = vec4(mix(lo, hi, corner), clamp(bound.frontDepth, -1.0, 1.0), 1.0);
}

// For glyphs that cannot be drawn (zero size, degenerate input).
void emitNothing() {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
}

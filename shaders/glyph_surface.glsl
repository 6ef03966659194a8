// Fragment stage of the instanced-quad glyphs: casts this pixel's view ray (and, with a
// multisampled target, one ray per sample for an exact coverage mask, as sphere.frag's
// analytic mask but without assuming a straight silhouette: arrow rims and tube joints
// have corners), writes the hit's true depth and shades it with lighting.glsl. Each glyph
// shader defines castGlyphRay(); this library holds main(). A library without #version,
// included after lighting.glsl (see ShaderProgram.h).

// Hits are never nearer than the glyph's front depth, which the vertex stage gave as the
// rasterised depth: early depth tests stay valid where the driver uses them.
layout(depth_greater) out float gl_FragDepth;

uniform mat4 projection; // symmetric frustum or box: only the diagonal terms and z row
uniform vec2 viewportSize;
uniform bool orthographic;
uniform int sampleCount;        // of the framebuffer; ≤ 1 without multisampling
uniform vec2 sampleOffsets[16]; // sample positions relative to the pixel centre, pixels

out vec4 fragColour;

struct GlyphHit {
    float t;     // distance along the unit ray direction; negative: the ray misses
    vec3 normal; // unit, eye space, outward
    vec4 colour; // rgb, gloss
};

const GlyphHit kMiss = GlyphHit(-1.0, vec3(0.0), vec4(0.0));

// The nearest hit at t > 0 of the ray origin + t direction (eye space, |direction| = 1).
GlyphHit castGlyphRay(vec3 origin, vec3 direction);

// The eye-space view ray through a window position (pixels).
void viewRay(vec2 window, out vec3 origin, out vec3 direction) {
    vec2 ndc = window / viewportSize * 2.0 - 1.0;
    vec2 scale = vec2(projection[0][0], projection[1][1]);
    if (orthographic) {
        origin = vec3((ndc - vec2(projection[3][0], projection[3][1])) / scale, 0.0);
        direction = vec3(0.0, 0.0, -1.0);
    } else {
        // An off-centre frustum (a tile of a larger image) shifts NDC by −[2].xy.
        vec2 shift = vec2(projection[2][0], projection[2][1]);
        origin = vec3(0.0);
        direction = normalize(vec3((ndc + shift) / scale, -1.0));
    }
}

void main() {
    vec3 origin, direction;
    viewRay(gl_FragCoord.xy, origin, direction);
    GlyphHit hit = castGlyphRay(origin, direction);
    if (sampleCount > 1) {
        int mask = 0;
        for (int i = 0; i < sampleCount; ++i) {
            vec3 sampleOrigin, sampleDirection;
            viewRay(gl_FragCoord.xy + sampleOffsets[i], sampleOrigin, sampleDirection);
            GlyphHit sampleHit = castGlyphRay(sampleOrigin, sampleDirection);
            if (sampleHit.t < 0.0)
                continue;
            mask |= 1 << i;
            if (hit.t < 0.0) {
                // The pixel centre misses: depth and shading of a covered sample instead.
                hit = sampleHit;
                origin = sampleOrigin;
                direction = sampleDirection;
            }
        }
        if (mask == 0)
            discard;
        gl_SampleMask[0] = mask;
    } else if (hit.t < 0.0) {
        discard;
    }
    vec3 position = origin + hit.t * direction;
    float depth = orthographic
                      ? projection[2][2] * position.z + projection[3][2]
                      : (projection[2][2] * position.z + projection[3][2]) / -position.z;
    if (depth < -1.0 || depth > 1.0)
        discard; // in front of the near plane or beyond the far plane
    gl_FragDepth = 0.5 * depth + 0.5;
#if defined(UNLIT_COVERAGE)
    fragColour = vec4(hit.colour.rgb, 1.0);
#else
    vec3 shaded = shadeSurface(hit.colour.rgb, hit.colour.a, hit.normal, -direction,
                               ambientVisibility(position, hit.normal));
    fragColour = vec4(depthCued(shaded, -position.z), 1.0);
#endif
}

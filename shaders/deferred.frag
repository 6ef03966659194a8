#version 450 core
// Lighting pass of deferred shading (views/render/DeferredShading.h), one fragment per pixel
// over a full-screen triangle (upscale.vert). Reconstructs the eye-space position from the
// G-buffer's depth, estimates the surface normal from the depths of the 5 × 5 pixels around,
// blends it with the glyph normal by the glyph's confidence, shades as sphere.frag does
// (lighting.glsl) and writes the depth, so that what is drawn later composes with the
// spheres.

layout(binding = 2) uniform sampler2D gColour; // rgb colour, a gloss
layout(binding = 3) uniform sampler2D gNormal; // xyz glyph normal (eye space), w confidence
layout(binding = 4) uniform sampler2D gDepth;  // window depth; 1 where no sphere was hit

uniform mat4 inverseProjection; // of the projection the spheres were drawn with
uniform ivec2 gBufferShift;     // G-buffer pixel = window pixel + this (its border)
uniform ivec2 drawnSize;        // the G-buffer's pixels in use (its lower-left corner)
uniform bool orthographic;

layout(location = 0) out vec4 fragColour;

// Beyond this depth change per unit of lateral step a neighbour lies on another surface (a
// silhouette): 83° from the view axis.
const float kMaxSlope = 8.0;
// Steps to either side whose slopes differ by more than this lie on two surfaces.
const float kCrease = 2.0;

// The eye-space position at a pixel of the G-buffer and a window depth.
vec3 eyePosition(ivec2 pixel, float depth) {
    vec4 ndc = vec4((vec2(pixel) + 0.5) / vec2(drawnSize) * 2.0 - 1.0, 2.0 * depth - 1.0, 1.0);
    vec4 eye = inverseProjection * ndc;
    return eye.xyz / eye.w;
}

// The front of the particles at the 3 × 3 pixels around this one ([y + 1][x + 1]): at each,
// the nearest depth of the 3 × 3 pixels around it. Sub-pixel spheres leave gaps through
// which deeper ones show; those are not the surface the particles form, and their depth
// jumps make the estimated normal nearly as noisy as the glyphs' own (on a random dense
// slab of spheres 0.7 pixels across, Lambert shading stepped from pixel to pixel by 7 % of
// what it steps with glyph normals when estimated from the front, by half from the depths).
vec3 front[3][3];
bool frontHit[3][3]; // false where none of the 3 × 3 pixels hit a sphere

void findFront(ivec2 pixel) {
    float depths[5][5]; // 1 where no sphere was hit, also outside the pixels in use
    for (int y = -2; y <= 2; ++y)
        for (int x = -2; x <= 2; ++x) {
            ivec2 at = pixel + ivec2(x, y);
            bool inside = all(greaterThanEqual(at, ivec2(0))) && all(lessThan(at, drawnSize));
            depths[y + 2][x + 2] = inside ? texelFetch(gDepth, at, 0).r : 1.0;
        }
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            float nearest = 1.0;
            for (int v = 0; v < 3; ++v)
                for (int u = 0; u < 3; ++u)
                    nearest = min(nearest, depths[y + v][x + u]);
            front[y][x] = eyePosition(pixel + ivec2(x - 1, y - 1), nearest);
            frontHit[y][x] = nearest < 1.0;
        }
}

// The front's tangent along x or y at this pixel, summed over the three lines across: on
// each, the central difference where the steps to either side agree in slope; where they do
// not (a silhouette, a crease), the step whose depth changes less, so that the edge does not
// bend the normal of the surface beside it. (Always taking the smaller step would flatten
// every tilted surface: of two noisy steps the smaller is mostly the flatter.) Steps onto
// another surface do not count. False where no line has one.
bool tangentAlong(bool alongY, out vec3 tangent) {
    tangent = vec3(0.0);
    bool found = false;
    for (int line = 0; line < 3; ++line) {
        vec3 p[3];
        bool hit[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = alongY ? front[k][line] : front[line][k];
            hit[k] = alongY ? frontHit[k][line] : frontHit[line][k];
        }
        vec3 before = p[1] - p[0], after = p[2] - p[1];
        bool useBefore = hit[0] && hit[1] && abs(before.z) <= kMaxSlope * length(before.xy);
        bool useAfter = hit[1] && hit[2] && abs(after.z) <= kMaxSlope * length(after.xy);
        if (useBefore && useAfter && abs(after.z - before.z) <= kCrease * length(after.xy)) {
            tangent += before + after; // one surface: the central difference, unbiased
        } else if (useBefore || useAfter) {
            if (useBefore && useAfter)
                useBefore = abs(before.z) <= abs(after.z);
            tangent += 2.0 * (useBefore ? before : after);
        } else {
            continue;
        }
        found = true;
    }
    return found;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy) + gBufferShift;
    float depth = texelFetch(gDepth, pixel, 0).r;
    if (depth == 1.0)
        discard; // background: the framebuffer keeps what it has
    vec3 position = eyePosition(pixel, depth);
    vec4 glyph = texelFetch(gNormal, pixel, 0);
    vec3 normal = glyph.xyz;
    vec3 toEye = orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-position);
    // Confidence 1 keeps the glyph normal exactly: no estimate to blend in.
    if (glyph.w < 1.0) {
        findFront(pixel);
        vec3 alongX, alongY;
        if (tangentAlong(false, alongX) && tangentAlong(true, alongY)) {
            vec3 estimated = normalize(cross(alongX, alongY));
            if (dot(estimated, toEye) < 0.0)
                estimated = -estimated;
            normal = mix(estimated, normal, glyph.w);
        }
    }
    normal = normalize(normal);
    vec4 colour = texelFetch(gColour, pixel, 0);
    vec3 shaded = shadeSurface(colour.rgb, colour.a, normal, toEye,
                               ambientVisibility(position, normal));
    fragColour = vec4(depthCued(shaded, -position.z), 1.0);
    gl_FragDepth = depth;
}

#version 450 core
// Sphere impostor: one vertex per sphere. Computes the tight screen-space bounding
// rectangle of the sphere's silhouette (tangent planes through the eye for perspective,
// centre ± radius for orthographic), clamped to the viewport, and emits it either as a
// point sprite (gl_PointSize) or, in quad mode, as one instanced 4-vertex strip.
//
// With hzbTest on, spheres that the max-depth pyramid of occlusion culling proves hidden
// are culled here, before they cost a fragment.

layout(location = 0) in vec4 centreRadius; // xyz relative to the data offset, w radius
layout(location = 1) in vec4 colour;       // RGBA8, normalised: rgb colour, a gloss

uniform mat4 modelView; // projection, viewportSize, orthographic: sphere_view.glsl
uniform bool quads;
uniform float maxPointSize;
uniform float radiusScale; // > 1 for a subsample that keeps the density (level of detail)
uniform bool hzbTest;
layout(binding = 0) uniform sampler2D hzb; // see views/render/DepthPyramid.h

out flat vec3 sphereCentre; // eye space
out flat float sphereRadius;
out flat vec3 sphereColour;
out flat float sphereGloss; // scales the specular highlight
out flat int sphereSplat;   // 1: one whole fragment (sphere_view.glsl's isSplat)

const vec4 kCulled = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume

// True when the pyramid proves the sphere hidden: its nearest window depth lies behind the
// farthest occluder depth over its screen rectangle [lo, hi] (NDC). The level is the finest
// whose texels are at least half as large as the rectangle, so 3 × 3 texels cover it: one
// level finer than 2 × 2 would need, which culls far more behind a rough front.
bool hiddenByPyramid(vec2 lo, vec2 hi, float nearestDepth) {
    vec2 pixelLo = (0.5 * lo + 0.5) * viewportSize;
    vec2 pixelHi = (0.5 * hi + 0.5) * viewportSize;
    vec2 extent = pixelHi - pixelLo;
    int top = textureQueryLevels(hzb) - 1;
    int level = clamp(int(ceil(log2(max(max(extent.x, extent.y), 1.0)))) - 1, 0, top);
    // Not textureSize(hzb, level): with levels that differ between the vertices shaded
    // together, llvmpipe (Mesa 22.3) returns wrong sizes, and culls spheres that show.
    ivec2 last = max(textureSize(hzb, 0) >> level, ivec2(1)) - 1;
    ivec2 a = clamp(ivec2(floor(pixelLo)) >> level, ivec2(0), last);
    ivec2 b = clamp(ivec2(floor(pixelHi)) >> level, ivec2(0), last);
    for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x)
            if (!(nearestDepth > texelFetch(hzb, ivec2(x, y), level).r))
                return false;
    return true;
}

void main() {
    vec3 c = (modelView * vec4(centreRadius.xyz, 1.0)).xyz;
    float r = centreRadius.w * radiusScale;
    sphereCentre = c;
    sphereRadius = r;
    sphereColour = colour.rgb;
    sphereGloss = colour.a;

    vec2 lo, hi;
    if (!silhouetteRectangle(c, r, lo, hi)) {
        gl_Position = kCulled;
        gl_PointSize = 1.0;
        return;
    }
    // The sphere's nearest depth, as the rasterised depth: the fragment shader only
    // writes depths behind it (conservative depth), at most up to the near plane.
    float frontDepth = clamp(ndcDepthOf(c.z + r), -1.0, 1.0);

    bool splat = isSplat(lo, hi);
    sphereSplat = splat ? 1 : 0;
    spriteRectangle(lo, hi);
    vec2 pixel = 2.0 / viewportSize;
    if (any(greaterThan(lo, hi)) ||
        (hzbTest && hiddenByPyramid(lo, hi, 0.5 * frontDepth + 0.5))) {
        gl_Position = kCulled;
        gl_PointSize = 1.0;
        return;
    }
    if (splat) {
        // One pixel around the sprite's centre, as a point or a pixel-sized quad.
        vec2 centre = 0.5 * (lo + hi);
        vec2 corner = quads ? vec2(gl_VertexID & 1, gl_VertexID >> 1) - 0.5 : vec2(0.0);
        gl_Position = vec4(centre + corner * pixel, frontDepth, 1.0);
        gl_PointSize = 1.0;
    } else if (quads) {
        vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
        gl_Position = vec4(mix(lo, hi, corner), frontDepth, 1.0);
        gl_PointSize = 1.0;
    } else {
        // Centred on the visible part, so the sprite's centre is always inside the
        // viewport and the point is never clipped away at the border.
        vec2 sizePixels = (hi - lo) / pixel;
        gl_Position = vec4(0.5 * (lo + hi), frontDepth, 1.0);
        gl_PointSize = min(max(sizePixels.x, sizePixels.y), maxPointSize);
    }
}

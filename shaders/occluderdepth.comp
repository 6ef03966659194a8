#version 450 core
// The occluders of two-stage occlusion culling (views/render/SphereRenderer.h): the spheres
// of the cells seen in the previous frame, written into level 0 of the max-depth pyramid (a
// texel per pixel). A sphere claims a pixel where the rays through all of its samples hit
// it (sphere.frag then covers them all), with the depth sphere.frag writes there: that of
// its centre ray, which hits too, as the samples surround the centre and the silhouette is
// convex. The pixel keeps the nearest claim, which no drawn sample lies behind. Spheres
// that cover only some samples claim nothing: another one, behind, covers them all. A splat
// (less than a pixel across, sphere_view.glsl) claims the one pixel it is drawn whole in
// without multisampling.
//
// A compute shader rather than depth-only impostors: on llvmpipe rasterising fragments that
// write gl_FragDepth was the culling's largest cost (ARCHITECTURE.md §4, bench/README.md).

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Spheres {
    vec4 centreRadius[]; // as the sphere vertices: relative to the data offset, w radius
};
layout(std430, binding = 1) readonly buffer Cells {
    uvec4 cells[]; // first sphere, count, invocation of the first, unused; by invocation
};
uniform uint cellCount;
uniform uint sphereCount; // invocations that have a sphere
// Window depth in [0, 1] as float bits (their order as unsigned integers is the same).
layout(r32ui, binding = 0) coherent uniform uimage2D occluderDepth;

uniform mat4 modelView; // projection, viewportSize, orthographic: sphere_view.glsl
uniform float radiusScale;
uniform int sampleCount;        // of the target drawn into; ≤ 1 without multisampling
uniform vec2 sampleOffsets[16]; // sample positions relative to the pixel centre, pixels

// Pixels per axis one sphere claims at most, a square around its centre: any subset of its
// claims is still valid, and it keeps spheres close to the eye cheap.
const int kMaxSide = 64;
// Float rounding may differ between this shader and sphere.frag: claims keep clear of it.
const float kInsideMargin = 1e-4; // of the radius
const float kDepthMargin = 1e-6;
const float kSnapMargin = 1.0 / 64.0; // of a pixel: coarser than any rasteriser's sub-pixel grid

// The window depth where the ray through window position p enters the sphere, or −1 when
// it misses (by the margin) or meets it beyond the far plane.
float depthAt(vec2 p, vec3 c, float r) {
    vec3 origin, direction;
    viewRay(p, origin, direction);
    RayAndSphere trace = traceSphere(origin, direction, c, r);
    if (!(trace.inside > kInsideMargin * r))
        return -1.0;
    float depth = ndcDepthOf(frontHit(trace, origin, direction, r).z);
    return depth <= 1.0 ? 0.5 * depth + 0.5 + kDepthMargin : -1.0;
}

// What the sphere may claim of pixel (x, y), or −1.
float claimOf(ivec2 pixel, vec3 c, float r) {
    vec2 centre = vec2(pixel) + 0.5;
    for (int i = 0; i < sampleCount && sampleCount > 1; ++i) {
        vec3 origin, direction;
        viewRay(centre + sampleOffsets[i], origin, direction);
        if (!(traceSphere(origin, direction, c, r).inside > kInsideMargin * r))
            return -1.0;
    }
    return depthAt(centre, c, r);
}

// A splat's pixel: the one its 1-pixel sprite covers, which is in doubt (rasterisers snap
// positions to a sub-pixel grid) when the sprite's centre lies close to a pixel edge: then
// it claims none. The depth is sphere.frag's there, the nearest point of its centre ray.
void claimSplat(vec2 lo, vec2 hi, vec3 c, float r) {
    // Multisampled, the 1-pixel sprite covers the samples of up to four pixels in part.
    if (sampleCount > 1)
        return;
    spriteRectangle(lo, hi);
    vec2 centre = (0.25 * (lo + hi) + 0.5) * viewportSize; // window pixels
    vec2 offset = fract(centre);
    if (any(lessThan(offset, vec2(kSnapMargin))) || any(greaterThan(offset, vec2(1.0 - kSnapMargin))))
        return;
    ivec2 pixel = ivec2(floor(centre));
    if (any(greaterThanEqual(pixel, imageSize(occluderDepth))) || any(lessThan(pixel, ivec2(0))))
        return;
    vec3 origin, direction;
    viewRay(vec2(pixel) + 0.5, origin, direction);
    float depth = ndcDepthOf(frontHit(traceSphere(origin, direction, c, r), origin, direction, r).z);
    if (depth >= -1.0 && depth <= 1.0)
        imageAtomicMin(occluderDepth, pixel, floatBitsToUint(0.5 * depth + 0.5 + kDepthMargin));
}

void claimPixels(vec4 sphere) {
    vec3 c = (modelView * vec4(sphere.xyz, 1.0)).xyz;
    float r = sphere.w * radiusScale;
    vec2 lo, hi;
    // A sphere reaching in front of the near plane is cut open there (nothing of it is
    // drawn nearer): it claims nothing.
    if (!silhouetteRectangle(c, r, lo, hi) || !(ndcDepthOf(c.z + r) >= -1.0))
        return;
    if (isSplat(lo, hi)) {
        claimSplat(lo, hi, c, r);
        return;
    }
    vec2 pixelLo = (0.5 * lo + 0.5) * viewportSize;
    vec2 pixelHi = (0.5 * hi + 0.5) * viewportSize;
    ivec2 centre = ivec2(floor(0.5 * (pixelLo + pixelHi)));
    ivec2 first = max(max(ivec2(floor(pixelLo)), centre - kMaxSide / 2), ivec2(0));
    ivec2 last = min(min(ivec2(floor(pixelHi)), centre + kMaxSide / 2 - 1),
                     imageSize(occluderDepth) - 1);
    for (int y = first.y; y <= last.y; ++y)
        for (int x = first.x; x <= last.x; ++x) {
            uint claim = floatBitsToUint(claimOf(ivec2(x, y), c, r));
            // A plain load first spares most atomics: spheres overlap many times over.
            if (claim < 0x80000000u && claim < imageLoad(occluderDepth, ivec2(x, y)).r)
                imageAtomicMin(occluderDepth, ivec2(x, y), claim);
        }
}

void main() {
    uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; // rows of groups
    uint invocation = group * gl_WorkGroupSize.x + gl_LocalInvocationID.x;
    if (invocation >= sphereCount)
        return;
    // The last cell whose first invocation is not past this one.
    uint low = 0, high = cellCount - 1;
    while (low < high) {
        uint middle = (low + high + 1) / 2;
        if (cells[middle].z <= invocation)
            low = middle;
        else
            high = middle - 1;
    }
    claimPixels(centreRadius[cells[low].x + invocation - cells[low].z]);
}

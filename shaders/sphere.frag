#version 450 core
// Sphere impostor: intersects this pixel's view ray with the sphere, discards misses,
// writes the hit's true depth and shades it (shadeSurface of lighting.glsl).
// With a multisampled target the silhouette is anti-aliased by an analytic sample mask.

// With UNLIT_COVERAGE it writes the sphere's colour unlit (coverage masks,
// views/render/SelectionHalo.h).

// Hits are never nearer than the sphere's front depth, which the vertex shader gave as
// the rasterised depth: early depth tests stay valid where the driver uses them.
layout(depth_greater) out float gl_FragDepth;

in flat vec3 sphereCentre;
in flat float sphereRadius;
in flat vec3 sphereColour;
in flat float sphereGloss; // 1 full highlight; less for dimmed spheres, which must not glint

// projection, viewportSize, orthographic: sphere_view.glsl
uniform int sampleCount;         // of the framebuffer; ≤ 1 without multisampling
uniform vec2 sampleOffsets[16];  // sample positions relative to the pixel centre, pixels

out vec4 fragColour;


void main() {
    vec3 origin, direction;
    viewRay(gl_FragCoord.xy, origin, direction);
    RayAndSphere trace = traceSphere(origin, direction, sphereCentre, sphereRadius);

    if (sampleCount > 1) {
        // A ray per sample: an exact mask, which occlusion culling's occluders rely on
        // (occluderdepth.comp).
        int mask = 0;
        for (int i = 0; i < sampleCount; ++i) {
            vec3 sampleOrigin, sampleDirection;
            viewRay(gl_FragCoord.xy + sampleOffsets[i], sampleOrigin, sampleDirection);
            if (traceSphere(sampleOrigin, sampleDirection, sphereCentre, sphereRadius).inside > 0.0)
                mask |= 1 << i;
        }
        if (mask == 0)
            discard;
        gl_SampleMask[0] = mask;
    } else if (trace.inside < 0.0) {
        discard;
    }
    vec3 hit = frontHit(trace, origin, direction, sphereRadius);
    float depth = ndcDepthOf(hit.z);
    if (depth < -1.0 || depth > 1.0)
        discard; // in front of the near plane or beyond the far plane
    gl_FragDepth = 0.5 * depth + 0.5;
#if defined(UNLIT_COVERAGE)
    fragColour = vec4(sphereColour, 1.0);
#else
    vec3 n = (hit - sphereCentre) / sphereRadius;
    vec3 shaded = shadeSurface(sphereColour, sphereGloss, n, -direction, ambientVisibility(hit, n));
    fragColour = vec4(depthCued(shaded, -hit.z), 1.0);
#endif
}

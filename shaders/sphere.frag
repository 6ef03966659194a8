#version 450 core
// Sphere impostor: intersects this pixel's view ray with the sphere, discards misses,
// writes the hit's true depth and shades it (shadeSurface of lighting.glsl).
// With a multisampled target the silhouette is anti-aliased by an analytic sample mask.

// With UNLIT_COVERAGE it writes the sphere's colour unlit (coverage masks,
// views/render/SelectionHalo.h). With GBUFFER it writes the G-buffer of deferred shading
// (views/render/DeferredShading.h): colour and gloss, and the glyph normal with the
// confidence its size on screen earns it; the lighting pass shades.

// Hits are never nearer than the sphere's front depth, which the vertex shader gave as
// the rasterised depth: early depth tests stay valid where the driver uses them.
layout(depth_greater) out float gl_FragDepth;

in flat vec3 sphereCentre;
in flat float sphereRadius;
in flat vec3 sphereColour;
in flat float sphereGloss; // 1 full highlight; less for dimmed spheres, which must not glint
in flat int sphereSplat;   // 1: less than a pixel across, drawn whole (sphere_view.glsl)

// projection, viewportSize, orthographic: sphere_view.glsl
uniform int sampleCount;         // of the framebuffer; ≤ 1 without multisampling
uniform vec2 sampleOffsets[16];  // sample positions relative to the pixel centre, pixels

layout(location = 0) out vec4 fragColour;

#if defined(GBUFFER)
layout(location = 1) out vec4 glyphNormal; // xyz unit eye-space normal, w confidence

// How far the glyph's own normal can be trusted: 0 for a sphere a pixel or less across,
// whose normal jumps from one pixel to the next (noise), 1 from 8 pixels, where it is exact
// and the image-space estimate would only blur it.
float normalConfidence() {
    float pixelsPerUnit = 0.5 * viewportSize.y * projection[1][1]; // at eye distance 1
    float distance = orthographic ? 1.0 : max(-sphereCentre.z, sphereRadius);
    return smoothstep(1.0, 8.0, 2.0 * sphereRadius * pixelsPerUnit / distance);
}
#endif


void main() {
    vec3 origin, direction;
    viewRay(gl_FragCoord.xy, origin, direction);
    RayAndSphere trace = traceSphere(origin, direction, sphereCentre, sphereRadius);

    if (sphereSplat != 0) {
        // The whole pixel, every sample: what a sub-pixel sphere's rays hit is chance. (A
        // shader that writes gl_SampleMask anywhere leaves it undefined where it does not.)
        gl_SampleMask[0] = -1;
    } else if (sampleCount > 1) {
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
    // A splat whose ray misses the sphere faces the eye.
    vec3 n = sphereSplat == 0 || trace.inside > 0.0 ? (hit - sphereCentre) / sphereRadius
                                                   : -direction;
#if defined(UNLIT_COVERAGE)
    fragColour = vec4(sphereColour, 1.0);
#elif defined(GBUFFER)
    fragColour = vec4(sphereColour, sphereGloss);
    glyphNormal = vec4(n, normalConfidence());
#else
    vec3 shaded = shadeSurface(sphereColour, sphereGloss, n, -direction, ambientVisibility(hit, n));
    fragColour = vec4(depthCued(shaded, -hit.z), 1.0);
#endif
}

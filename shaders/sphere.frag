#version 450 core
// Sphere impostor: intersects this pixel's view ray with the sphere, discards misses,
// writes the hit's true depth and shades it (shadeSurface of lighting.glsl).
// With a multisampled target the silhouette is anti-aliased by an analytic sample mask.

// With OCCLUDER_DEPTH defined it is the occluder pass of occlusion culling: the same
// coverage and depth, no shading. With UNLIT_COVERAGE it writes the sphere's colour unlit
// (coverage masks, views/render/SelectionHalo.h). With GBUFFER it writes the G-buffer of
// deferred shading (views/render/DeferredShading.h): colour and gloss, and the glyph normal
// with the confidence its size on screen earns it; the lighting pass shades.

// Hits are never nearer than the sphere's front depth, which the vertex shader gave as
// the rasterised depth: early depth tests stay valid where the driver uses them.
layout(depth_greater) out float gl_FragDepth;

in flat vec3 sphereCentre;
in flat float sphereRadius;
in flat vec3 sphereColour;
in flat float sphereGloss; // 1 full highlight; less for dimmed spheres, which must not glint

uniform mat4 projection; // frustum or box, possibly off-centre (a tile of a larger image)
uniform vec2 viewportSize;
uniform bool orthographic;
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
    vec2 ndc = gl_FragCoord.xy / viewportSize * 2.0 - 1.0;
    vec3 origin, direction;
    if (orthographic) {
        origin = vec3((ndc - vec2(projection[3][0], projection[3][1])) /
                          vec2(projection[0][0], projection[1][1]),
                      0.0);
        direction = vec3(0.0, 0.0, -1.0);
    } else {
        origin = vec3(0.0);
        vec2 shift = vec2(projection[2][0], projection[2][1]); // 0 for a centred frustum
        direction =
            normalize(vec3((ndc + shift) / vec2(projection[0][0], projection[1][1]), -1.0));
    }

    // Distance of the centre from the ray via the perpendicular offset, not b² − c: the
    // latter cancels catastrophically in float for small spheres far from the eye.
    vec3 toCentre = sphereCentre - origin;
    float along = dot(toCentre, direction);
    vec3 perpendicular = toCentre - along * direction;
    float inside = sphereRadius - length(perpendicular); // > 0 where the ray hits
    // Derivatives before any discard, so neighbouring pixels still provide them.
    vec2 gradient = vec2(dFdx(inside), dFdy(inside));

    if (sampleCount > 1) {
        // The silhouette is locally a straight edge: each sample is in or out.
        int mask = 0;
        for (int i = 0; i < sampleCount; ++i)
            if (inside + dot(gradient, sampleOffsets[i]) > 0.0)
                mask |= 1 << i;
        if (mask == 0)
            discard;
        gl_SampleMask[0] = mask;
    } else if (inside < 0.0) {
        discard;
    }
    float h = max(sphereRadius * sphereRadius - dot(perpendicular, perpendicular), 0.0);
    vec3 hit = origin + (along - sqrt(h)) * direction;

    float depth = orthographic
                      ? projection[2][2] * hit.z + projection[3][2]
                      : (projection[2][2] * hit.z + projection[3][2]) / -hit.z;
    if (depth < -1.0 || depth > 1.0)
        discard; // in front of the near plane or beyond the far plane
    gl_FragDepth = 0.5 * depth + 0.5;
#if defined(UNLIT_COVERAGE)
    fragColour = vec4(sphereColour, 1.0);
#elif defined(GBUFFER)
    fragColour = vec4(sphereColour, sphereGloss);
    glyphNormal = vec4((hit - sphereCentre) / sphereRadius, normalConfidence());
#elif !defined(OCCLUDER_DEPTH)
    vec3 n = (hit - sphereCentre) / sphereRadius;
    vec3 shaded = shadeSurface(sphereColour, sphereGloss, n, -direction, ambientVisibility(hit, n));
    fragColour = vec4(depthCued(shaded, -hit.z), 1.0);
#endif
}

#version 450 core
// FXAA over the whole view (upscale.vert's triangle; views/render/FxaaPass.h), written after
// the idea of Timothy Lottes' FXAA 3.11 ("quality"): aliasing shows as luma steps, so
//   1. a pixel whose luma differs little from its four neighbours' is kept exactly (flat
//      areas, the background, the inside of glyphs);
//   2. how far the pixel stands out from its 3×3 neighbourhood's average gives a blend for
//      features thinner than a pixel;
//   3. the luma gradients tell whether the edge runs along x or y and on which side of the
//      pixel it lies; a search along the edge, in both directions, finds where the pair of
//      pixel rows straddling it stops looking like it does here: the ends of the staircase
//      step. The nearer end decides how far the pixel lies inside the step, and so how much
//      of the pixel across the edge it takes (the step becomes a ramp).
// The pixel takes the larger of the two blends of its neighbour across the edge.
// Colours are premultiplied and blended in all four channels alike.

layout(binding = 0) uniform sampler2D scene; // bilinear, clamped (FxaaPass's sampler)
uniform ivec2 sceneSize;                     // the pixels to read: the lower-left part
uniform bool smoothEdges;                    // false: every pixel as it is
out vec4 fragColour;

// An edge needs this luma contrast relative to the brightest luma around it, and at least
// the absolute minimum, below which steps are hard to see. The minimum is FXAA 3.11's lowest
// suggestion: the dark rims of spheres against the dark background differ by little more.
const float kEdgeThreshold = 0.125;
const float kEdgeThresholdMin = 0.0312;
// How strongly sub-pixel features are blurred, 0 (not) to 1 (fully). Below FXAA 3.11's
// default of 0.75: spheres of large data sets are a few pixels across, and more blurs them
// into a haze.
const float kSubpixelStrength = 0.5;
// The search's steps along the edge in pixels, fine near the pixel, coarse further out; an
// end beyond their sum (26.5) is not found. FxaaPass::kReachPixels must exceed the sum + 1.
const int kSearchSteps = 12;
const float kSearchStep[kSearchSteps] =
    float[](1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0);
// The ends of the edge: where the pair's luma departs from its start by this fraction of
// the gradient across the edge.
const float kEndFraction = 0.25;
// Where the image is transparent (exports with --transparent), luma as over a mid-grey
// backdrop, so edges against nothing count; opaque pixels are unaffected.
const float kBackdropLuma = 0.5;

float luma(vec4 colour) {
    return dot(colour.rgb, vec3(0.299, 0.587, 0.114)) + (1.0 - colour.a) * kBackdropLuma;
}

vec4 pixelColour(ivec2 pixel) {
    return texelFetch(scene, clamp(pixel, ivec2(0), sceneSize - 1), 0);
}

float pixelLuma(ivec2 pixel) {
    return luma(pixelColour(pixel));
}

// Bilinear between pixel centres; `position` in pixels (centres at .5), held inside the
// pixels to read as clamping to their border would.
float lumaBetween(vec2 position) {
    vec2 inside = clamp(position, vec2(0.5), vec2(sceneSize) - 0.5);
    return luma(textureLod(scene, inside / vec2(textureSize(scene, 0)), 0.0));
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 centre = pixelColour(pixel);
    if (!smoothEdges) {
        fragColour = centre;
        return;
    }

    // 1. Local contrast against the four neighbours (y grows upwards).
    float m = luma(centre);
    float n = pixelLuma(pixel + ivec2(0, 1));
    float s = pixelLuma(pixel + ivec2(0, -1));
    float e = pixelLuma(pixel + ivec2(1, 0));
    float w = pixelLuma(pixel + ivec2(-1, 0));
    float highest = max(m, max(max(n, s), max(e, w)));
    float lowest = min(m, min(min(n, s), min(e, w)));
    float contrast = highest - lowest;
    if (contrast < max(kEdgeThresholdMin, highest * kEdgeThreshold)) {
        fragColour = centre;
        return;
    }
    float ne = pixelLuma(pixel + ivec2(1, 1));
    float nw = pixelLuma(pixel + ivec2(-1, 1));
    float se = pixelLuma(pixel + ivec2(1, -1));
    float sw = pixelLuma(pixel + ivec2(-1, -1));

    // 2. Sub-pixel blend: the pixel's distance from the neighbourhood's (weighted) average,
    // relative to the contrast, eased so that only clear outliers blur much.
    float average = (2.0 * (n + s + e + w) + ne + nw + se + sw) / 12.0;
    float outlier = smoothstep(0.0, 1.0, clamp(abs(average - m) / contrast, 0.0, 1.0));
    float subpixelBlend = outlier * outlier * kSubpixelStrength;

    // 3. The edge's orientation: where luma changes more, by second differences down the
    // columns (an edge along x) or along the rows (an edge along y), the middle counting twice.
    float changeDownColumns =
        2.0 * abs(n - 2.0 * m + s) + abs(nw - 2.0 * w + sw) + abs(ne - 2.0 * e + se);
    float changeAlongRows =
        2.0 * abs(w - 2.0 * m + e) + abs(nw - 2.0 * n + ne) + abs(sw - 2.0 * s + se);
    bool alongX = changeDownColumns >= changeAlongRows;
    // Its side: the neighbour across it with the larger step.
    float before = alongX ? s : w, after = alongX ? n : e;
    bool towardsAfter = abs(after - m) >= abs(before - m);
    ivec2 across = (alongX ? ivec2(0, 1) : ivec2(1, 0)) * (towardsAfter ? 1 : -1);
    vec2 along = alongX ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
    float gradient = max(abs(after - m), abs(before - m));
    float pairLuma = 0.5 * (m + (towardsAfter ? after : before));

    // The search walks the line between the pixel and its neighbour across the edge, where
    // one bilinear fetch averages the pair.
    vec2 start = vec2(pixel) + 0.5 + 0.5 * vec2(across);
    float threshold = kEndFraction * gradient;
    float distanceBack = 0.0, distanceForth = 0.0;
    float deltaBack = 0.0, deltaForth = 0.0;
    bool endBack = false, endForth = false;
    for (int i = 0; i < kSearchSteps && !(endBack && endForth); ++i) {
        if (!endBack) {
            distanceBack += kSearchStep[i];
            deltaBack = lumaBetween(start - distanceBack * along) - pairLuma;
            endBack = abs(deltaBack) >= threshold;
        }
        if (!endForth) {
            distanceForth += kSearchStep[i];
            deltaForth = lumaBetween(start + distanceForth * along) - pairLuma;
            endForth = abs(deltaForth) >= threshold;
        }
    }
    // At the nearer end the pair turns either towards the pixel's own luma (the pixel's side
    // of the edge goes on there: the pixel lies beyond the step, nothing to blend) or away
    // from it (the step ends there; the closer the pixel is to it, the more it takes of the
    // other side, up to half at the step).
    bool backNearer = distanceBack < distanceForth;
    float nearest = min(distanceBack, distanceForth);
    float endDelta = backNearer ? deltaBack : deltaForth;
    bool stepEndsThere = (endDelta < 0.0) != (m - pairLuma < 0.0);
    float edgeBlend = stepEndsThere ? 0.5 - nearest / (distanceBack + distanceForth) : 0.0;

    float blend = max(edgeBlend, subpixelBlend);
    fragColour = mix(centre, pixelColour(pixel + across), blend);
}

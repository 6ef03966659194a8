// Lighting of every ray-cast glyph (spheres, ellipsoids, arrows, tubes), so all of them are
// lit alike: a key light from the upper left behind the viewer, a fill light, ambient, and a
// Blinn-Phong highlight of the key light scaled by the glyph's gloss. A library without
// #version: the shader loader puts it after the including shader's #version line.
// All vectors in eye space, unit length.

const vec3 kKeyLight = normalize(vec3(-0.45, 0.6, 1.0)); // upper left, behind the viewer
const vec3 kFillLight = normalize(vec3(0.6, -0.3, 0.75));
const float kAmbient = 0.2;
const float kKey = 0.72;
const float kFill = 0.18;
const float kSpecular = 0.28;

// With ambient occlusion the ambient and fill light carry more of the shading, or the
// darkening of dense surroundings would hardly show under the key light.
const float kOccludedAmbient = 0.45;
const float kOccludedKey = 0.5;

// `gloss` 1 gives the full highlight; dimmed glyphs use less so they do not glint.
// `visibility` is the ambient occlusion's open fraction in [0, 1], or negative without it.
vec3 shadeSurface(vec3 colour, float gloss, vec3 normal, vec3 toEye, float visibility) {
    float key = max(dot(normal, kKeyLight), 0.0);
    float fill = max(dot(normal, kFillLight), 0.0);
    // The highlight's power 48 = 32 + 16 by squaring: five products instead of pow()'s
    // exp(log()), which dominates a fragment on software rasterisers.
    float h1 = max(dot(normal, normalize(kKeyLight + toEye)), 0.0);
    float h16 = h1 * h1;
    h16 *= h16;
    h16 *= h16;
    h16 *= h16;
    float specular = key > 0.0 ? h16 * h16 * h16 : 0.0;
    float diffuse = visibility < 0.0
                        ? kAmbient + kKey * key + kFill * fill
                        : visibility * (kOccludedAmbient + kFill * fill) + kOccludedKey * key;
    return colour * diffuse + kSpecular * gloss * specular;
}

vec3 shadeSurface(vec3 colour, float gloss, vec3 normal, vec3 toEye) {
    return shadeSurface(colour, gloss, normal, toEye, -1.0);
}

// Depth cueing (views/render/DepthCueing.h): the shaded colour faded towards cueColour
// with the eye-space distance along the view axis, linearly over cueRange.
uniform bool depthCueing;
uniform vec3 cueColour;
uniform vec2 cueRange;
uniform float cueStrength;

vec3 depthCued(vec3 colour, float eyeDepth) {
    if (!depthCueing)
        return colour;
    float t = clamp((eyeDepth - cueRange.x) / max(cueRange.y - cueRange.x, 1e-6), 0.0, 1.0);
    return mix(colour, cueColour, cueStrength * t);
}

// Object-space ambient occlusion (views/render/OcclusionTexture.h).
uniform bool ambientOcclusion;
layout(binding = 1) uniform sampler3D occlusion; // filled fraction of each cell
uniform mat4 eyeToVolume;    // eye space → texture coordinates of the volume
uniform float occlusionStep; // half a cell: how far out from the surface to look
uniform float occlusionStrength;

// For shadeSurface: 1 in the open, towards 0 deep inside dense matter; −1 without it.
float ambientVisibility(vec3 position, vec3 normal) {
    if (!ambientOcclusion)
        return -1.0;
    vec3 at = (eyeToVolume * vec4(position + occlusionStep * normal, 1.0)).xyz;
    return clamp(1.0 - occlusionStrength * texture(occlusion, at).r, 0.0, 1.0);
}

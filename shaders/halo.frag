#version 450 core
// The halo pass of views/render/SelectionHalo.h, over the whole view (upscale.vert's
// triangle): a pixel the coverage mask leaves empty takes the halo colour when a masked
// pixel lies within the halo width, the hover colour winning; every other pixel is kept.

layout(binding = 0) uniform sampler2D mask; // r: a selected sphere, g: the hovered one
uniform vec3 selectedColour;
uniform vec3 hoveredColour;
uniform float widthPixels; // at most kMaxWidth
out vec4 fragColour;

const int kMaxWidth = 8;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(mask, 0) - 1;
    if (any(greaterThan(texelFetch(mask, pixel, 0).rg, vec2(0.0))))
        discard; // the spheres' own pixels stay as drawn
    int reach = min(int(ceil(widthPixels)), kMaxWidth);
    vec2 near = vec2(0.0);
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            if (float(dx * dx + dy * dy) > widthPixels * widthPixels)
                continue; // a round pen: even halo width around curved outlines
            ivec2 at = pixel + ivec2(dx, dy);
            if (all(greaterThanEqual(at, ivec2(0))) && all(lessThanEqual(at, last)))
                near = max(near, texelFetch(mask, at, 0).rg);
        }
    if (near.g > 0.0)
        fragColour = vec4(hoveredColour, 1.0);
    else if (near.r > 0.0)
        fragColour = vec4(selectedColour, 1.0);
    else
        discard;
}

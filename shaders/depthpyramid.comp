#version 450 core
// One level of the max-depth pyramid (see views/render/DepthPyramid.h) from the finer one:
// each texel keeps the farthest of the finer texels it covers.

layout(local_size_x = 8, local_size_y = 8) in;

layout(r32f, binding = 0) readonly uniform image2D finer; // level − 1
layout(r32f, binding = 1) writeonly uniform image2D coarser;

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(coarser);
    if (any(greaterThanEqual(texel, size)))
        return;
    // Texel i covers finer texels 2i and 2i + 1; the last one also what an odd finer size
    // leaves over (and a finer size of 1, which halves to 1).
    ivec2 finerSize = imageSize(finer);
    ivec2 first = 2 * texel;
    ivec2 last = mix(first + 1, finerSize - 1, equal(texel, size - 1));
    last = min(last, finerSize - 1);
    float farthest = 0.0;
    for (int y = first.y; y <= last.y; ++y)
        for (int x = first.x; x <= last.x; ++x)
            farthest = max(farthest, imageLoad(finer, ivec2(x, y)).r);
    imageStore(coarser, texel, vec4(farthest));
}

#version 450 core
// One level of the max-depth pyramid (see views/render/DepthPyramid.h): level 0 copies the
// occluder depth (the farthest of a pixel's samples with MULTISAMPLE), every further level
// keeps the farthest of the finer texels it covers.

layout(local_size_x = 8, local_size_y = 8) in;

#ifdef MULTISAMPLE
layout(binding = 0) uniform sampler2DMS depth; // the occluder target, level 0 only
#else
layout(binding = 0) uniform sampler2D depth;
#endif
layout(r32f, binding = 0) readonly uniform image2D finer; // level − 1
layout(r32f, binding = 1) writeonly uniform image2D coarser;
uniform bool fromDepth;

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(coarser);
    if (any(greaterThanEqual(texel, size)))
        return;
    if (fromDepth) {
#ifdef MULTISAMPLE
        // The farthest sample: a pixel hides only what all of its samples hide.
        float farthestSample = 0.0;
        for (int i = 0; i < textureSamples(depth); ++i)
            farthestSample = max(farthestSample, texelFetch(depth, texel, i).r);
        imageStore(coarser, texel, vec4(farthestSample));
#else
        imageStore(coarser, texel, vec4(texelFetch(depth, texel, 0).r));
#endif
        return;
    }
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

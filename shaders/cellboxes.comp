#version 450 core
// The box test of culling cells (views/render/CellBoxTest.h): one work group per box traces
// the view ray through the centre of each pixel it covers and reports the box seen where
// the ray enters it no farther than level 0 of the max-depth pyramid there. Boxes come
// dilated by at least the distance between a pixel's centre ray and any of its sample
// rays, so a box that shows at any sample shows here.

layout(local_size_x = 64) in;

struct Box {
    vec4 low, high; // xyz: dilated box, relative to the data offset
    ivec4 texels;   // first x, y and last x, y of the level-0 texels it covers
};
layout(std430, binding = 0) readonly buffer Boxes {
    Box boxes[];
};
layout(std430, binding = 1) writeonly buffer Seen {
    uint seen[]; // per box: 1 when it may show, 0 when hidden
};
layout(binding = 0) uniform sampler2D pyramid;

uniform mat4 eyeToModel; // the inverse of the (rigid) model-view matrix: ray lengths stay

shared bool boxSeen;

// The window depth where the ray enters the box, or 2 when it misses; 0 from inside.
float entryDepth(vec3 origin, vec3 direction, Box box) {
    vec3 o = (eyeToModel * vec4(origin, 1.0)).xyz;
    vec3 d = mat3(eyeToModel) * direction;
    // No zero components: they would give 0 · ∞ = NaN on a slab's plane.
    d = mix(d, vec3(1e-30), equal(d, vec3(0.0)));
    vec3 t0 = (box.low.xyz - o) / d;
    vec3 t1 = (box.high.xyz - o) / d;
    vec3 near = min(t0, t1), far = max(t0, t1);
    float enter = max(max(near.x, near.y), near.z);
    float leave = min(min(far.x, far.y), far.z);
    if (leave < max(enter, 0.0))
        return 2.0;
    return enter <= 0.0 ? 0.0 : 0.5 * ndcDepthOf(origin.z + enter * direction.z) + 0.5;
}

void main() {
    Box box = boxes[gl_WorkGroupID.x];
    if (gl_LocalInvocationIndex == 0)
        boxSeen = false;
    barrier();
    ivec2 extent = box.texels.zw - box.texels.xy + 1;
    int count = extent.x * extent.y;
    for (int k = int(gl_LocalInvocationIndex); k < count && !boxSeen;
         k += int(gl_WorkGroupSize.x)) {
        ivec2 texel = box.texels.xy + ivec2(k % extent.x, k / extent.x);
        vec3 origin, direction;
        viewRay(vec2(texel) + 0.5, origin, direction);
        if (entryDepth(origin, direction, box) <= texelFetch(pyramid, texel, 0).r)
            boxSeen = true; // any invocation's write will do
    }
    barrier();
    if (gl_LocalInvocationIndex == 0)
        seen[gl_WorkGroupID.x] = boxSeen ? 1u : 0u;
}

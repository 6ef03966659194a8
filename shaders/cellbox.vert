#version 450 core
// The box of one culling cell, for an occlusion query: 36 vertices of 12 triangles built
// from gl_VertexID, no attributes. Nothing is written but depth tests (see SphereRenderer).

uniform mat4 modelViewProjection;
uniform vec3 low;  // the cell's box, relative to the data offset
uniform vec3 high;

// Corner k has bit 0 for x, bit 1 for y, bit 2 for z (0: low, 1: high); two triangles a face,
// each counter-clockwise seen from outside the box.
const int kCorners[36] = int[36](0, 2, 1, 1, 2, 3,  // z low
                                 4, 5, 6, 5, 7, 6,  // z high
                                 0, 1, 4, 1, 5, 4,  // y low
                                 2, 6, 3, 3, 6, 7,  // y high
                                 0, 4, 2, 2, 4, 6,  // x low
                                 1, 3, 5, 3, 7, 5); // x high

void main() {
    int k = kCorners[gl_VertexID];
    vec3 corner = mix(low, high, vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
    gl_Position = modelViewProjection * vec4(corner, 1.0);
}

#version 450 core
// One triangle covering the viewport, from gl_VertexID: (−1, −1), (3, −1), (−1, 3).

out vec2 textureCoordinate;

void main() {
    vec2 corner = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID >> 1) * 4 - 1);
    textureCoordinate = 0.5 * corner + 0.5;
    gl_Position = vec4(corner, 0.0, 1.0);
}

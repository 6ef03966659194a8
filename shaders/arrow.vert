#version 450 core
// Arrow glyph, one instance per arrow: a cylinder shaft from the base and a cone head
// ending at the tip, both closed. Bound: the screen rectangle of the glyph's oriented box.

layout(location = 0) in vec3 base; // relative to the data offset
layout(location = 1) in vec3 tip;
layout(location = 2) in vec3 shape; // shaft radius, head radius, head length
layout(location = 3) in vec4 colour; // RGBA8, normalised: rgb colour, a gloss

out flat vec3 arrowBase; // eye space
out flat vec3 arrowAxis; // unit, base → tip
out flat float arrowLength;
out flat vec3 arrowShape; // shaft radius, head radius, head length (≤ the arrow's length)
out flat vec4 glyphColour;

void main() {
    glyphColour = colour;
    vec3 b = (modelView * vec4(base, 1.0)).xyz;
    vec3 axis = mat3(modelView) * (tip - base);
    float len = length(axis);
    float shaftRadius = max(shape.x, 0.0), headRadius = max(shape.y, 0.0);
    float headLength = clamp(shape.z, 0.0, len);
    if (len <= 0.0 || max(shaftRadius, headRadius) <= 0.0) {
        emitNothing();
        return;
    }
    axis /= len;
    arrowBase = b;
    arrowAxis = axis;
    arrowLength = len;
    arrowShape = vec3(shaftRadius, headRadius, headLength);

    vec3 side1, side2;
    completeBasis(axis, side1, side2);
    float width = headLength > 0.0 ? max(shaftRadius, headRadius) : shaftRadius;
    emitQuad(boundOfBox(b + 0.5 * len * axis, 0.5 * len * axis, width * side1, width * side2));
}

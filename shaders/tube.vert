#version 450 core
// Tube segment, one instance per segment: a "round cone", the convex hull of two spheres
// (the tube's cross-sections at both ends). Consecutive segments share their end spheres,
// so a chain of them is watertight and its surface turns smoothly at every joint.
// Bound: the screen rectangle of the segment's oriented box.

layout(location = 0) in vec4 start; // centre relative to the data offset, w radius
layout(location = 1) in vec4 end;
layout(location = 2) in vec4 startColour; // RGBA8, normalised: rgb colour, a gloss
layout(location = 3) in vec4 endColour;

out flat vec4 segmentStart; // eye space, w radius
out flat vec4 segmentEnd;
out flat vec4 segmentStartColour;
out flat vec4 segmentEndColour;

void main() {
    segmentStartColour = startColour;
    segmentEndColour = endColour;
    float r0 = max(start.w, 0.0), r1 = max(end.w, 0.0);
    if (max(r0, r1) <= 0.0) {
        emitNothing();
        return;
    }
    vec3 a = (modelView * vec4(start.xyz, 1.0)).xyz;
    vec3 b = (modelView * vec4(end.xyz, 1.0)).xyz;
    segmentStart = vec4(a, r0);
    segmentEnd = vec4(b, r1);

    float len = length(b - a);
    vec3 axis = len > 0.0 ? (b - a) / len : vec3(0.0, 0.0, 1.0);
    vec3 side1, side2;
    completeBasis(axis, side1, side2);
    // Along the axis from a - r0 to b + r1; across it the larger radius.
    float low = -r0, high = len + r1, width = max(r0, r1);
    vec3 centre = a + 0.5 * (low + high) * axis;
    emitQuad(boundOfBox(centre, 0.5 * (high - low) * axis, width * side1, width * side2));
}

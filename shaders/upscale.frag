#version 450 core
// A reduced-resolution frame stretched over the view: colour filtered, depth as it was
// (see views/render/ReducedResolutionTarget.h).

in vec2 textureCoordinate;
layout(binding = 0) uniform sampler2D colour;
layout(binding = 1) uniform sampler2D depth;
out vec4 fragColour;

void main() {
    fragColour = texture(colour, textureCoordinate);
    gl_FragDepth = texture(depth, textureCoordinate).r;
}

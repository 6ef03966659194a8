#version 450 core
// Occlusion queries count samples passing the depth test; there is no colour to write.

void main() {}

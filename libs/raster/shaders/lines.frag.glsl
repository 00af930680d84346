#version 450 core
in vec3 vColour;
uniform bool uHasColours;
uniform vec3 uEmissive;
layout(location = 0) out vec4 fragColour;

void main() {
    fragColour = vec4(uHasColours ? vColour : uEmissive, 1.0);
}

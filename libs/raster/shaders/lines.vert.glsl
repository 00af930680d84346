#version 450 core
// IndexedLineSet and PointSet: unlit, coloured per vertex or by the material's emissiveColor.
layout(location = 0) in vec3 aPosition;
layout(location = 3) in vec3 aColour;
uniform mat4 uWorldFromObject;
uniform mat4 uClipFromWorld;
out vec3 vColour;

void main() {
    vColour = aColour;
    gl_Position = uClipFromWorld * (uWorldFromObject * vec4(aPosition, 1.0));
}

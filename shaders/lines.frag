#version 300 es
precision mediump float;
in vec3 vColor;
uniform float uAlpha;  // 1 for lines; below for the filled triangles blended over the mesh
out vec4 fragColor;
void main() { fragColor = vec4(vColor, uAlpha); }

#version 300 es
// Mesh vertices: position, the selected scheme's normal, a heatmap value and whether it is defined.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in float aValue;
layout(location = 3) in float aDefined;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vPositionView;
out vec3 vNormalView;
out float vValue;
out float vDefined;
void main() {
  vec4 p = uView * vec4(aPosition, 1.0);
  vPositionView = p.xyz;
  vNormalView = mat3(uView) * aNormal;
  vValue = aValue;
  vDefined = aDefined;
  gl_Position = uProjection * p;
}

#version 300 es
// Normal glyphs: each glyph's two ends carry the vertex and its unit normal (zero where undefined);
// the tip end (odd vertex) moves uLength along the normal, so the length slider re-uploads nothing.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aDirection;
uniform mat4 uView;
uniform mat4 uProjection;
uniform float uLength;
uniform vec3 uColor;
out vec3 vColor;
void main() {
  vColor = uColor;
  vec3 p = aPosition + float(gl_VertexID % 2) * uLength * aDirection;
  gl_Position = uProjection * uView * vec4(p, 1.0);
}

#version 300 es
precision highp float;
// Smooth shading with the scheme's vertex normals, or flat shading with the face's own normal;
// optionally coloured by a heatmap value (viridis). Undefined values are painted in a marked colour.
in vec3 vPositionView;
in vec3 vNormalView;
in float vValue;
in float vDefined;
uniform int uFlat;
uniform int uHeatmap;
uniform vec2 uRange;
out vec4 fragColor;

// Viridis, as a degree-6 polynomial fit (close to matplotlib's table).
vec3 viridis(float t) {
  const vec3 c0 = vec3(0.2777273272234177, 0.005407344544966578, 0.3340998053353061);
  const vec3 c1 = vec3(0.1050930431085774, 1.404613529898575, 1.384590162594685);
  const vec3 c2 = vec3(-0.3308618287255563, 0.214847559468213, 0.09509516302823659);
  const vec3 c3 = vec3(-4.634230498983486, -5.799100973351585, -19.33244095627987);
  const vec3 c4 = vec3(6.228269936347081, 14.17993336680509, 56.69055260068105);
  const vec3 c5 = vec3(4.776384997670288, -13.74514537774601, -65.35303263337234);
  const vec3 c6 = vec3(-5.435455855934631, 4.645852612178535, 26.3124352495832);
  t = clamp(t, 0.0, 1.0);
  return c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6)))));
}

void main() {
  vec3 faceNormal = normalize(cross(dFdx(vPositionView), dFdy(vPositionView)));
  vec3 n = uFlat == 1 || length(vNormalView) < 1e-6 ? faceNormal : normalize(vNormalView);
  vec3 toEye = normalize(-vPositionView);
  float diffuse = abs(dot(n, toEye));  // a headlight; two-sided, so open meshes read from behind
  vec3 base = vec3(0.80, 0.80, 0.78);
  if (uHeatmap == 1) base = viridis((vValue - uRange.x) / max(uRange.y - uRange.x, 1e-9));
  // Any undefined corner marks the triangle: blend toward magenta as the interpolant drops below 1.
  if (vDefined < 0.999) base = mix(vec3(1.0, 0.0, 1.0), base, 0.25);
  float specular = pow(max(dot(reflect(-toEye, n), toEye), 0.0), 40.0) * 0.15;
  fragColor = vec4(base * (0.25 + 0.75 * diffuse) + specular, 1.0);
}

#version 330 core
in vec3 v_n;
in vec3 v_p;
in vec4 v_color;
flat in float v_unlit;
uniform vec3 u_sun, u_eye;
out vec4 o_color;
void main() {
  if (v_unlit > 0.5) { o_color = v_color; return; }
  vec3 n = normalize(v_n);
  vec3 v = normalize(u_eye - v_p);
  if (dot(n, v) < 0.0) n = -n;
  float diff = max(dot(n, u_sun), 0.0);
  vec3 amb = mix(vec3(0.30, 0.28, 0.25), vec3(0.45, 0.52, 0.62), 0.5 + 0.5 * n.z);
  float spec = pow(max(dot(n, normalize(u_sun + v)), 0.0), 40.0) * 0.30;
  vec3 c = v_color.rgb * (amb + 0.80 * diff * vec3(1.0, 0.97, 0.90)) + vec3(spec);
  o_color = vec4(c, v_color.a);
}

#version 330 core
in vec3 v_dir;
uniform vec3 u_sun;
out vec4 o_color;
void main() {
  vec3 d = normalize(v_dir);
  vec3 horizon = vec3(0.80, 0.86, 0.93), zenith = vec3(0.30, 0.50, 0.82);
  vec3 c = mix(horizon, zenith, pow(clamp(d.z, 0.0, 1.0), 0.55));
  c = mix(c, vec3(0.62, 0.66, 0.70), clamp(-d.z * 4.0, 0.0, 1.0));
  c += vec3(1.0, 0.92, 0.75) * pow(max(dot(d, u_sun), 0.0), 300.0);
  o_color = vec4(c, 1.0);
}

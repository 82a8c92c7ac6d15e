#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 a_model;
layout(location = 6) in vec4 a_color;
layout(location = 7) in float a_unlit;
uniform mat4 u_vp;
out vec3 v_n;
out vec3 v_p;
out vec4 v_color;
flat out float v_unlit;
void main() {
  vec4 p = a_model * vec4(a_pos, 1.0);
  v_p = p.xyz;
  v_n = transpose(inverse(mat3(a_model))) * a_normal;
  v_color = a_color;
  v_unlit = a_unlit;
  gl_Position = u_vp * p;
}

#version 330 core
uniform mat4 u_inv_vp;
out vec3 v_dir;
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
  vec4 a = u_inv_vp * vec4(p, -1.0, 1.0);
  vec4 b = u_inv_vp * vec4(p, 1.0, 1.0);
  v_dir = b.xyz / b.w - a.xyz / a.w;
  gl_Position = vec4(p, 1.0, 1.0);
}

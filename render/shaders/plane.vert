#version 330 core
uniform mat4 u_vp;
uniform vec3 u_origin, u_half_u, u_half_v;
out vec3 v_p;
void main() {
  vec2 c = vec2(gl_VertexID & 1, (gl_VertexID >> 1) & 1) * 2.0 - 1.0;
  v_p = u_origin + c.x * u_half_u + c.y * u_half_v;
  gl_Position = u_vp * vec4(v_p, 1.0);
}

#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_across;
uniform mat4 u_vp;
out vec4 v_color;
out float v_across;
void main() { v_color = a_color; v_across = a_across; gl_Position = u_vp * vec4(a_pos, 1.0); }

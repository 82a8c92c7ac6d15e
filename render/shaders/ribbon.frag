#version 330 core
in vec4 v_color;
in float v_across;
out vec4 o_color;
void main() {
  float edge_px = (1.0 - abs(v_across)) / max(fwidth(v_across), 1e-6);
  o_color = vec4(v_color.rgb, v_color.a * clamp(edge_px, 0.0, 1.0));
}

#version 330 core
in vec3 v_p;
uniform vec3 u_eye, u_axis_u, u_axis_v, u_base, u_fog, u_color_u, u_color_v;
uniform vec2 u_fog_range;
uniform vec4 u_blobs[2];
uniform float u_blob_on;
uniform vec4 u_rings[2];  // ground contact rings: x, y, radius [m], on (0/1)
uniform vec3 u_ring_color;
out vec4 o_color;
float grid(vec2 c, float spacing, float width_px) {
  vec2 g = c / spacing;
  vec2 fw = max(fwidth(g), vec2(1e-6));
  vec2 d = abs(fract(g - 0.5) - 0.5) / fw;
  float l = min(d.x, d.y);
  float fade = 1.0 - smoothstep(0.12, 0.45, max(fw.x, fw.y));
  return (1.0 - clamp(l - 0.5 * width_px + 0.5, 0.0, 1.0)) * fade;
}
float axisLine(float c, float width_px) {
  float fw = max(fwidth(c), 1e-6);
  return 1.0 - clamp(abs(c) / fw - 0.5 * width_px + 0.5, 0.0, 1.0);
}
void main() {
  vec2 c = vec2(dot(v_p, u_axis_u), dot(v_p, u_axis_v));
  vec2 tile = floor(c / 5.0);
  vec3 col = u_base * (mod(tile.x + tile.y, 2.0) < 0.5 ? 1.0 : 0.94);
  col = mix(col, col * 0.62, grid(c, 1.0, 1.2));
  col = mix(col, col * 0.40, grid(c, 5.0, 2.2));
  col = mix(col, u_color_u, axisLine(c.y, 2.5));  // the u axis (world x)
  col = mix(col, u_color_v, axisLine(c.x, 2.5));  // the v axis
  // The shadow blobs, compiled in only where they can darken a pixel (GROUND_SHADOWS: the
  // program SceneRenderer draws inside the blobs' screen rectangle). Beyond 3 blob radii
  // w exp(-2.5 d^2) < 0.55 exp(-22.5) < 2^-25, so 1 - it rounds to 1.0 in float and col is
  // unchanged: the program without them draws the same pixels there.
#ifdef GROUND_SHADOWS
  float shade = 1.0;
  for (int i = 0; i < 2; ++i) {
    float d = length(v_p.xy - u_blobs[i].xy) / max(u_blobs[i].z, 1e-3);
    shade *= 1.0 - u_blob_on * u_blobs[i].w * exp(-2.5 * d * d);
  }
  col *= shade;
#endif
  // Compiled in only while a ring is on (SceneRenderer's "ground+rings" program): llvmpipe runs
  // both sides of a branch under a mask, so the loop cost every ground pixel ~3 ms a 720p frame
  // even with both rings off, when it leaves col as it is.
#ifdef GROUND_RINGS
  for (int i = 0; i < 2; ++i) {
    if (u_rings[i].w > 0.0) {
      float r = length(v_p.xy - u_rings[i].xy);
      float fw = max(fwidth(r), 1e-6);
      float half_w = max(0.12 * u_rings[i].z, 1.5 * fw);  // at least ~3 px wide
      col = mix(col, u_ring_color, 1.0 - clamp((abs(r - u_rings[i].z) - half_w) / fw + 0.5,
                                               0.0, 1.0));
    }
  }
#endif
  // The fog, compiled in only for the rows that see ground beyond u_fog_range.x (GROUND_FOG):
  // nearer, smoothstep is 0 and mix leaves col exactly as it is.
#ifdef GROUND_FOG
  float dist = length(v_p - u_eye);
  col = mix(col, u_fog, smoothstep(u_fog_range.x, u_fog_range.y, dist));
#endif
  o_color = vec4(col, 1.0);
}

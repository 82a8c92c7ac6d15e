#version 330 core
uniform sampler2D u_tex;
uniform vec2 u_rcp;
out vec4 o_color;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
void main() {
  vec2 uv = gl_FragCoord.xy * u_rcp;
  ivec2 ip = ivec2(gl_FragCoord.xy);
  vec3 m = texelFetch(u_tex, ip, 0).rgb;
  vec3 nw = texelFetch(u_tex, ip + ivec2(-1, 1), 0).rgb;
  vec3 ne = texelFetch(u_tex, ip + ivec2(1, 1), 0).rgb;
  vec3 sw = texelFetch(u_tex, ip + ivec2(-1, -1), 0).rgb;
  vec3 se = texelFetch(u_tex, ip + ivec2(1, -1), 0).rgb;
  float lnw = luma(nw), lne = luma(ne), lsw = luma(sw), lse = luma(se), lm = luma(m);
  float lmin = min(lm, min(min(lnw, lne), min(lsw, lse)));
  float lmax = max(lm, max(max(lnw, lne), max(lsw, lse)));
  if (lmax - lmin < max(0.0312, lmax * 0.125)) { o_color = vec4(m, 1.0); return; }
  vec2 dir = vec2(-((lnw + lne) - (lsw + lse)), ((lnw + lsw) - (lne + lse)));
  float reduce = max((lnw + lne + lsw + lse) * (0.25 / 8.0), 1.0 / 128.0);
  float rcp_min = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
  dir = clamp(dir * rcp_min, vec2(-8.0), vec2(8.0)) * u_rcp;
  vec3 a = 0.5 * (texture(u_tex, uv + dir * (1.0 / 3.0 - 0.5)).rgb +
                  texture(u_tex, uv + dir * (2.0 / 3.0 - 0.5)).rgb);
  vec3 b = a * 0.5 + 0.25 * (texture(u_tex, uv - dir * 0.5).rgb +
                             texture(u_tex, uv + dir * 0.5).rgb);
  float lb = luma(b);
  o_color = vec4((lb < lmin || lb > lmax) ? a : b, 1.0);
}

#version 330 core
// Meshes, in variants chosen by defines the renderer puts after the #version line (llvmpipe runs
// both sides of a branch, so unused features must not be in the program at all):
//   TOPTRACE_LIT      Blinn–Phong with an ambient floor; else the flat base colour
//   TOPTRACE_SECTORS  colour by sector of the local angle about local z (anti-aliased across
//                     sector boundaries, which MSAA alone would leave jagged)
//   TOPTRACE_BLUR     with SECTORS: the sectors averaged over the angle the body turns during
//                     the exposure (a camera's shutter), exactly (see swept_integral)
//   TOPTRACE_SHADOW   darkened by the soft shadow of the cone (the ground)
//   TOPTRACE_RIM      alpha rising toward the silhouette (a translucent shell drawn once)
//   TOPTRACE_EDGE     coverage falling to 0 at local radius 1 (the ground disk's rim, smooth
//                     without multisampling)
in vec3 v_world;
in vec3 v_normal;
in vec3 v_local;

uniform vec4 u_color;
uniform int u_sectors;         // number of sectors
uniform int u_palette_size;    // 1..8
uniform vec4 u_palette[8];
uniform vec3 u_light;          // world, unit, toward the light
uniform vec4 u_eye;            // w = 1: eye position; w = 0: direction toward the viewer
uniform vec4 u_material;       // ambient, diffuse, specular, shininess
uniform vec3 u_shadow_apex;    // on the ground plane
uniform vec3 u_shadow_base;    // on the ground plane
uniform vec2 u_shadow;         // base radius, strength

out vec4 o_color;

#ifdef TOPTRACE_BLUR
uniform float u_sweep;    // sectors swept during the exposure (> 0)
uniform int u_period;     // M: the colours repeat every M sectors (1..64)
uniform vec4 u_cum[65];   // Σ c_j over j < r, for r = 0..M (c_j: the colour of sector j)
uniform vec4 u_cum2[65];  // Σ u_cum[j] over j < r, for r = 0..M
#endif

#ifdef TOPTRACE_SECTORS
vec4 palette(int i) {
  int n = max(u_palette_size, 1);
  return u_palette[((i % n) + n) % n];
}

#ifdef TOPTRACE_BLUR
// G(u) = ∫0^u F with F(u) = ∫0^u c(floor(x) mod M) dx, for u ≥ 0: piecewise quadratic in u, in
// closed form from the cumulative sums (n = qM + r whole sectors, f the fraction):
//   F(n) = qS + C_r,  G(n) = (M q(q−1)/2 + rq + q/2) S + q CC_M + CC_r + C_r / 2,
//   G(n + f) = G(n) + f F(n) + f² c_r / 2.
vec4 swept_integral(float u) {
  float M = float(u_period);
  float n = floor(u);
  float f = u - n;
  float q = floor((n + 0.5) / M);
  int r = clamp(int(n - q * M + 0.5), 0, u_period - 1);
  vec4 S = u_cum[u_period];
  vec4 Fn = q * S + u_cum[r];
  vec4 Gn = (0.5 * M * q * (q - 1.0) + (float(r) + 0.5) * q) * S + q * u_cum2[u_period] +
            u_cum2[r] + 0.5 * u_cum[r];
  return Gn + f * Fn + 0.5 * f * f * palette(r);
}
#endif

vec4 sector_color() {
  float r2 = dot(v_local.xy, v_local.xy);
#ifdef TOPTRACE_BLUR
  if (r2 < 1e-10) return u_cum[u_period] / float(u_period);
#else
  if (r2 < 1e-10) return palette(0);
#endif
  float per_radian = float(u_sectors) / 6.28318530718;
  float s = atan(v_local.y, v_local.x) * per_radian;
  if (s < 0.0) s += float(u_sectors);
  // Screen-space width of a pixel in sector units, from the angle's analytic derivative
  // (fwidth of atan would spike at its ±π seam).
  vec2 dx = dFdx(v_local.xy);
  vec2 dy = dFdy(v_local.xy);
  float w = per_radian * (abs(v_local.x * dx.y - v_local.y * dx.x) +
                          abs(v_local.x * dy.y - v_local.y * dy.x)) / r2 + 1e-6;
#ifdef TOPTRACE_BLUR
  // The colour at s filtered by a pixel's box (w) and by the exposure's box (u_sweep): the
  // average of the instantaneous picture over the shutter, exactly, by the second difference
  // of G. Arguments are moved by whole periods so that every one is > 0.
  float M = float(u_period);
  s -= M * floor(s / M);
  float h = 0.5 * (u_sweep + w), g = 0.5 * (u_sweep - w);
  float u = s + M * ceil((h + 1.0) / M);
  return (swept_integral(u + h) - swept_integral(u + g) - swept_integral(u - g) +
          swept_integral(u - h)) / (w * u_sweep);
#else
  float i = floor(s);
  float f = s - i;
  int k = int(i);
  vec4 c = palette(k);
  if (f < 0.5) return mix(palette(k - 1), c, clamp(f / w + 0.5, 0.0, 1.0));
  return mix(palette(k + 1), c, clamp((1.0 - f) / w + 0.5, 0.0, 1.0));
#endif
}
#endif

#ifdef TOPTRACE_SHADOW
float shadow_factor() {
  vec3 ab = u_shadow_base - u_shadow_apex;
  float len2 = dot(ab, ab);
  float t = len2 > 1e-8 ? clamp(dot(v_world - u_shadow_apex, ab) / len2, 0.0, 1.0) : 1.0;
  float radius = u_shadow.x * t;
  float d = length(v_world - (u_shadow_apex + t * ab));
  float blur = 0.06 + 0.15 * t;
  return 1.0 - u_shadow.y * (1.0 - smoothstep(radius - blur, radius + blur, d));
}
#endif

void main() {
#ifdef TOPTRACE_SECTORS
  vec4 base = sector_color();
#else
  vec4 base = u_color;
#endif
  vec3 rgb = base.rgb;
#if defined(TOPTRACE_LIT) || defined(TOPTRACE_RIM)
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye.xyz - v_world * u_eye.w);
#endif
#ifdef TOPTRACE_LIT
  float diffuse = max(dot(n, u_light), 0.0);
  vec3 h = normalize(u_light + v);
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), u_material.w) : 0.0;
  rgb = base.rgb * (u_material.x + u_material.y * diffuse) + u_material.z * specular;
#endif
#ifdef TOPTRACE_SHADOW
  rgb *= shadow_factor();
#endif
#ifdef TOPTRACE_RIM
  float edge = 1.0 - abs(dot(n, v));
  base.a *= 0.25 + 0.75 * edge * edge * edge;
#endif
#ifdef TOPTRACE_EDGE
  float r = length(v_local.xy);
  base.a *= clamp((1.0 - r) / max(fwidth(r), 1e-6), 0.0, 1.0);
#endif
  o_color = vec4(rgb, base.a);
}

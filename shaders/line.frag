#version 330 core
// Coverage from the distance to the centre line (a one-pixel ramp), and optional dimming where
// the point lies on the far side of the unit sphere, so the sphere's shape reads in a still.
in vec4 v_color;
in float v_distance;
in vec3 v_world;

uniform float u_half_width;   // pixels
uniform bool u_dim_back;
uniform float u_back_alpha;
uniform vec4 u_eye;           // w = 1: eye position; w = 0: direction toward the viewer

out vec4 o_color;

void main() {
  float coverage = clamp(u_half_width + 0.5 - abs(v_distance), 0.0, 1.0);
  if (u_dim_back) {
    vec3 to_eye = normalize(u_eye.xyz - v_world * u_eye.w);
    float facing = dot(normalize(v_world), to_eye);
    coverage *= mix(u_back_alpha, 1.0, smoothstep(-0.06, 0.06, facing));
  }
  if (coverage <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}

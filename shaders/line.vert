#version 330 core
// Screen-space polylines: each point arrives twice (a_side = −1, +1) with its neighbours, and is
// pushed sideways in pixels along the mitred normal. One extra pixel each side leaves room for
// the anti-aliased edge computed in line.frag. Open ends get square caps of half the width.
layout(location = 0) in vec3 a_prev;
layout(location = 1) in vec3 a_position;
layout(location = 2) in vec3 a_next;
layout(location = 3) in vec4 a_color;
layout(location = 4) in float a_side;

uniform mat4 u_view_projection;
uniform vec2 u_viewport;       // pixels
uniform float u_half_width;    // pixels

out vec4 v_color;
out float v_distance;          // signed pixels from the centre line
out vec3 v_world;

vec2 to_pixels(vec4 clip) { return clip.xy / clip.w * 0.5 * u_viewport; }

void main() {
  vec4 clip = u_view_projection * vec4(a_position, 1.0);
  vec2 here = to_pixels(clip);
  vec2 back = here - to_pixels(u_view_projection * vec4(a_prev, 1.0));
  vec2 ahead = to_pixels(u_view_projection * vec4(a_next, 1.0)) - here;
  // An open end repeats its point as its missing neighbour; it gets a square cap.
  bool first = dot(back, back) < 1e-8;
  bool last = dot(ahead, ahead) < 1e-8;
  if (first) back = ahead;
  if (last) ahead = back;
  vec2 d0 = dot(back, back) > 1e-8 ? normalize(back) : vec2(1.0, 0.0);
  vec2 d1 = dot(ahead, ahead) > 1e-8 ? normalize(ahead) : d0;
  vec2 tangent = d0 + d1;
  tangent = dot(tangent, tangent) > 1e-6 ? normalize(tangent) : d0;
  vec2 normal = vec2(-tangent.y, tangent.x);
  // Mitre length 1/cos(half the turn), capped so cusps do not spike.
  float miter = 1.0 / max(dot(normal, vec2(-d0.y, d0.x)), 0.4);
  float w = u_half_width + 1.0;
  vec2 pixel = here + normal * (w * miter * a_side);
  if (first) pixel -= d0 * u_half_width;
  if (last) pixel += d1 * u_half_width;
  gl_Position = vec4(pixel / (0.5 * u_viewport) * clip.w, clip.z, clip.w);
  v_color = a_color;
  v_distance = a_side * w;
  v_world = a_position;
}

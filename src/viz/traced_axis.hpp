#pragma once
// Which body axis a picture draws the body along and traces on the sphere. For the Lagrange
// top (and any body whose centre of mass lies on R3, or at the fixed point) it is R3 = R e3.
// A body whose centre of mass is off R3 — one without an axis of symmetry, or with its centre
// of mass off its inertia axis — is drawn and traced along z(t) = R(t) z(0), the direction of
// its centre of mass, which is what gravity acts on (hb1); the picture then says so.
#include <glm/vec3.hpp>
#include <string>

namespace toptrace::physics {
struct Model;
}

namespace toptrace::viz {

struct TracedAxis {
  glm::dvec3 body{0.0, 0.0, 1.0};     // unit, body axes: e3, or z(0)
  bool along_center_of_mass = false;  // z(0) ≠ e3: the axis is z(t), not R3
  bool unusual_body = false;          // not a Lagrange top: the picture names the traced axis
};

TracedAxis traced_axis(const physics::Model& model);

// The axis' name in pictures: "R₃" or "z".
std::string axis_name(const TracedAxis& axis);
// The caption a picture of an unusual body carries: "trace: z(t), toward the centre of mass";
// empty for a Lagrange top.
std::string axis_caption(const TracedAxis& axis);

}  // namespace toptrace::viz

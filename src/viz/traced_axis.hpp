#pragma once
// Which body axis a picture traces on the sphere (and its HUD and numbers describe), and which
// it draws the body along. By default both are R3 = R e3 for the Lagrange top (and any body
// whose centre of mass lies on R3, or at the fixed point); a body whose centre of mass is off R3
// — one without an axis of symmetry, or with its centre of mass off its inertia axis — is drawn
// and traced along z(t) = R(t) z(0), the direction of its centre of mass, which is what gravity
// acts on (hb1). [view.trace].axis chooses the traced axis ("R1", "R2", "R3", "com"); the
// picture then names it unless it is a Lagrange top's R3.
#include <glm/vec3.hpp>
#include <string>

#include "options/view_options.hpp"

namespace toptrace::physics {
struct Model;
}

namespace toptrace::viz {

struct TracedAxis {
  glm::dvec3 body{0.0, 0.0, 1.0};     // unit, body axes: the traced axis, e_i or z(0)
  glm::dvec3 drawn{0.0, 0.0, 1.0};    // unit, body axes: the axis the body is drawn along
  bool along_center_of_mass = false;  // the traced axis is z(t), not a body axis R_i
  bool unusual_body = false;          // not a Lagrange top's R3: the picture names the axis
  std::string key = "R3";             // its name in CSV and JSON: "R1", "R2", "R3", "com"
};

TracedAxis traced_axis(const physics::Model& model,
                       options::TraceAxis choice = options::TraceAxis::Automatic);

// The axis' name in pictures: "R₁", "R₂", "R₃" or "z".
std::string axis_name(const TracedAxis& axis);
// θ's symbol where a view shows the angle of this axis to k: "θ" for R3, else "θ(R₂)", "θ(z)".
std::string theta_symbol(const TracedAxis& axis);
// The caption a picture naming its axis carries: "traced: z(t), toward the centre of mass C",
// "traced: R₁(t)"; empty for a Lagrange top's R3.
std::string axis_caption(const TracedAxis& axis);

}  // namespace toptrace::viz

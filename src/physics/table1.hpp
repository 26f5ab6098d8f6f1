#pragma once
// The paper's Table 1: the awakened cone top of (an17), recomputed two ways.
#include <vector>

#include "physics/integrator.hpp"
#include "physics/observables.hpp"

namespace toptrace::physics {

struct Table1Entry {
  double closed_form = 0;  // from (an9), (an10), (an19)
  double integrated = 0;   // from integrating (hb8, hb9): θmax and φ̇(θmax) at the event of
                          // the first maximum, φ̇0 as the limit t → 0+ of the integrated φ̇(t)
  double printed = 0;        // as printed in the paper
  int printed_decimals = 0;  // digits after the decimal point in the paper
  bool flagged = false;      // |printed − closed_form| > ½ unit of the last printed digit
};

struct Table1Row {
  int n = 0;                               // ψ̇0 = 2π n rad/s
  Table1Entry theta_max_deg;               // θmax, degrees
  Table1Entry phi_dot0_rev_s;              // φ̇0, rev/s
  Table1Entry phi_dot_at_theta_max_rev_s;  // φ̇(θmax), rev/s
  double t_max_closed_form = 0;            // time to the first maximum from (an16), s
  double t_max_integrated = 0;             // the same, as an event of the integration, s
};

struct Table1Setup {
  double mass = 0.1;        // μ, kg (an17)
  double height = 0.12;     // h, m
  double radius = 0.06;     // r, m
  double a = 9.8;           // m/s²
  double theta_dot0 = 0.2;  // θ̇0, rad/s
  IntegratorOptions integrator{Method::Adaptive, 1e-12};
};

std::vector<Table1Row> compute_table1(const Table1Setup& setup = {});

}  // namespace toptrace::physics

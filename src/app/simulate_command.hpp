#pragma once
// `toptrace simulate SCENE`: integrates (hb8, hb9) and writes samples at t = 0, dt, 2dt, ... Its
// work (simulate_command.cpp) runs in the executable.
#include <string>

#include "app/command_spec.hpp"
#include "physics/observable_registry.hpp"

namespace toptrace::app {

// The CSV header of `simulate --events`, exactly.
inline constexpr const char* kEventColumns = "t,event,observable,value";

struct SimulateFlags {
  std::string scene;
  double dt = 0;  // s; used when --dt was given
  bool dt_given = false;
  double duration = 0;  // s; used when --duration was given
  bool duration_given = false;
  std::string format = "csv";
  std::string output;   // empty: stdout
  std::string columns;  // --columns LIST; the default columns unless given
  bool columns_given = false;
  std::string events;  // --events LIST: events instead of samples
  bool events_given = false;
};

struct SimulateCommand : Command<SimulateFlags, RunsIn::Executable> {
  static CommandSpec<Flags> spec() {
    CommandSpec<Flags> c("simulate",
                         "Integrate a scene and write samples of R, Omega, energy "
                         "and (k, m)");
    c.add("scene", &Flags::scene, "Scene file (TOML, see docs/scenes.md)").required().file_path();
    c.add("--dt", &Flags::dt, "Sample interval, s (default: the scene's dt, else 0.01)")
        .record_given(&Flags::dt_given);
    c.add("--duration", &Flags::duration, "Simulated time, s (default: the scene's)")
        .record_given(&Flags::duration_given);
    c.add("--format", &Flags::format, "Output format").one_of({"csv", "json"}).show_default();
    c.add("-o,--output", &Flags::output, "Write to FILE (atomically) instead of stdout")
        .file_path();
    c.add("--columns", &Flags::columns,
          "Comma-separated columns, in this order (default: the header below): " +
              physics::observable_names())
        .record_given(&Flags::columns_given);
    c.add("--events", &Flags::events,
          "Write events instead of samples: comma-separated turning:NAME (maxima, minima) and "
          "crossing:NAME (sign changes) of the columns' names")
        .record_given(&Flags::events_given);
    c.footer =
        "Samples at t = 0, dt, 2dt, ... <= duration from the integrator's dense output. CSV "
        "header:\n"
        "  t,R11,R12,R13,R21,R22,R23,R31,R32,R33,Omega1,Omega2,Omega3,energy,k_dot_m\n"
        "--columns picks others: theta, phi, psi are the z-x-z Euler angles of the body about k\n"
        "(rad; phi and psi unwrapped), theta_dot, phi_dot, psi_dot their rates (rad/s),\n"
        "energy_error = |E - E0|/|E0|.\n"
        "--events writes t,event,observable,value instead: each maximum and minimum (turning:) or\n"
        "sign change (crossing:) of an observable, located to 1e-13 s on the dense output.\n"
        "The drift of the invariants (energy, (k, m), |K|, R^T R - 1, Omega3) goes to stderr.\n"
        "Examples:\n"
        "  toptrace simulate scenes/sleeping.toml --dt 0.1 --duration 2\n"
        "  toptrace simulate scenes/awakened_n10.toml --format json -o awakened_n10.json\n"
        "  toptrace simulate scenes/textbook_top.toml --columns t,theta,phi_dot,psi_dot\n"
        "  toptrace simulate scenes/tumbling_free.toml --events crossing:Omega2,turning:theta\n";
    return c;
  }

  // Writes the samples to stdout or (atomically) to -o. Returns the exit code.
  static int run(const Flags& flags);
};

}  // namespace toptrace::app

#pragma once
// The parsers of a scene file's top-level tables, one per file, called in order by parse_scene.
// To add a section ([camera], [[output]], ...): add its key to kRootKeys in scene.cpp, write a
// read_<section>() beside these, and call it from parse_scene.
#include <optional>

#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

namespace toptrace::scene {

// [body]: cone = {..} or inertia/inertia_tensor with mass and com; validated physically.
void read_body(const TableReader& root, Scene& scene);

// [gravity]: g and k. The motion presets need to know whether k was written, and where.
struct GravityInput {
  std::optional<TableReader> table;  // [gravity], when present
  bool k_given = false;
};
GravityInput read_gravity(const TableReader& root, Scene& scene);

// [initial]: omega, or a motion preset; may set scene.gravity.k as the preset needs.
void read_initial(const TableReader& root, const GravityInput& gravity, Scene& scene);

// [simulation]: duration, integrator and its options, sample interval.
void read_simulation(const TableReader& root, Scene& scene);

// [view] and its subtables (view_sections.hpp); needs scene.cone for the default cone geometry.
void read_view(const TableReader& root, Scene& scene);

// [render]: size, msaa, backend, transparent, labels.
void read_render(const TableReader& root, Scene& scene);

// [animation]: fps, speed, duration, orbit, HUD, x264 settings; needs scene.simulation.
void read_animation(const TableReader& root, Scene& scene);

// [[output]]: the files to write, in order; needs scene.simulation for `at`.
void read_outputs(const TableReader& root, Scene& scene);

// [figure]: the figure set's use of the scene, with [figure.vary]; needs scene.simulation.
void read_figure(const TableReader& root, Scene& scene);

}  // namespace toptrace::scene

#pragma once
// The subtables of [view], one reader per file, each filling its viz struct from the table
// [view.<name>] (called by read_view in view_section.cpp only when the table is present). Keys
// not written keep the values already in the struct.
#include "options/view_options.hpp"
#include "scene/toml_reader.hpp"

namespace toptrace::scene {

// `k`: the unit vector against gravity, which about = "k" orbits.
void read_view_camera(const TableReader& table, options::CameraOptions& camera,
                      const glm::dvec3& k);
void read_view_light(const TableReader& table, options::LightOptions& light);
void read_view_style(const TableReader& table, options::StyleOptions& style);
void read_view_show(const TableReader& table, options::ShowOptions& show);
void read_view_trace(const TableReader& table, options::TraceOptions& trace);
// units = "rad/s" | "rev/s" | "deg/s": the HUD's and the inset's rates.
void read_view_hud(const TableReader& table, options::HudOptions& hud);
void read_view_geometry(const TableReader& table, options::GeometryOptions& geometry);

}  // namespace toptrace::scene

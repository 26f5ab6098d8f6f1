#pragma once
// The subtables of [view], one reader per file, each filling its viz struct from the table
// [view.<name>] (called by read_view in view_section.cpp only when the table is present). Keys
// not written keep the values already in the struct.
#include "scene/toml_reader.hpp"
#include "viz/view_options.hpp"

namespace toptrace::scene {

void read_view_camera(const TableReader& table, viz::CameraOptions& camera);
void read_view_light(const TableReader& table, viz::LightOptions& light);
void read_view_style(const TableReader& table, viz::StyleOptions& style);
void read_view_show(const TableReader& table, viz::ShowOptions& show);
void read_view_trace(const TableReader& table, viz::TraceOptions& trace);
void read_view_geometry(const TableReader& table, viz::GeometryOptions& geometry);

}  // namespace toptrace::scene

#include "figures/figure_set.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "figures/figure_input.hpp"
#include "figures/figure_kinds.hpp"
#include "figures/figure_set_input.hpp"
#include "figures/motion_viewer.hpp"
#include "figures/page.hpp"
#include "figures/set_folder.hpp"
#include "figures/table1_text.hpp"
#include "physics/drift_json.hpp"
#include "physics/table1.hpp"
#include "scene/figure_set_file.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"
#include "util/interrupt.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

nlohmann::ordered_json manifest(const std::vector<FigureRecord>& figures,
                                const std::vector<std::string>& files) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const FigureRecord& f : figures) {
    nlohmann::ordered_json runs = nlohmann::ordered_json::array(), marks = runs;
    for (const RunRecord& r : f.runs)
      runs.push_back({{"title", r.title},
                      {"integrator", r.integrator},
                      {"duration_s", r.duration},
                      {"drift", physics::drift_json(r.drift)},
                      {"traced_axis", r.traced_axis},
                      {"theta_bounds_deg", r.theta_bounds_deg},
                      {"theta_bounds_from", r.bounds_from_cubic ? "cubic" : "integrated"}});
    for (const Mark& m : f.marks)
      marks.push_back({{"panel", m.figure_panel}, {"name", m.name}, {"value", m.value}});
    nlohmann::ordered_json entry = {{"name", f.name},   {"kind", scene::figure_kind_name(f.kind)},
                                    {"label", f.label}, {"caption", f.caption},
                                    {"shows", f.shows}, {"scene", f.scene},
                                    {"files", f.files}, {"runs", runs},
                                    {"marks", marks},   {"notes", f.notes}};
    if (!f.axes.empty()) {
      nlohmann::ordered_json axes = nlohmann::ordered_json::array();
      for (const PlotAxes& a : f.axes)
        axes.push_back({{"panel", a.panel},
                        {"x", a.x},
                        {"x_unit", a.x_unit},
                        {"x_log", a.x_log},
                        {"y", a.y},
                        {"y_unit", a.y_unit},
                        {"y_log", a.y_log},
                        {"plot_area_px", a.plot_area_px},
                        {"x_range", a.x_range},
                        {"y_range", a.y_range},
                        {"legend_px", a.legend_px ? nlohmann::ordered_json(*a.legend_px)
                                                  : nlohmann::ordered_json(nullptr)}});
      entry["axes"] = axes;
    }
    all.push_back(std::move(entry));
  }
  return {{"figures", all}, {"files", files}};
}

}  // namespace

// "scenes/paper" as the user named it, without a trailing '/'.
std::string folder_text(const fs::path& dir) {
  std::string text = dir.generic_string();
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  return text;
}

FigureSetResult make_figure_set(const FigureSetOptions& o) {
  std::vector<fs::path> in_subfolders;
  const std::vector<fs::path> files = figure_scene_files(o.scenes_dir, &in_subfolders);
  for (const fs::path& file : in_subfolders)
    std::cerr << "figures: warning: " << file.string() << " is in a subfolder of "
              << o.scenes_dir.string()
              << " and not part of this set (a folder is a set of its own: --scenes "
              << file.parent_path().string() << ")\n";
  const scene::FigureSetFile set = scene::load_figure_set_file(o.scenes_dir);
  const std::vector<FigureInput> inputs = read_figure_set_inputs(o.scenes_dir, set, files);
  const bool videos = std::any_of(inputs.begin(), inputs.end(), [](const FigureInput& in) {
    return figure_kind_drawer(in.def().kind).role == PageRole::Video;
  });
  if (videos) check_viewer_library();  // the page's 3D views: before any work
  // Videos last: they take most of the time.
  std::vector<const FigureInput*> order;
  for (const FigureInput& in : inputs) order.push_back(&in);
  std::stable_partition(order.begin(), order.end(), [](const FigureInput* in) {
    return figure_kind_drawer(in->def().kind).role != PageRole::Video;
  });
  // Every file the set writes, known before anything is drawn: its folder refuses the user's.
  std::vector<std::string> planned;
  for (const FigureInput* in : order)
    for (std::string& file : figure_kind_drawer(in->def().kind).files(*in))
      planned.push_back(std::move(file));
  if (videos)
    for (std::string& file : viewer_script_files()) planned.push_back(std::move(file));
  if (set.table1) planned.insert(planned.end(), {"table1.md", "table1.csv", "table1.json"});
  planned.insert(planned.end(), {"figures.json", "index.html"});
  SetFolder folder(o.out_dir, planned, {kViewerLibraryFolder});
  InterruptGuard guard;
  // Whatever stops the set before it is in place leaves the folder as it was: say so.
  const std::string unchanged = "; nothing in " + o.out_dir.string() + " was changed";
  const auto draw = [&]() -> FigureSetResult {
    const fs::path stage = folder.stage();
    FigureSetResult result;
    auto note = [&](const std::string& line) {
      if (!o.quiet) std::cerr << line << "\n";
    };
    for (const FigureInput* in : order) {
      if (interrupted()) break;
      const auto t0 = Clock::now();
      FigureMakeContext context{.quiet = o.quiet};
      FigureRecord r;
      try {
        r = figure_kind_drawer(in->def().kind).make(*in, stage, context);
      } catch (const Interrupted&) {  // inside its integration or drawing: the set is not kept
        result.interrupted = true;
        return result;
      }
      const bool stopped = context.interrupted;
      r.label = in->caption.label;
      r.caption = in->caption.caption;
      r.shows = in->caption.shows;
      r.scene = in->relative_path;
      r.kind = in->def().kind;
      note(fmt::format("figures: {} ({:.1f} s)", fmt::join(r.files, ", "),
                       std::chrono::duration<double>(Clock::now() - t0).count()));
      result.files.insert(result.files.end(), r.files.begin(), r.files.end());
      result.figures.push_back(std::move(r));
      if (stopped) break;
    }
    // Interrupted: nothing goes into place, the folder stays as it was (the staging folder goes).
    const auto stop = [&]() {
      result.interrupted = true;
      return result;
    };
    if (interrupted()) return stop();
    if (videos) {
      const std::vector<std::string> scripts =
          write_viewer_scripts(stage, folder.stage(kViewerLibraryFolder));
      result.files.insert(result.files.end(), scripts.begin(), scripts.end());
      note(fmt::format("figures: {}", fmt::join(scripts, ", ")));
    }
    const std::vector<physics::Table1Row> table1 =
        set.table1 ? physics::compute_table1() : std::vector<physics::Table1Row>{};
    std::vector<std::pair<std::string, std::string>> set_files;
    if (set.table1)
      set_files = {{"table1.md", table1_markdown(table1)},
                   {"table1.csv", table1_csv(table1)},
                   {"table1.json", table1_json(table1)}};
    std::vector<std::string> all = result.files;
    for (const auto& [file, text] : set_files) all.push_back(file);
    all.insert(all.end(), {"figures.json", "index.html"});
    set_files.emplace_back("figures.json", manifest(result.figures, all).dump(2) + "\n");
    set_files.emplace_back(
        "index.html", figure_set_page(result.figures, table1, {set, folder_text(o.scenes_dir)}));
    std::vector<std::string> names;
    for (const auto& [file, text] : set_files) {
      if (interrupted()) return stop();
      write_file_atomically(stage / file, stage, [&](std::ostream& out) { out << text; });
      result.files.push_back(file);
      names.push_back(file);
    }
    if (interrupted()) return stop();
    folder.commit(result.files);  // the whole set into place, or nothing
    note(fmt::format("figures: {}", fmt::join(names, ", ")));
    return result;
  };
  try {
    return draw();
  } catch (const InputError& e) {
    throw InputError(e.what() + unchanged);
  } catch (const RuntimeError& e) {
    throw RuntimeError(e.what() + unchanged);
  } catch (const Interrupted& e) {
    throw Interrupted(e.what() + unchanged);
  }
}

}  // namespace toptrace::figures

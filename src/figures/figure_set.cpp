#include "figures/figure_set.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "figures/equivalence_file.hpp"
#include "figures/figure_input.hpp"
#include "figures/page.hpp"
#include "figures/panels_3d.hpp"
#include "figures/plots_2d.hpp"
#include "figures/table1_text.hpp"
#include "figures/video_figure.hpp"
#include "physics/drift_json.hpp"
#include "physics/table1.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;
using Kind = scene::FigureDef::Kind;
using Clock = std::chrono::steady_clock;

// Reads every scene; refuses the lot, naming each bad file, if any is bad or two share a name.
std::vector<FigureInput> read_all(const fs::path& scenes_dir) {
  std::vector<FigureInput> inputs;
  std::vector<std::string> errors;
  const std::vector<fs::path> files = figure_scene_files(scenes_dir);
  std::set<std::string> names;
  for (const fs::path& file : files) {
    try {
      FigureInput in = read_figure_input(file, file.lexically_normal().generic_string());
      if (!names.insert(in.def().name).second)
        throw InputError(file.string() + ": figure.name: found \"" + in.def().name +
                         "\", which another scene in " + scenes_dir.string() +
                         " names too, expected a name of its own");
      inputs.push_back(std::move(in));
    } catch (const InputError& e) {
      errors.push_back(e.what());
    }
  }
  if (!errors.empty()) {
    std::string message;
    for (const std::string& e : errors) message += e + "\n";
    message += fmt::format("{} of {} scene files in {} refused; nothing was written", errors.size(),
                           files.size(), scenes_dir.string());
    throw InputError(message);
  }
  return inputs;
}

// Makes the folder and proves it takes a file, before any work.
void require_writable(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir.string() + ": cannot create the output folder (" + ec.message() + ")");
  write_file_atomically(
      dir / ".toptrace-write-check", [](std::ostream& out) { out << "ok\n"; }, "output folder");
  fs::remove(dir / ".toptrace-write-check", ec);
}

FigureRecord make_one(const FigureInput& in, const fs::path& dir, bool quiet, bool& interrupted) {
  switch (in.def().kind) {
    case Kind::BodyDiagram:
    case Kind::TracePanels:
      return make_3d_panels(in, dir);
    case Kind::Potential:
      return make_potential(in, dir);
    case Kind::Frequency:
      return make_frequency(in, dir);
    case Kind::Video:
      return make_video(in, dir, quiet, interrupted);
    case Kind::Equivalence:
      return make_equivalence(in, dir);
  }
  throw RuntimeError("unknown figure kind");
}

nlohmann::ordered_json manifest(const std::vector<FigureRecord>& figures) {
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
    all.push_back({{"name", f.name},
                   {"kind", scene::kFigureKindNames[static_cast<std::size_t>(f.kind)]},
                   {"label", f.label},
                   {"caption", f.caption},
                   {"shows", f.shows},
                   {"scene", f.scene},
                   {"files", f.files},
                   {"runs", runs},
                   {"marks", marks},
                   {"notes", f.notes}});
  }
  return {{"figures", all}};
}

}  // namespace

std::vector<fs::path> figure_scene_files(const fs::path& scenes_dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scenes_dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  if (ec)
    throw InputError(scenes_dir.string() + ": cannot read the scenes folder (" + ec.message() +
                     ")");
  if (files.empty()) throw InputError(scenes_dir.string() + ": no scene files (*.toml) in it");
  std::sort(files.begin(), files.end());
  return files;
}

FigureSetResult make_figure_set(const FigureSetOptions& o) {
  const std::vector<FigureInput> inputs = read_all(o.scenes_dir);
  require_writable(o.out_dir);
  InterruptGuard guard;
  FigureSetResult result;
  auto note = [&](const std::string& line) {
    if (!o.quiet) std::cerr << line << "\n";
  };
  // Videos last: they take most of the time, and an interrupt then still leaves every figure.
  std::vector<const FigureInput*> order;
  for (const FigureInput& in : inputs) order.push_back(&in);
  std::stable_partition(order.begin(), order.end(),
                        [](const FigureInput* in) { return in->def().kind != Kind::Video; });
  for (const FigureInput* in : order) {
    if (interrupted()) break;
    const auto t0 = Clock::now();
    bool stopped = false;
    FigureRecord r = make_one(*in, o.out_dir, o.quiet, stopped);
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
  if (interrupted()) {
    result.interrupted = true;
    return result;
  }
  const std::vector<physics::Table1Row> table1 = physics::compute_table1();
  for (const auto& [file, text] :
       {std::pair{"table1.md", table1_markdown(table1)},
        std::pair{"table1.csv", table1_csv(table1)}, std::pair{"table1.json", table1_json(table1)},
        std::pair{"figures.json", manifest(result.figures).dump(2) + "\n"},
        std::pair{"index.html", figure_set_page(result.figures, table1)}}) {
    write_file_atomically(o.out_dir / file, [&](std::ostream& out) { out << text; });
    result.files.push_back(file);
  }
  note("figures: table1.md, table1.csv, table1.json, figures.json, index.html");
  return result;
}

}  // namespace toptrace::figures

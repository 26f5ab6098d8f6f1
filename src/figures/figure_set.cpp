#include "figures/figure_set.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "figures/equivalence_file.hpp"
#include "figures/figure_input.hpp"
#include "figures/motion_viewer.hpp"
#include "figures/page.hpp"
#include "figures/panels_3d.hpp"
#include "figures/plots_2d.hpp"
#include "figures/table1_text.hpp"
#include "figures/video_figure.hpp"
#include "physics/drift_json.hpp"
#include "physics/table1.hpp"
#include "util/atomic_file.hpp"
#include "util/confined_dir.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/json_input.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;
using Kind = scene::FigureDef::Kind;
using Clock = std::chrono::steady_clock;

// The set's own files, written after the figures: no figure's file may have one of these names.
constexpr std::array<std::string_view, 5> kSetFiles = {"table1.md", "table1.csv", "table1.json",
                                                       "figures.json", "index.html"};

// The files a figure of this kind writes.
std::vector<std::string> files_of(const scene::FigureDef& def) {
  const std::string& n = def.name;
  switch (def.kind) {
    case Kind::BodyDiagram:
    case Kind::TracePanels:
      return {n + ".png", n + ".csv"};
    case Kind::Potential:
    case Kind::Frequency:
      return {n + ".png", n + ".pdf", n + ".svg", n + ".csv"};
    case Kind::Video:
      return {n + ".mp4"};
    case Kind::Equivalence:
      return {n + ".json"};
  }
  return {};
}

// InputError naming the scene file when a figure's name is the stem of one of the set's own
// files (whatever its kind: table1, figures, index) or one of its files would be one of them.
void refuse_set_file_names(const FigureInput& in, const fs::path& file) {
  const std::string& name = in.def().name;
  std::vector<std::string> clashes;
  for (const std::string_view set_file : kSetFiles)
    if (set_file.substr(0, set_file.find('.')) == name) clashes.emplace_back(set_file);
  for (const std::string& f : files_of(in.def()))
    if (std::find(kSetFiles.begin(), kSetFiles.end(), f) != kSetFiles.end() &&
        std::find(clashes.begin(), clashes.end(), f) == clashes.end())
      clashes.push_back(f);
  if (!clashes.empty())
    throw InputError(file.string() + ": figure.name: found \"" + name + "\", the name of the " +
                     "figure set's own " + fmt::format("{}", fmt::join(clashes, ", ")) +
                     " (the set writes " + fmt::format("{}", fmt::join(kSetFiles, ", ")) +
                     "), expected another name");
}

// Reads every scene; refuses the lot, naming each bad file, if any is bad or two share a name.
std::vector<FigureInput> read_all(const fs::path& scenes_dir) {
  std::vector<FigureInput> inputs;
  std::vector<std::string> errors;
  const std::vector<fs::path> files = figure_scene_files(scenes_dir);
  std::set<std::string> names;
  for (const fs::path& file : files) {
    try {
      FigureInput in = read_figure_input(file, file.lexically_normal().generic_string());
      refuse_set_file_names(in, file);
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

// The page and the manifest of an earlier set go first (the page first), so that a set that
// does not complete leaves no page linking a file this run replaced or never wrote. They are
// removed only when figures.json reads as a figure set's manifest: then both are the set's own.
void remove_previous_page(const fs::path& dir) {
  if (!confined_file_exists(dir, "figures.json")) return;
  try {
    const JsonInput manifest(
        read_confined_file(dir, "figures.json", dir / "figures.json", std::size_t{64} << 20),
        (dir / "figures.json").string());
    manifest.array(manifest.root(), "figures", "", 10000);
  } catch (const InputError&) {
    return;  // not a figure set's: left alone, replaced only when the set is whole
  }
  remove_confined_file(dir, "index.html");
  remove_confined_file(dir, "figures.json");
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
  return {{"figures", all}, {"files", files}};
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
  const bool videos = std::any_of(inputs.begin(), inputs.end(), [](const FigureInput& in) {
    return in.def().kind == Kind::Video;
  });
  if (videos) check_viewer_library();  // the page's 3D views: before any work
  require_writable(o.out_dir);
  InterruptGuard guard;
  remove_previous_page(o.out_dir);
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
  if (videos) {
    const std::vector<std::string> scripts = write_viewer_scripts(o.out_dir);
    result.files.insert(result.files.end(), scripts.begin(), scripts.end());
    note(fmt::format("figures: {}", fmt::join(scripts, ", ")));
  }
  const std::vector<physics::Table1Row> table1 = physics::compute_table1();
  std::vector<std::string> all = result.files;
  all.insert(all.end(), kSetFiles.begin(), kSetFiles.end());
  for (const auto& [file, text] :
       {std::pair{"table1.md", table1_markdown(table1)},
        std::pair{"table1.csv", table1_csv(table1)}, std::pair{"table1.json", table1_json(table1)},
        std::pair{"figures.json", manifest(result.figures, all).dump(2) + "\n"},
        std::pair{"index.html", figure_set_page(result.figures, table1)}}) {
    if (interrupted()) {  // the page and the manifest only for a whole set
      result.interrupted = true;
      return result;
    }
    write_file_atomically(o.out_dir / file, o.out_dir, [&](std::ostream& out) { out << text; });
    result.files.push_back(file);
  }
  note("figures: table1.md, table1.csv, table1.json, figures.json, index.html");
  return result;
}

}  // namespace toptrace::figures

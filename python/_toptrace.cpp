// toptrace._toptrace: the pybind11 extension under the Python package (python/toptrace/). It
// runs the commands' own work, linked from the same static libraries as toptrace-draw.so
// (python/CMakeLists.txt): each function fills the command's flags and calls its run(), so the
// numbers, the pixels, the files and the messages are the CLI's, and the Python side turns the
// files into NumPy arrays (simulate's CSV, %.17g, round-trips every double; the still's PNG is
// lossless). Every call releases the GIL and runs under an InterruptGuard: SIGINT (Jupyter's
// "interrupt the kernel", Ctrl-C) raises the flag the commands' loops poll, they stop where their
// outputs are whole, and the call raises KeyboardInterrupt.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "app/exit_codes.hpp"
#include "app/figures_command.hpp"
#include "app/hash_command.hpp"
#include "app/render_command.hpp"
#include "app/simulate_command.hpp"
#include "figures/figure_set.hpp"
#include "figures/motion_viewer.hpp"
#include "figures/page.hpp"
#include "media/mp4_writer.hpp"
#include "media/png.hpp"
#include "pipeline/render_job.hpp"
#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"
#include "toptrace/version.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace toptrace::python {
namespace {

// Raised as KeyboardInterrupt once the call is back in Python.
struct StoppedBySignal {
  std::string message;
};

// Sends std::cout or std::cerr into a buffer for its lifetime (quiet calls, hash's report).
class StreamCapture {
 public:
  StreamCapture(std::ostream& stream, bool active)
      : stream_(stream), old_(active ? stream.rdbuf(buffer_.rdbuf()) : nullptr) {}
  ~StreamCapture() {
    if (old_) stream_.rdbuf(old_);
  }
  StreamCapture(const StreamCapture&) = delete;
  StreamCapture& operator=(const StreamCapture&) = delete;
  std::string text() const { return buffer_.str(); }

 private:
  std::ostream& stream_;
  std::ostringstream buffer_;
  std::streambuf* old_;
};

// Runs a command's work without the GIL, under an InterruptGuard; an exit code of 130 or a
// signal seen becomes StoppedBySignal (KeyboardInterrupt in Python).
template <class Work>
int run_command(const char* what, Work&& work) {
  int code = 0;
  bool stopped = false;
  std::string signal;
  {
    const py::gil_scoped_release release;
    const InterruptGuard guard;
    code = work();
    stopped = interrupted() || code == app::kExitInterrupted;
    signal = interrupt_signal_name();
  }
  if (stopped)
    throw StoppedBySignal{std::string(what) + ": interrupted" +
                          (signal.empty() ? "" : " by " + signal) +
                          "; every file written is complete"};
  return code;
}

// A folder of its own for a call's temporary files, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "toptrace-py-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw RuntimeError("cannot make a temporary folder in " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RuntimeError(path.string() + ": cannot read it");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The scene file read and validated as every command reads it (InputError: SceneError).
void check_file(const std::string& path) {
  const py::gil_scoped_release release;
  (void)scene::load_scene(path);
}

void check_text(const std::string& text, const std::string& name) {
  const py::gil_scoped_release release;
  (void)scene::parse_scene(text, name);
}

// `toptrace simulate SCENE --columns .. --dt .. --duration .. -o CSV`, the CSV parsed back:
// (the column names, the values row by row). strtod of %.17g gives each double back exactly.
std::pair<std::vector<std::string>, py::array_t<double>> simulate(
    const std::string& scene, const std::optional<std::string>& columns,
    const std::optional<double>& dt, const std::optional<double>& duration, bool quiet) {
  ScratchDir scratch;
  app::SimulateFlags f;
  f.scene = scene;
  if (columns) {
    f.columns = *columns;
    f.columns_given = true;
  }
  if (dt) {
    f.dt = *dt;
    f.dt_given = true;
  }
  if (duration) {
    f.duration = *duration;
    f.duration_given = true;
  }
  f.output = (scratch.path() / "samples.csv").string();
  run_command("simulate", [&] {
    const StreamCapture drift(std::cerr, quiet);
    return app::SimulateCommand::run(f);
  });
  const std::string csv = read_text(f.output);
  const std::size_t header_end = csv.find('\n');
  if (header_end == std::string::npos) throw RuntimeError("simulate wrote no header");
  std::vector<std::string> names;
  for (std::size_t from = 0; from <= header_end;) {
    const std::size_t comma = std::min(csv.find(',', from), header_end);
    names.push_back(csv.substr(from, comma - from));
    from = comma + 1;
  }
  std::vector<double> values;
  const char* p = csv.c_str() + header_end + 1;
  const char* const end = csv.c_str() + csv.size();
  while (p < end) {
    char* next = nullptr;
    values.push_back(std::strtod(p, &next));
    if (next == p) throw RuntimeError("simulate's CSV: a value that is not a number");
    p = next;
    if (p < end && (*p == ',' || *p == '\n')) ++p;
  }
  const std::size_t n_columns = names.size();
  if (values.size() % n_columns != 0) throw RuntimeError("simulate's CSV: a short row");
  py::array_t<double> rows(
      {static_cast<py::ssize_t>(values.size() / n_columns), static_cast<py::ssize_t>(n_columns)});
  std::copy(values.begin(), values.end(), rows.mutable_data());
  return {names, rows};
}

// `toptrace render SCENE --png STILL --at T --size WxH`, the PNG decoded: (H, W, 3) uint8.
py::array_t<std::uint8_t> still(const std::string& scene, const std::optional<std::string>& at,
                                const std::optional<std::string>& size, bool quiet) {
  ScratchDir scratch;
  app::RenderFlags f;
  f.scenes = {scene};
  f.png = (scratch.path() / "still.png").string();
  if (at) f.at = *at;
  if (size) f.size = *size;
  f.quiet = quiet;
  run_command("still", [&] {
    const StreamCapture said(std::cerr, quiet);
    return app::RenderCommand::run(f);
  });
  const Image image = media::read_png(f.png);
  py::array_t<std::uint8_t> rgb({image.height, image.width, 3});
  std::uint8_t* out = rgb.mutable_data();
  for (std::size_t i = 0, n = static_cast<std::size_t>(image.width) * image.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) out[i * 3 + c] = image.rgba[i * 4 + c];
  return rgb;
}

// `toptrace render SCENE --mp4 PATH [--fps F] [--speed X] [--duration S] [--size WxH]`.
void animation(const std::string& scene, const std::string& path, std::optional<double> fps,
               std::optional<double> speed, const std::optional<std::string>& duration,
               const std::optional<std::string>& size, bool quiet) {
  app::RenderFlags f;
  f.scenes = {scene};
  f.mp4 = path;
  f.fps = fps;
  f.speed = speed;
  if (duration) f.duration = *duration;
  if (size) f.size = *size;
  f.quiet = quiet;
  run_command("animation", [&] {
    const StreamCapture said(std::cerr, quiet);
    return app::RenderCommand::run(f);
  });
}

// `toptrace render SCENE --gltf PATH`.
void gltf(const std::string& scene, const std::string& path, bool quiet) {
  app::RenderFlags f;
  f.scenes = {scene};
  f.gltf = path;
  f.quiet = quiet;
  run_command("gltf", [&] {
    const StreamCapture said(std::cerr, quiet);
    return app::RenderCommand::run(f);
  });
}

// The figure page's 3D view of the scene's animation, as `toptrace figures` writes it for a
// video (figures/motion_viewer.hpp): NAME.viewer.js (the model in base64 and the HUD's numbers),
// viewer.js and three.js, read back, with the page's markup and style for one view.
py::dict view(const std::string& scene, const std::string& name) {
  ScratchDir scratch;
  std::vector<std::string> files;
  run_command("view", [&] {
    const scene::Scene s = scene::load_scene(scene);
    figures::check_viewer_library();
    const pipeline::SceneRenderer renderer(s, scene::animation_span(s));
    std::string summary;
    files = figures::write_motion_view(renderer, name, scratch.path(), summary);
    for (std::string& f : figures::write_viewer_scripts(scratch.path())) files.push_back(f);
    return 0;
  });
  py::dict scripts;
  for (const std::string& f : files)
    if (f.ends_with(".js")) scripts[py::str(f)] = py::str(read_text(scratch.path() / f));
  py::dict out;
  out["scripts"] = scripts;
  out["markup"] = figures::motion_viewer_markup(name);
  out["style"] = std::string(figures::figure_page_style());
  return out;
}

// `toptrace figures --scenes DIR -o OUT`: the files written, relative to OUT.
std::vector<std::string> figure_set(const std::string& scenes_dir, const std::string& out,
                                    bool quiet) {
  figures::FigureSetResult r;
  run_command("figures", [&] {
    r = figures::make_figure_set({scenes_dir, out, quiet});
    return r.interrupted ? app::kExitInterrupted : app::kExitSuccess;
  });
  return r.files;
}

// `toptrace hash --record LIB DIR...` / `--check LIB DIR... [--report OUT]`: (exit code, the
// lines it printed).
std::pair<int, std::string> hash(const std::string& mode, const std::string& library,
                                 const std::vector<std::string>& dirs, const std::string& report,
                                 bool exact, std::optional<int> threshold) {
  app::HashOptions o;
  o.images = dirs;
  if (mode == "record")
    o.record = library;
  else if (mode == "check")
    o.check = library;
  else
    throw InputError("hash: mode \"" + mode + "\", expected \"record\" or \"check\"");
  o.report = report;
  o.exact = exact;
  if (threshold) {
    o.threshold = *threshold;
    o.threshold_given = true;
  }
  std::ostringstream out;
  const int code = run_command("hash", [&] { return app::run_hash(o, out); });
  return {code, out.str()};
}

// The PNG as the program writes it (media::write_png): for the pytest plugin's stills.
void write_png(const std::string& path, const py::array_t<std::uint8_t, py::array::c_style>& rgb) {
  if (rgb.ndim() != 3 || (rgb.shape(2) != 3 && rgb.shape(2) != 4))
    throw InputError("write_png: expected an (H, W, 3) or (H, W, 4) uint8 array");
  const int h = static_cast<int>(rgb.shape(0)), w = static_cast<int>(rgb.shape(1));
  const int channels = static_cast<int>(rgb.shape(2));
  Image image(w, h);
  const std::uint8_t* in = rgb.data();
  for (std::size_t i = 0, n = static_cast<std::size_t>(w) * h; i < n; ++i) {
    for (int c = 0; c < 3; ++c) image.rgba[i * 4 + c] = in[i * channels + c];
    image.rgba[i * 4 + 3] = channels == 4 ? in[i * channels + 3] : 255;
  }
  const py::gil_scoped_release release;
  media::write_png(path, image);
}

py::array_t<std::uint8_t> read_png(const std::string& path) {
  const Image image = media::read_png(path);
  py::array_t<std::uint8_t> rgba({image.height, image.width, 4});
  std::copy(image.rgba.begin(), image.rgba.end(), rgba.mutable_data());
  return rgba;
}

}  // namespace
}  // namespace toptrace::python

PYBIND11_MODULE(_toptrace, m) {
  using namespace toptrace::python;
  m.doc() = "toptrace's commands, run in this process (the package toptrace wraps them)";
  toptrace::media::quiet_libav_log();
  static py::exception<toptrace::InputError> scene_error(m, "SceneError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const StoppedBySignal& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.message.c_str());
    } catch (const toptrace::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const toptrace::InputError& e) {
      scene_error(e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  m.attr("__version__") = toptrace::kVersion;
  m.def("check_file", &check_file, py::arg("path"));
  m.def("check_text", &check_text, py::arg("text"), py::arg("name"));
  m.def("simulate", &simulate, py::arg("scene"), py::arg("columns"), py::arg("dt"),
        py::arg("duration"), py::arg("quiet"));
  m.def("still", &still, py::arg("scene"), py::arg("at"), py::arg("size"), py::arg("quiet"));
  m.def("animation", &animation, py::arg("scene"), py::arg("path"), py::arg("fps"),
        py::arg("speed"), py::arg("duration"), py::arg("size"), py::arg("quiet"));
  m.def("gltf", &gltf, py::arg("scene"), py::arg("path"), py::arg("quiet"));
  m.def("view", &view, py::arg("scene"), py::arg("name"));
  m.def("figure_set", &figure_set, py::arg("scenes_dir"), py::arg("out"), py::arg("quiet"));
  m.def("hash", &hash, py::arg("mode"), py::arg("library"), py::arg("dirs"), py::arg("report"),
        py::arg("exact"), py::arg("threshold"));
  m.def("write_png", &write_png, py::arg("path"), py::arg("rgb"));
  m.def("read_png", &read_png, py::arg("path"));
}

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
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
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

// `toptrace simulate` with the flags given, its standard output into `sink` (the stream restored
// and cleared however the command ends), its stderr kept from the notebook when `quiet`.
int simulate_into(const app::SimulateFlags& f, std::streambuf* sink, bool quiet) {
  const StreamCapture said(std::cerr, quiet);
  std::streambuf* const old = std::cout.rdbuf(sink);
  try {
    const int code = app::SimulateCommand::run(f);
    std::cout.rdbuf(old);
    return code;
  } catch (...) {
    std::cout.rdbuf(old);
    std::cout.clear();
    throw;
  }
}

// Runs a command's work without the GIL, under an InterruptGuard; an exit code of 130, a signal
// seen or Interrupted becomes StoppedBySignal (KeyboardInterrupt in Python), saying what was
// kept: `kept`, or else the command's own words.
template <class Work>
int run_command(const char* what, Work&& work, const char* kept = nullptr) {
  int code = 0;
  std::optional<std::string> stopped;
  {
    const py::gil_scoped_release release;
    const InterruptGuard guard;
    const std::string prefix = std::string(what) + ": ";
    try {
      code = work();
    } catch (const Interrupted& e) {
      stopped =
          prefix + (kept ? std::string("interrupted by ") + interrupt_signal_name() + "; " + kept
                         : std::string(e.what()));
    }
    if (!stopped && (interrupted() || code == app::kExitInterrupted))
      stopped = prefix + "interrupted by " + interrupt_signal_name() + "; " +
                (kept ? kept : "every file written is complete");
  }
  if (stopped) throw StoppedBySignal{*stopped};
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

// The CSV `toptrace simulate` writes to stdout, read as it is written: the header's names, then
// each value (strtod of %.17g gives each double back exactly), with no text kept but one field.
class CsvReadingBuffer : public std::streambuf {
 public:
  std::vector<std::string> names;
  std::vector<double> values;

 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) take(static_cast<char>(c));
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* text, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i) take(text[i]);
    return n;
  }

 private:
  void take(char c) {
    if (c != ',' && c != '\n') {
      field_.push_back(c);
      return;
    }
    if (!header_done_) {
      names.push_back(field_);
      header_done_ = c == '\n';
    } else {
      char* end = nullptr;
      values.push_back(std::strtod(field_.c_str(), &end));
      if (field_.empty() || *end != '\0')
        throw RuntimeError("simulate's CSV: \"" + field_ + "\" is not a number");
    }
    field_.clear();
  }
  std::string field_;
  bool header_done_ = false;
};

// `toptrace simulate SCENE --columns .. --dt .. --duration`, its CSV on stdout read back as it
// is written: (the column names, the values, one row per sample). The array owns the values
// without a copy.
std::pair<std::vector<std::string>, py::array> simulate(const std::string& scene,
                                                        const std::optional<std::string>& columns,
                                                        const std::optional<double>& dt,
                                                        const std::optional<double>& duration,
                                                        bool quiet) {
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
  auto csv = std::make_unique<CsvReadingBuffer>();
  run_command(
      "simulate", [&] { return simulate_into(f, csv.get(), quiet); }, "no samples were returned");
  const std::size_t n_columns = csv->names.size();
  if (n_columns == 0 || csv->values.size() % n_columns != 0)
    throw RuntimeError("simulate's CSV: a short row");
  const std::vector<std::string> names = csv->names;
  auto values = std::make_unique<std::vector<double>>(std::move(csv->values));
  const auto rows = static_cast<py::ssize_t>(values->size() / n_columns);
  const double* data = values->data();
  const py::capsule owner(values.get(), [](void* v) {
    const std::unique_ptr<std::vector<double>> freed(static_cast<std::vector<double>*>(v));
  });
  values.release();  // the capsule owns it now
  return {names, py::array_t<double>({rows, static_cast<py::ssize_t>(n_columns)}, data, owner)};
}

// `toptrace simulate SCENE --events LIST --duration`, its CSV (t,event,observable,value) read
// back: one (t, event, observable, value) per event, in time order.
std::vector<std::tuple<double, std::string, std::string, double>> events(
    const std::string& scene, const std::string& list, const std::optional<double>& duration,
    bool quiet) {
  app::SimulateFlags f;
  f.scene = scene;
  f.events = list;
  f.events_given = true;
  if (duration) {
    f.duration = *duration;
    f.duration_given = true;
  }
  std::ostringstream csv;
  run_command(
      "events", [&] { return simulate_into(f, csv.rdbuf(), quiet); }, "no events were returned");
  std::vector<std::tuple<double, std::string, std::string, double>> out;
  std::istringstream in(csv.str());
  std::string line;
  if (!std::getline(in, line) || line != app::kEventColumns)
    throw RuntimeError("simulate --events: not its header: \"" + line + "\"");
  while (std::getline(in, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
    if (c == std::string::npos) throw RuntimeError("simulate --events: a short row: " + line);
    const auto number = [&](const std::string& field) {
      char* end = nullptr;
      const double x = std::strtod(field.c_str(), &end);
      if (field.empty() || *end != '\0')
        throw RuntimeError("simulate --events: \"" + field + "\" is not a number");
      return x;
    };
    out.emplace_back(number(line.substr(0, a)), line.substr(a + 1, b - a - 1),
                     line.substr(b + 1, c - b - 1), number(line.substr(c + 1)));
  }
  return out;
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

// `toptrace render SCENE --mp4 PATH [--fps F] [--speed X] [--duration S] [--length S]
// [--size WxH]`.
void animation(const std::string& scene, const std::string& path, std::optional<double> fps,
               std::optional<double> speed, const std::optional<std::string>& duration,
               const std::optional<std::string>& length, const std::optional<std::string>& size,
               bool quiet) {
  app::RenderFlags f;
  f.scenes = {scene};
  f.mp4 = path;
  f.fps = fps;
  f.speed = speed;
  if (duration) f.duration = *duration;
  if (length) f.length = *length;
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
    for (std::string& f : figures::write_viewer_scripts(
             scratch.path(), scratch.path() / figures::kViewerLibraryFolder))
      files.push_back(f);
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
  m.def("events", &events, py::arg("scene"), py::arg("rules"), py::arg("duration"),
        py::arg("quiet"));
  m.def("still", &still, py::arg("scene"), py::arg("at"), py::arg("size"), py::arg("quiet"));
  m.def("animation", &animation, py::arg("scene"), py::arg("path"), py::arg("fps"),
        py::arg("speed"), py::arg("duration"), py::arg("length"), py::arg("size"),
        py::arg("quiet"));
  m.def("gltf", &gltf, py::arg("scene"), py::arg("path"), py::arg("quiet"));
  m.def("view", &view, py::arg("scene"), py::arg("name"));
  m.def("figure_set", &figure_set, py::arg("scenes_dir"), py::arg("out"), py::arg("quiet"));
  m.def("hash", &hash, py::arg("mode"), py::arg("library"), py::arg("dirs"), py::arg("report"),
        py::arg("exact"), py::arg("threshold"));
  m.def("write_png", &write_png, py::arg("path"), py::arg("rgb"));
  m.def("read_png", &read_png, py::arg("path"));
}

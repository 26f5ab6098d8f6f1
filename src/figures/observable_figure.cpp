// Figures of kind series and phase: observables of the integrated motion, by name.
#include "figures/observable_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "figures/plots_2d.hpp"
#include "figures/run_record.hpp"
#include "physics/observable_registry.hpp"
#include "physics/sampling.hpp"
#include "plot/output.hpp"
#include "scene/scene_motion.hpp"
#include "util/atomic_file.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;
using physics::ObservableKind;
constexpr int kDefaultSamples = 1000;  // sample intervals over the duration without a dt

// How an observable is plotted: its axis label (plot markup) and unit, and the factor from SI.
struct Plotted {
  std::string name;
  std::string label;
  std::string unit;
  double scale = 1;
  bool log = false;  // a relative error spans decades
};

// The observable's axis label and unit as the registry gives them (physics::plotted_unit:
// degrees for angles, SI otherwise).
Plotted plotted(std::string_view name) {
  const physics::ObservableSpec& spec = physics::observable(name);
  const physics::UnitChoice unit = physics::plotted_unit(spec.kind);
  Plotted p{std::string(name), physics::axis_label(spec, unit), std::string(unit.name)};
  p.scale = unit.per_si;
  p.log = spec.kind == ObservableKind::Dimensionless;
  return p;
}

// One variant's run: the observables at each sample time, in the plotted units.
struct Run {
  std::string label;                         // its legend entry
  std::vector<std::vector<double>> columns;  // one per observable asked for, then t
};

double sample_interval(const scene::Scene& s) {
  return s.simulation.dt.value_or(s.simulation.duration / kDefaultSamples);
}

std::vector<double> sample_times(const scene::Scene& s) {
  const double dt = sample_interval(s), T = s.simulation.duration;
  std::vector<double> times;
  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (t > T * (1 + 1e-12)) break;
    times.push_back(std::min(t, T));
  }
  return times;
}

std::string curve_label(const FigureInput& in, std::size_t i) {
  if (i < in.def().labels.size()) return in.def().labels[i];
  if (i < in.def().variants.size()) return in.def().variants[i].values();
  return in.variants.size() == 1 ? "" : std::to_string(i + 1);
}

// Integrates every variant and reads `names` at its sample times (physics::ObservableReader on
// the integrator's dense output, as `toptrace simulate --columns` does).
std::vector<Run> read_runs(const FigureInput& in, const std::vector<std::string>& names) {
  std::vector<std::size_t> columns;
  for (const std::string& n : names) columns.push_back(*physics::find_observable(n));
  columns.push_back(*physics::find_observable("t"));
  std::vector<Plotted> units;
  for (const std::string& n : names) units.push_back(plotted(n));
  units.push_back(plotted("t"));
  std::vector<Run> runs;
  for (std::size_t v = 0; v < in.variants.size(); ++v) {
    const scene::Scene& s = in.variants[v];
    const physics::Model model = physics::make_model(s.body, s.gravity);
    const auto integrator = physics::make_integrator(model, s.initial, s.simulation.integrator);
    physics::ObservableReader reader(model, s.initial, columns);
    const std::vector<double> times = sample_times(s);
    const std::vector<physics::State> states = physics::sample_at(*integrator, times);
    Run run{curve_label(in, v), std::vector<std::vector<double>>(columns.size())};
    std::vector<double> row;
    for (std::size_t i = 0; i < states.size(); ++i) {
      reader.read(times[i], states[i], row);
      for (std::size_t c = 0; c < row.size(); ++c)
        run.columns[c].push_back(row[c] * units[c].scale);
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

// A curve of (x, y); on a log axis only the samples > 0, which it counts in `left_out`.
plot::Curve curve_of(const std::vector<double>& x, const std::vector<double>& y, bool x_log,
                     bool y_log, std::size_t& left_out) {
  plot::Curve c;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if ((x_log && !(x[i] > 0)) || (y_log && !(y[i] > 0))) {
      ++left_out;
      continue;
    }
    c.x.push_back(x[i]);
    c.y.push_back(y[i]);
  }
  return c;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct PanelData {
  std::string name;  // the CSV's panel column
  Plotted x, y;
  std::vector<plot::Curve> curves;
  std::size_t left_out = 0;
  // No sample is drawn: every value of a log axis is 0 (|E − E0|/|E0| of a motion that keeps
  // its energy to the last bit, a body at rest in equilibrium). Not the scene's fault, and no
  // test short of integrating tells it, so the panel is drawn empty over kEmptyLogDecades.
  bool nothing_drawn() const {
    return std::all_of(curves.begin(), curves.end(),
                       [](const plot::Curve& c) { return c.x.empty(); });
  }
};

// The decades of an empty log axis: around the rounding of a double (2.2e-16).
constexpr double kEmptyLogMin = 1e-17, kEmptyLogMax = 1e-14;

// The panels of a series (one per y, x = t) or of a phase portrait (one: y against x).
std::vector<PanelData> panel_data(const FigureInput& in) {
  const scene::FigureDef& def = in.def();
  const bool phase = def.kind == scene::FigureKind::Phase;
  std::vector<std::string> names = def.y;
  if (phase) names.insert(names.begin(), def.x);
  const std::vector<Run> runs = read_runs(in, names);
  std::vector<PanelData> panels;
  const std::size_t t_column = names.size();
  for (std::size_t p = 0; p < (phase ? 1 : def.y.size()); ++p) {
    PanelData d{phase ? def.y[0] + "(" + def.x + ")" : def.y[p],
                plotted(phase ? def.x : "t"),
                plotted(def.y[p]),
                {},
                0};
    for (const Run& r : runs) {
      const std::vector<double>& x = phase ? r.columns[0] : r.columns[t_column];
      const std::vector<double>& y = r.columns[phase ? 1 : p];
      plot::Curve c = curve_of(x, y, d.x.log, d.y.log, d.left_out);
      c.legend = r.label;
      c.style.width_pt = 1.0;
      d.curves.push_back(std::move(c));
    }
    panels.push_back(std::move(d));
  }
  return panels;
}

plot::Panel observable_panel(const PanelData& d, const FigureInput& in, std::size_t i, bool last) {
  plot::Panel p;
  p.title = in.title(i, "");
  p.x.label = last ? d.x.label : "";
  p.x.log = d.x.log;
  p.x.tick_labels = last;
  p.y.label = d.y.label;
  p.y.log = d.y.log;
  p.grid = true;
  p.curves = d.curves;
  p.legend.place =
      in.variants.size() > 1 && i == 0 ? plot::LegendPlace::Free : plot::LegendPlace::None;
  return p;
}

plot::Figure observable_plot(const std::vector<PanelData>& data, const FigureInput& in) {
  plot::Figure f;
  f.width_pt = 430;
  f.rows = static_cast<int>(data.size());
  f.height_pt = std::round(data.size() == 1 ? 280 : 60 + 110 * static_cast<double>(data.size()));
  for (std::size_t i = 0; i < data.size(); ++i) {
    plot::Panel p = observable_panel(data[i], in, i, i + 1 == data.size());
    if (in.def().kind == scene::FigureKind::Series) {  // the time axis, shared
      p.x.min = 0.0;
      p.x.max = in.scene.simulation.duration;
    } else {  // where each curve starts; a margin on both axes, so no orbit meets the frame
      p.x.margin = p.y.margin;
      for (std::size_t c = 0; c < data[i].curves.size(); ++c)
        if (!data[i].curves[c].x.empty())
          p.markers.push_back({.x = data[i].curves[c].x.front(),
                               .y = data[i].curves[c].y.front(),
                               .color = plot::palette(c),
                               .size_pt = 4.0,
                               .legend = c == 0 ? "t = 0" : ""});
      if (p.markers.size() > 0 && p.legend.place == plot::LegendPlace::None)
        p.legend.place = plot::LegendPlace::Free;
    }
    if (data[i].nothing_drawn())
      for (plot::Axis* a : {&p.x, &p.y})
        if (a->log && !a->min && !a->max) {
          a->min = kEmptyLogMin;
          a->max = kEmptyLogMax;
        }
    f.panels.push_back(std::move(p));
  }
  apply_plot_keys(in.def(), f);
  return f;
}

FigureRecord make_observable_figure(const FigureInput& in, const fs::path& dir) {
  FigureRecord r;
  r.name = in.def().name;
  const std::vector<PanelData> data = panel_data(in);
  const plot::Figure figure = observable_plot(data, in);
  const plot::WriteOptions options = plot_write_options(in.def(), dir);
  for (const auto& path : plot::write_figure(figure, dir / r.name, kPlotFormats, options))
    r.files.push_back(path.filename().string());
  const std::string csv = r.name + ".csv";
  write_file_atomically(dir / csv, dir, [&](std::ostream& out) {
    out << "panel,curve,x,y\n";
    for (const PanelData& d : data)
      for (const plot::Curve& c : d.curves)
        for (std::size_t i = 0; i < c.x.size(); ++i)
          out << fmt::format("{},{},{:.17g},{:.17g}\n", csv_field(d.name), csv_field(c.legend),
                             c.x[i], c.y[i]);
  });
  r.files.push_back(csv);
  for (const PanelData& d : data) {
    r.axes.push_back({d.name, d.x.name, d.x.unit, d.y.name, d.y.unit, d.x.log, d.y.log});
    if (d.left_out > 0 && d.nothing_drawn())
      r.notes.push_back(fmt::format(
          "{}: every sample is 0 (the energy is kept to the last bit: a body at rest in "
          "equilibrium stays as it is), so the log axis is drawn empty, over {:g} … {:g}.",
          d.name, kEmptyLogMin, kEmptyLogMax));
    else if (d.left_out > 0)
      r.notes.push_back(fmt::format(
          "{}: the log axis shows values > 0 only; {} of its samples are not drawn (|E − E0|/|E0| "
          "is 0 at t = 0 by definition), nor written to {}.",
          d.name, d.left_out, csv));
  }
  record_drawn(figure, options, r.axes);
  for (std::size_t v = 0; v < in.variants.size(); ++v) {
    const scene::Scene& s = in.variants[v];
    const physics::Trajectory trajectory = scene::trajectory_for_pictures(s, s.simulation.duration);
    r.runs.push_back(make_run_record(curve_label(in, v).empty() ? s.title : curve_label(in, v), s,
                                     trajectory, s.simulation.duration));
  }
  return r;
}

}  // namespace

plot::Figure series_plot(const FigureInput& in) {
  return observable_plot(panel_data(in), in);
}

FigureRecord make_series(const FigureInput& in, const fs::path& dir) {
  return make_observable_figure(in, dir);
}

plot::Figure phase_plot(const FigureInput& in) {
  return observable_plot(panel_data(in), in);
}

FigureRecord make_phase(const FigureInput& in, const fs::path& dir) {
  return make_observable_figure(in, dir);
}

}  // namespace toptrace::figures

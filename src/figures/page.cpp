#include "figures/page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <compare>

#include "figures/figure_kinds.hpp"
#include "figures/table1_text.hpp"
#include "physics/observable_registry.hpp"
#include "toptrace/version.hpp"
#include "util/html.hpp"
#include "util/html_page.hpp"
#include "util/markup_html.hpp"

namespace toptrace::figures {
namespace {

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #1a1a1a;
       max-width: 1060px; margin: 2em auto; padding: 0 1em; line-height: 1.5; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 2.2em; border-bottom: 1px solid #ddd; }
figure { margin: 1em 0; } figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-style: italic; margin-top: .4em; }
video { max-width: 100%; background: #000; }
table { border-collapse: collapse; font-size: .85em; margin: .6em 0; }
th, td { border: 1px solid #ccc; padding: .25em .5em; text-align: right; }
th { background: #f4f4f4; }
td.flagged { background: #ffd8a8; font-weight: bold; }
.flag { color: #b35c00; }
.files a { margin-right: .8em; }
.note { color: #444; }
nav a { margin-right: 1em; }
.motion-viewer .mv-stage { position: relative; }
.motion-viewer canvas { display: block; width: 100%; border: 1px solid #ddd; touch-action: none; }
.mv-labels { position: absolute; left: 0; top: 0; right: 0; bottom: 0; pointer-events: none;
             overflow: hidden; }
.mv-label { position: absolute; left: 0; top: 0; font-size: 13px; color: #111; }
.mv-hud { position: absolute; left: 8px; top: 8px; margin: 0; border-collapse: collapse;
          font-size: 12px; background: rgba(247, 247, 247, .82); pointer-events: none; }
.mv-hud td { border: none; padding: 0 .25em; line-height: 1.35; text-align: left; }
.mv-hud td.v { text-align: right; font-variant-numeric: tabular-nums; }
.video-pair { display: flex; flex-wrap: wrap; gap: 0 1.2em; align-items: flex-start; }
.video-pair > figure { flex: 1 1 460px; max-width: 520px; }
.mv-message { position: absolute; left: 1em; bottom: .5em; margin: 0; color: #8a4b00; }
.mv-controls { display: flex; flex-wrap: wrap; gap: .4em .9em; align-items: center;
               margin: .4em 0; font-size: .9em; }
.mv-controls input[type=range] { width: 16em; vertical-align: middle; }
)";

// The 3D view of a video (viewer.js fills it from NAME.viewer.js).
constexpr const char* kViewer = R"(<figure class="motion-viewer" data-model="{0}">
<div class="mv-stage"><canvas class="mv-canvas" width="640" height="360"></canvas>
<div class="mv-labels"></div>
<table class="mv-hud">{1}</table>
<p class="mv-message">Loading the 3D view (it needs JavaScript and WebGL)…</p></div>
<div class="mv-controls"><button type="button" class="mv-play">Play</button>
<label>t (simulated s) <input type="range" class="mv-time" min="0" max="1" step="any" value="0"></label>
<label>speed (simulated s per s) <select class="mv-speed"></select></label>
<button type="button" class="mv-reset">Reset view</button>
<button type="button" class="mv-down-k">Look down k</button></div>
<figcaption>The same motion in 3D ({0}.glb): drag to turn it (touch: one finger), wheel or pinch
to zoom, right-drag or two fingers to pan; the slider is simulated time, and the HUD shows the
numbers at the time shown. {0}.glb opens in Blender and any glTF viewer.</figcaption></figure>
)";

// The rows of the 3D view's HUD (viewer.js fills each data-hud cell from NAME.viewer.js): t, θ,
// φ̇, ψ̇ by their registry names, symbols and units (the HUD's default units; viewer.js writes the
// scene's [view.hud] units, the data's rate_unit, into the rates' unit cells: motion_viewer.cpp).
std::string viewer_hud_rows() {
  std::string rows;
  for (const std::string_view name : {"t", "theta", "phi_dot", "psi_dot"}) {
    const physics::ObservableSpec& spec = physics::observable(name);
    std::string_view unit = physics::shown_unit(spec.kind, physics::kDefaultHudRateUnit).suffix;
    if (unit.starts_with(' ')) unit.remove_prefix(1);
    rows += fmt::format(
        "{}<tr><td{}>{}</td><td>=</td><td class=\"v\" data-hud=\"{}\"></td><td>{}</td></tr>",
        rows.empty() ? "" : "\n",
        // viewer.js writes the traced axis' symbol (θ(R₂)) into the θ cell
        spec.name == "theta" ? " data-hud-symbol=\"theta\"" : "",
        html_escape(physics::plain_symbol(spec.symbol)), name, html_escape(std::string(unit)));
  }
  return rows;
}

// Where a figure goes on the page: the ones figures.toml's order lists, as listed; then the
// other pictures, the Data kinds and the videos, each group by name.
struct PagePlace {
  std::size_t listed;  // its index in order, or past the end
  PageRole role;
  std::string_view name;
  auto operator<=>(const PagePlace&) const = default;
};

std::size_t listed_index(const scene::FigureSetFile& set, std::string_view name) {
  for (std::size_t i = 0; i < set.order.size(); ++i)
    if (set.order[i].name == name) return i;
  return set.order.size();
}

PageRole role_of(const FigureRecord& f) {
  return figure_kind_drawer(f.kind).role;
}

// |ΔΩ3| is a drift only where Ω3 is an integral (hb16); elsewhere Ω3 moves as it should.
std::string omega3_cell(const physics::InvariantDrift& d) {
  if (d.omega3_invariant) return fmt::format("<td>{:.1e}</td>", d.omega3_abs);
  return fmt::format(
      "<td class=\"note\" title=\"Ω3 moved by up to {:.3g} rad/s, as this body's motion "
      "makes it\">not an invariant of this body</td>",
      d.omega3_abs);
}

// θ1 … θ2 of the traced axis, which axis and where they come from (said under the table).
std::string bounds_cell(const RunRecord& r) {
  return fmt::format("<td>{:.4f}° … {:.4f}° <small>({}, {})</small></td>", r.theta_bounds_deg[0],
                     r.theta_bounds_deg[1], html_escape(r.traced_axis),
                     r.bounds_from_cubic ? "cubic" : "integrated");
}

std::string bounds_note(const std::vector<RunRecord>& runs) {
  bool cubic = false, integrated = false;
  for (const RunRecord& r : runs) (r.bounds_from_cubic ? cubic : integrated) = true;
  std::string note =
      "<p class=\"note\">θ<sub>1</sub> … θ<sub>2</sub>: the circles about k between which the "
      "traced axis moves;";
  if (cubic)
    note +=
        " “cubic”: the roots in [−1, 1] of the cubic in cos θ that E, m<sub>ψ</sub> and "
        "m<sub>φ</sub> give (a Lagrange top’s R3);";
  if (integrated) note += " “integrated”: the extremes of the integrated motion;";
  note.back() = '.';
  return note + "</p>\n";
}

std::string drift_table(const std::vector<RunRecord>& runs) {
  if (runs.empty()) return "";
  std::string out =
      "<table class=\"drift\"><thead><tr><th>run</th><th>integrator</th><th>simulated (s)</th>"
      "<th>|ΔE|/E</th><th>|Δ(k, m)|</th><th>|Δ|K||</th><th>‖RᵀR − 1‖</th><th>|ΔΩ<sub>3</sub>|"
      "</th><th>θ<sub>1</sub> … θ<sub>2</sub></th></tr></thead><tbody>\n";
  for (const RunRecord& r : runs)
    out += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{:.4g}</td><td>{:.1e}</td><td>{:.1e}</td><td>{:.1e}</td>"
        "<td>{:.1e}</td>{}{}</tr>\n",
        r.title_is_markup ? markup_to_html(r.title) : html_escape(r.title),
        html_escape(r.integrator), r.duration, r.drift.energy_rel, r.drift.k_dot_m_abs,
        r.drift.K_norm_abs, r.drift.orthogonality, omega3_cell(r.drift), bounds_cell(r));
  return out + "</tbody></table>\n" + bounds_note(runs);
}

std::string files_line(const FigureRecord& f) {
  std::string out = "<p class=\"files\">Files: ";
  for (const std::string& file : f.files)
    out += fmt::format("<a href=\"{0}\">{0}</a>", html_escape(file));
  return out + "</p>\n";
}

std::string heading(const FigureRecord& f) {
  if (role_of(f) == PageRole::Video) return "Video: " + html_escape(f.name);
  if (role_of(f) == PageRole::Data)
    return html_escape(std::string(figure_kind_drawer(f.kind).heading));
  return fmt::format("Fig. “{}” <small>({})</small>", html_escape(f.label), html_escape(f.name));
}

// What introduces a caption: the source it is quoted from, else the scene file's own.
std::string caption_intro(const scene::FigureSetFile& set) {
  return set.source ? "<cite>" + html_escape(*set.source) + "</cite>:" : "Caption:";
}

std::string section(const FigureRecord& f, const scene::FigureSetFile& set) {
  std::string out =
      fmt::format("<section id=\"{}\">\n<h2>{}</h2>\n", html_escape(f.name), heading(f));
  const std::string& first = f.files.front();
  if (role_of(f) == PageRole::Video) {
    out += fmt::format(
        "<div class=\"video-pair\"><figure><video controls preload=\"metadata\" width=\"640\" "
        "src=\"{0}\"></video><figcaption>{1}</figcaption></figure>\n",
        html_escape(first), html_escape(f.caption));
    out += fmt::format(kViewer, html_escape(f.name), viewer_hud_rows()) + "</div>\n";
  } else if (role_of(f) == PageRole::Picture) {
    out += fmt::format(
        "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><figcaption>{2} "
        "“{1}”</figcaption></figure>\n",
        html_escape(first), html_escape(f.caption), caption_intro(set));
  }
  out += "<p>" + html_escape(f.shows) + "</p>\n";
  for (const std::string& note : f.notes)
    out += "<p class=\"note\">" + html_escape(note) + "</p>\n";
  out += files_line(f) + drift_table(f.runs);
  return out + "</section>\n";
}

std::string table1_section(const std::vector<physics::Table1Row>& rows) {
  return "<section id=\"table1\">\n<h2>Table 1 <small>(table1.md, table1.csv, table1.json)"
         "</small></h2>\n<p>Maximum deviation and precession rates of the awakened cone of (an17) "
         "with θ̇<sub>0</sub> = 0.2 rad/s, ψ̇<sub>0</sub> = 2πn: the closed forms (an9, an10, an16, "
         "an19) beside the integration of (hb8, hb9) — θ<sub>max</sub>, φ̇(θ<sub>max</sub>) and "
         "its time at the first maximum of the angle between R3 and k (an event of the "
         "integration), φ̇<sub>0</sub> as the limit t → 0+ of the integrated φ̇(t) — and the "
         "paper’s printed values. <span class=\"flag\">Highlighted</span>: a printed value that "
         "differs from the computed one by more than half a unit of its last printed digit "
         "(hover for the numbers).</p>\n" +
         table1_html(rows) +
         "<p class=\"files\">Files: <a href=\"table1.md\">table1.md</a><a "
         "href=\"table1.csv\">table1.csv</a><a href=\"table1.json\">table1.json</a></p>\n"
         "</section>\n";
}

}  // namespace

std::string figure_set_page(const std::vector<FigureRecord>& figures,
                            const std::vector<physics::Table1Row>& table1, const PageInfo& info) {
  const scene::FigureSetFile& set = info.set;
  auto place = [&](const FigureRecord& f) {
    const std::size_t listed = listed_index(set, f.name);
    return PagePlace{listed, listed < set.order.size() ? PageRole::Picture : role_of(f),
                     listed < set.order.size() ? std::string_view() : std::string_view(f.name)};
  };
  std::vector<const FigureRecord*> order;
  for (const FigureRecord& f : figures) order.push_back(&f);
  std::stable_sort(order.begin(), order.end(), [&](const FigureRecord* a, const FigureRecord* b) {
    return place(*a) < place(*b);
  });
  std::string nav = "<nav>";
  for (const FigureRecord* f : order)
    nav += fmt::format("<a href=\"#{0}\">{0}</a>", html_escape(f->name));
  if (set.table1) nav += "<a href=\"#table1\">table1</a>";
  nav += "</nav>\n";

  // Table 1 where the order lists it, else after the figures (before the data and videos).
  const std::size_t table_listed = listed_index(set, "table1");
  const PagePlace table_place = table_listed < set.order.size()
                                    ? PagePlace{table_listed, PageRole::Picture, ""}
                                    : PagePlace{set.order.size(), PageRole::Data, ""};
  std::string body;
  bool table_done = !set.table1;
  for (const FigureRecord* f : order) {
    if (!table_done && table_place < place(*f)) {
      body += table1_section(table1);
      table_done = true;
    }
    body += section(*f, set);
  }
  if (!table_done) body += table1_section(table1);
  // The 3D views' scripts, classic ones (a page opened from file:// may not load modules).
  std::string scripts;
  for (const FigureRecord* f : order)
    if (role_of(*f) == PageRole::Video)
      scripts += fmt::format("<script src=\"{}.viewer.js\"></script>\n", html_escape(f->name));
  if (!scripts.empty())
    scripts =
        "<script src=\"three/three.min.js\"></script>\n<script "
        "src=\"three/GLTFLoader.js\"></script>\n<script "
        "src=\"three/OrbitControls.js\"></script>\n" +
        scripts + "<script src=\"viewer.js\"></script>\n";

  const std::string title =
      set.title ? *set.title : "The figures of the scene files in " + info.scenes_dir + "/";
  const std::string about =
      set.intro ? html_escape(*set.intro) + " "
      : set.path.empty()
          ? "These figures are the folder’s own: it has no figures.toml naming a source they "
            "reproduce. "
          : "";
  return html_page(
      {title + " — toptrace", title, kStyle,
       fmt::format("<p>Regenerated by toptrace {} from the scene files in <code>{}/</code> with "
                   "<code>toptrace figures</code>. {}Each figure’s data is beside it (CSV); the 2D "
                   "figures are also PDF and SVG.</p>\n{}{}<p class=\"note\">figures.json lists "
                   "every file and the numbers each figure marks.</p>\n{}",
                   kVersion, html_escape(info.scenes_dir), about, nav, body, scripts)});
}

std::string motion_viewer_markup(const std::string& name) {
  return fmt::format(kViewer, html_escape(name), viewer_hud_rows());
}

std::string_view figure_page_style() {
  return kStyle;
}

}  // namespace toptrace::figures

#pragma once
// A scene file, parsed and validated: the body, gravity, initial state, how to integrate, and how
// to draw it and what to write. Plain data; nothing downstream re-validates. toml++ stays in the
// .cpp files.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "physics/body.hpp"
#include "physics/closed_forms.hpp"
#include "physics/integrator.hpp"
#include "physics/state.hpp"
#include "scene/figure_kinds.hpp"
#include "scene/render_settings.hpp"
#include "scene/scene_variant.hpp"

namespace toptrace::scene {

// [initial]: how R(0) and Ω(0) were given.
enum class Motion {
  Custom,      // omega = [..] given directly
  Sleeping,    // motion = "sleeping"   (an1–an4)
  Awakened,    // motion = "awakened"   (an5–an19)
  Horizontal,  // motion = "horizontal" (an20–an24)
  Inclined,    // motion = "inclined"   (an26–an39)
  Euler,       // motion = "euler": the textbook start, Euler angles and their rates (ss7.1)
};
// The motions a scene may name (motion = "..."), and their names, in the order users see them.
inline constexpr std::array kPresetMotions = {Motion::Sleeping, Motion::Awakened,
                                              Motion::Horizontal, Motion::Inclined, Motion::Euler};
inline constexpr std::array<std::string_view, kPresetMotions.size()> kPresetNames = {
    "sleeping", "awakened", "horizontal", "inclined", "euler"};
std::string_view motion_name(Motion m);  // "custom", or the motion's name

// The paper's closed form behind a preset, with its parameters in SI (empty for Custom).
using ClosedForm = std::variant<std::monostate, physics::SleepingTop, physics::AwakenedTop,
                                physics::HorizontalTop, physics::InclinedTop>;

// [simulation].
struct Simulation {
  double duration = 0;                    // s, in options::kDuration
  physics::IntegratorOptions integrator;  // method, tolerance, step, max_step, order
  std::optional<double> dt;               // s, sample interval for `toptrace simulate`
};

// |‖k‖ − 1| accepted in [gravity].k (then k is normalised).
inline constexpr double kUnitTolerance = 1e-6;

// [figure]: what the figure set (`toptrace figures`) makes of this scene. The keys a kind takes
// are its FigureKindSpec's (scene/figure_kinds.hpp); the others stay empty.
// [figure] legend: where a 2D figure puts the legend of a panel that has one.
enum class FigureLegend {
  Auto,     // an inside corner or edge middle that covers no data; outside where none is free
  Outside,  // beside the plot (below it on a wide figure)
  None,     // no legend
  UpperLeft,
  UpperRight,
  LowerLeft,
  LowerRight,
};

// An axis' limits as [figure] xlim / ylim give them, in the plotted units (deg, rad/s, s, J).
struct AxisLimits {
  double lo = 0;
  double hi = 1;
};

struct FigureDef {
  using Kind = FigureKind;
  Kind kind = Kind::TracePanels;
  std::string name;                    // the files' stem in the figure set folder: [a-z0-9-]+,
                                       // at most kMaxFigureName characters
  std::optional<double> at;            // the stills' time, s; none: the duration, or for an
                                       // awakened top the time of θmax (an16)
  int columns = 0;                     // panels per row (0: all in one row)
  std::vector<std::string> titles;     // one per panel, or empty (the figure names them)
  std::vector<SceneVariant> variants;  // [figure.vary]: one per panel or curve; empty: this scene
  std::vector<std::string> y;          // series: observables, one panel each; phase: one
  std::string x;                       // phase: the observable along x
  std::vector<std::string> labels;     // one per curve (variant), or empty: the varied values
  // 2D kinds (series, phase, potential, frequency) only:
  std::optional<FigureLegend> legend;  // none: the kind's own place (Auto, potential: Outside)
  std::vector<AxisLimits> xlim, ylim;  // empty: from the data; one: every panel; else per panel
  std::optional<double> width_pt;      // print width, points (the PDF page); none: the kind's
  std::optional<double> dpi;           // the PNG's pixels per inch; none: 300
  std::optional<double> font_pt;       // axis labels, points (ticks, legend 0.9 of it); none: 9
};
// The limits of [figure] width (1 to 20 in), dpi and font_size, and the PNG's widest side.
inline constexpr double kMinFigureWidthPt = 72, kMaxFigureWidthPt = 1440;
inline constexpr double kMinFigureDpi = 72, kMaxFigureDpi = 1200;
inline constexpr double kMinFigureFontPt = 4, kMaxFigureFontPt = 24;
inline constexpr double kMaxFigurePixels = 12000;
// The longest figure name: its files (<name>.png, .csv, ..., with a temporary suffix while
// written) stay far inside a file system's 255 bytes.
inline constexpr std::size_t kMaxFigureName = 100;

// [body].cone as written, SI: pictures draw the cone with these proportions.
struct ConeShape {
  double mass = 0;    // kg
  double height = 0;  // m, vertex to base
  double radius = 0;  // m, base radius
};

struct Scene {
  std::filesystem::path source;  // the file it came from (or the name given to parse_scene)
  std::string title;             // `title`, default: the file's stem
  physics::BodyDef body;         // inertia about the fixed point, mass, centre of mass (body axes)
  physics::Gravity gravity;      // a and the unit vector k
  physics::State initial;        // R(0) (1 but for motion = "euler") and Ω(0), body axes
  Motion motion = Motion::Custom;
  ClosedForm closed_form;  // the preset's closed form and parameters, when motion ≠ Custom
  Simulation simulation;
  std::optional<ConeShape> cone;    // when the body was given as cone = {..}
  RenderSettings rendering;         // [view.*], [render], [animation], [[output]]
  std::optional<FigureDef> figure;  // [figure], for the paper's figure set
};

// Reads and validates a scene file. Throws InputError naming file:line:column, key, found and
// expected; an unreadable file is an InputError too. With a variant, its keys are set first.
Scene load_scene(const std::filesystem::path& path, const SceneVariant& variant = {});
// The same for text already in memory; `source_name` stands for the file in messages.
Scene parse_scene(std::string_view text, std::string_view source_name,
                  const SceneVariant& variant = {});
// Each of scene.figure's variants read from the scene's file (the scene itself when it has
// none): what a figure draws, every panel validated like a scene of its own, then the lot by
// its kind (FigureKindSpec::check_variants).
std::vector<Scene> load_figure_variants(const Scene& scene);
// The same from the scene's text in memory (what parse_scene read it from).
std::vector<Scene> parse_figure_variants(const Scene& scene, std::string_view text);

}  // namespace toptrace::scene

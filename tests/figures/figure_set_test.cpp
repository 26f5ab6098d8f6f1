// The figure set as `toptrace figures` wrote it (the fixture test figure_set.generate): the
// files it must write, and the numbers behind every figure against the paper's formulas
// computed here independently (paper_top.hpp), against Table 1's integration, or against the
// geometry each motion must keep.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>

#include "figure_set_files.hpp"
#include "gltf_validator.hpp"
#include "mp4_probe.hpp"
#include "paper_top.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;
using testing::Awakened;
using testing::Cone;
using testing::mark;
using testing::read_csv;
using testing::read_json;
using testing::set_dir;
constexpr double kDeg = 180 / std::numbers::pi;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FigureSet, WritesExactlyTheNamedFilesAndTheirData) {
  const std::set<std::string> named = {"fig-heavy.png",
                                       "fig-heavy.pdf",
                                       "fig-heavy.svg",
                                       "fig-potential.png",
                                       "fig-potential.pdf",
                                       "fig-potential.svg",
                                       "fig-potential.csv",
                                       "table1.md",
                                       "table1.csv",
                                       "table1.json",
                                       "fig-awakened.png",
                                       "fig-awakened.pdf",
                                       "fig-awakened.svg",
                                       "fig-horizontal.png",
                                       "fig-horizontal.pdf",
                                       "fig-horizontal.svg",
                                       "fig-inclined.png",
                                       "fig-inclined.pdf",
                                       "fig-inclined.svg",
                                       "fig-frequency-a.png",
                                       "fig-frequency-a.pdf",
                                       "fig-frequency-a.svg",
                                       "fig-frequency-a.csv",
                                       "fig-frequency-b.png",
                                       "fig-frequency-b.pdf",
                                       "fig-frequency-b.svg",
                                       "fig-frequency-b.csv",
                                       "fig-frequency-cases.png",
                                       "fig-frequency-cases.pdf",
                                       "fig-frequency-cases.svg",
                                       "awakened.mp4",
                                       "sleeping.mp4",
                                       "horizontal.mp4",
                                       "inclined.mp4",
                                       "equivalence.json",
                                       "index.html",
                                       "awakened.glb",
                                       "sleeping.glb",
                                       "horizontal.glb",
                                       "inclined.glb",
                                       "awakened.viewer.js",
                                       "sleeping.viewer.js",
                                       "horizontal.viewer.js",
                                       "inclined.viewer.js",
                                       "viewer.js",
                                       "three"};
  // Beside them: data of the other figures and the manifest, nothing else (no temporaries).
  const std::set<std::string> data = {
      "fig-heavy.csv",           "fig-awakened.csv", "fig-horizontal.csv", "fig-inclined.csv",
      "fig-frequency-cases.csv", "figures.json",     ".toptrace-figures"};
  std::set<std::string> found;
  for (const auto& e : fs::directory_iterator(set_dir())) found.insert(e.path().filename());
  for (const std::string& name : named) EXPECT_TRUE(found.count(name)) << "missing " << name;
  for (const std::string& name : found)
    EXPECT_TRUE(named.count(name) || data.count(name)) << "unexpected " << name;
  for (const std::string& name : found) {
    if (fs::is_directory(set_dir() / name)) continue;
    EXPECT_GT(fs::file_size(set_dir() / name), 80u) << name;
  }
  // three.js for the 3D views, as Debian ships it, with its licence.
  std::set<std::string> three;
  for (const auto& e : fs::directory_iterator(set_dir() / "three"))
    three.insert(e.path().filename());
  EXPECT_EQ(three, (std::set<std::string>{"three.min.js", "GLTFLoader.js", "OrbitControls.js",
                                          "LICENSE", ".toptrace-figures"}));
  EXPECT_EQ(slurp(set_dir() / "three" / "three.min.js"),
            slurp("/usr/share/javascript/three/three.min.js"));
  EXPECT_NE(slurp(set_dir() / "three" / "LICENSE").find("MIT"), std::string::npos);
}

// The shipped 3D figures as vector pages (issue 31): each PDF's page is its PNG at 0.75 pt a
// pixel, its panel tags are text, and its SVG's lines are paths over one raster.
std::string tool_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  pclose(pipe);
  return out;
}

TEST(FigureSet, ThreeDFiguresHaveVectorPagesOfTheirPngsSize) {
  for (const std::string name : {"fig-heavy", "fig-awakened", "fig-horizontal", "fig-inclined"}) {
    const std::string png = slurp(set_dir() / (name + ".png"));
    ASSERT_GT(png.size(), 24u) << name;
    const auto be32 = [&](std::size_t at) {
      std::uint32_t v = 0;
      for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
      return v;
    };
    const std::string pdf = (set_dir() / (name + ".pdf")).string();
    const std::string info = tool_output("pdfinfo '" + pdf + "'");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(info, m, std::regex("Page size: +([0-9.]+) x ([0-9.]+) pts")))
        << name << ": " << info;
    EXPECT_NEAR(std::stod(m[1]), 0.75 * be32(16), 0.01) << name;
    EXPECT_NEAR(std::stod(m[2]), 0.75 * be32(20), 0.01) << name;
    const std::string text = tool_output("pdftotext '" + pdf + "' -");
    EXPECT_NE(text.find("k"), std::string::npos) << name << ": " << text;  // the arrow's label
    if (name == "fig-heavy" || name == "fig-awakened") {
      EXPECT_NE(text.find("(a)"), std::string::npos) << name << ": " << text;
    }
    const std::string svg = slurp(set_dir() / (name + ".svg"));
    EXPECT_NE(svg.find("<image"), std::string::npos) << name;
    EXPECT_GT(std::count(svg.begin(), svg.end(), 'L'), 100) << name;
  }
}

// What the set planned before drawing is what it wrote (make_figure_set refuses a set whose
// drawers wrote other files): every file in the folder but the records is in figures.json's
// "files", and each folder's record (.toptrace-figures) holds exactly the files there.
void expect_set_is_its_record(const fs::path& dir) {
  const nlohmann::json manifest = read_json(dir / "figures.json");
  std::set<std::string> listed, on_disk;
  std::map<std::string, std::set<std::string>> by_folder;  // "" or "three": the names there
  for (const nlohmann::json& f : manifest.at("files")) {
    const std::string path = f.get<std::string>();
    EXPECT_TRUE(listed.insert(path).second) << path << " twice";
    const std::size_t slash = path.find('/');
    if (slash == std::string::npos)
      by_folder[""].insert(path);
    else
      by_folder[path.substr(0, slash)].insert(path.substr(slash + 1));
  }
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_directory()) continue;
    const std::string path = e.path().lexically_relative(dir).generic_string();
    if (e.path().filename() != ".toptrace-figures") on_disk.insert(path);
  }
  EXPECT_EQ(on_disk, listed) << dir;
  for (const auto& [folder, names] : by_folder) {
    const nlohmann::json record = read_json(dir / folder / ".toptrace-figures");
    std::set<std::string> recorded;
    for (const nlohmann::json& n : record.at("files")) recorded.insert(n.get<std::string>());
    EXPECT_EQ(recorded, names) << folder;
  }
}

TEST(FigureSet, WroteWhatItPlannedAndRecordedExactlyThat) {
  expect_set_is_its_record(set_dir());
}

// Each video's motion in 3D: a .glb the Khronos glTF Validator passes (0 errors, 0 warnings),
// and the page's copy of it in NAME.viewer.js the same bytes, with one HUD sample per frame of
// the video.
TEST(FigureSet, EveryVideoHasItsMotionAsGltfForThePage) {
  if (const std::string why = toptrace::testing::why_no_gltf_validator(); !why.empty())
    GTEST_SKIP() << why << "; the figure set's glTF files were not validated";
  std::vector<fs::path> files;
  for (const char* name : {"awakened", "sleeping", "horizontal", "inclined"})
    files.push_back(set_dir() / (std::string(name) + ".glb"));
  for (const toptrace::testing::GltfReport& r : toptrace::testing::validate_gltf(files)) {
    EXPECT_EQ(r.errors, 0) << r.file << ":\n" << r.messages;
    EXPECT_EQ(r.warnings, 0) << r.file << ":\n" << r.messages;
  }
  for (const fs::path& glb : files) {
    const std::string script = slurp(fs::path(glb).replace_extension(".viewer.js"));
    const std::size_t open = script.find(" = {"), close = script.rfind("};");
    ASSERT_NE(open, std::string::npos) << glb;
    const nlohmann::json data =
        nlohmann::json::parse(script.substr(open + 3, close + 1 - open - 3));
    const std::string bytes = testing::base64_decode(data.at("glb"));
    EXPECT_EQ(bytes, slurp(glb)) << glb;
    const std::size_t frames = data.at("hud").at("t").size();
    const nlohmann::json figure =
        testing::figure_entry(testing::read_json(set_dir() / "figures.json"), glb.stem().string());
    EXPECT_EQ(static_cast<double>(frames), testing::mark(figure, "", "frames")) << glb;
    for (const char* q : {"theta_deg", "phi_dot_rev_s", "psi_dot_rev_s"})
      EXPECT_EQ(data.at("hud").at(q).size(), frames) << glb << " " << q;
  }
}

// Fig. PotE: the CSV's U_eff is (an18) on a 0.25° grid over [0°, 180°] for every n of Table 1,
// each curve least where cos θ = −1 + √(γ/b), or at θ = 0 past the threshold spin.
TEST(FigurePotential, CsvIsTheEffectivePotentialWithItsLeastValues) {
  const testing::CsvFile csv = read_csv(set_dir() / "fig-potential.csv");
  EXPECT_EQ(csv.header, "n,theta_deg,U_eff_J");
  std::map<double, std::vector<std::pair<double, double>>> curves;
  for (const auto& row : csv.rows) {
    ASSERT_EQ(row.size(), 3u);
    curves[std::stod(row[0])].emplace_back(std::stod(row[1]), std::stod(row[2]));
  }
  EXPECT_EQ(curves.size(), 8u);
  const Cone cone;
  for (const auto& [n, points] : curves) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const Awakened top{cone, n};
    EXPECT_EQ(points.front().first, 0.0);
    EXPECT_EQ(points.back().first, 180.0);
    double least = points.front().second, least_at = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto [th, u] = points[i];
      if (i > 0) {
        EXPECT_LE(th - points[i - 1].first, 0.25 + 1e-12);
      }
      if (th < 180) {
        EXPECT_NEAR(u, top.U(th / kDeg), 1e-12 * std::abs(top.U(th / kDeg)) + 1e-15);
      }
      if (u < least) least = u, least_at = th;
    }
    EXPECT_TRUE(std::isinf(points.back().second));  // U_eff(π) = ∞
    EXPECT_NEAR(least_at, top.least_theta() * kDeg, 0.25);
    if (top.gamma() >= 4 * cone.b()) {
      EXPECT_EQ(least_at, 0.0);
    }
  }
  // The threshold spin of the page: γ = 4b, i.e. m_ψ = 2√(b I2) (an10, an15).
  const double m = 2 * std::sqrt(cone.b() * cone.I2());
  const double n_star =
      m * (2 * cone.I2() - cone.I3()) / (2 * cone.I2() * cone.I3()) / (2 * std::numbers::pi);
  const nlohmann::json manifest = testing::read_json(set_dir() / "figures.json");
  EXPECT_NEAR(
      mark(testing::figure_entry(manifest, "fig-potential"), "", "least_at_vertical_from_n_rev_s"),
      n_star, 1e-9);
  EXPECT_GT(n_star, 23);  // n = 25 and 26 of Table 1 are past it: least at θ = 0
  EXPECT_LT(n_star, 25);
}

// θmax marked on each curve is where U_eff meets E (an14) — the root found here by bisection —
// and is Table 1's closed form.
TEST(FigurePotential, ThetaMaxIsWhereTheEnergyMeetsUeff) {
  const nlohmann::json manifest = testing::read_json(set_dir() / "figures.json");
  const nlohmann::json& fig = testing::figure_entry(manifest, "fig-potential");
  const testing::CsvFile table = read_csv(set_dir() / "table1.csv");
  for (const auto& row : table.rows) {
    const double n = std::stod(row[0]);
    const std::string panel = "n = " + row[0];
    const Awakened top{Cone{}, n};
    EXPECT_NEAR(mark(fig, panel, "theta_max_deg (an19)"), top.theta_max() * kDeg, 1e-7) << panel;
    EXPECT_NEAR(mark(fig, panel, "energy_J (an14)"), top.energy(), 1e-15) << panel;
    EXPECT_NEAR(std::stod(row[1]), top.theta_max() * kDeg, 1e-7) << panel;  // theta_max closed
  }
}

// Fig. frequency (a): α(γ) = A/γ + C k3 γ (an33) for the low cone, crossing zero at γ_crit.
TEST(FigureFrequency, LowTopAboveTheHorizonCrossesZeroAtGammaCrit) {
  const testing::CsvFile csv = read_csv(set_dir() / "fig-frequency-a.csv");
  EXPECT_EQ(csv.header, "gamma_rad_s,alpha_rad_s");
  const Cone cone{0.1, 0.02, 0.06};
  const double k3 = std::cos(30 / kDeg), A = cone.b() / cone.I3(),
               C = (cone.I2() - cone.I3()) / cone.I3();
  ASSERT_LT(C, 0);
  const double gamma_crit = std::sqrt(-cone.b() / ((cone.I2() - cone.I3()) * k3));  // A1–A3
  double crossing = NAN, previous_g = 0, previous_a = 0;
  for (const auto& row : csv.rows) {
    const double g = std::stod(row[0]), a = std::stod(row[1]);
    EXPECT_NEAR(a, A / g + C * k3 * g, 1e-9 * std::abs(A / g)) << g;
    if (previous_g > 0 && previous_a > 0 && a <= 0)
      crossing = g - a * (g - previous_g) / (a - previous_a);
    previous_g = g;
    previous_a = a;
  }
  EXPECT_NEAR(crossing, gamma_crit, 1e-3 * gamma_crit);
  const nlohmann::json manifest = testing::read_json(set_dir() / "figures.json");
  const nlohmann::json& fig = testing::figure_entry(manifest, "fig-frequency-a");
  EXPECT_NEAR(mark(fig, "A", "gamma_crit_rad_s"), gamma_crit, 1e-12 * gamma_crit);
  EXPECT_NEAR(mark(fig, "A", "alpha_at_gamma_crit_rad_s"), 0.0, 1e-9);
}

// Fig. frequency (b): for the high cone α is least at γ_crit, α(γ_crit) = 2√((I2 − I3) b k3)/I3.
TEST(FigureFrequency, HighTopAboveTheHorizonIsLeastAtGammaCrit) {
  const testing::CsvFile csv = read_csv(set_dir() / "fig-frequency-b.csv");
  EXPECT_EQ(csv.header, "gamma_rad_s,alpha_rad_s");
  const Cone cone;
  const double k3 = std::cos(30 / kDeg), d = cone.I2() - cone.I3();
  const double gamma_crit = std::sqrt(cone.b() / (d * k3));                // C2
  const double alpha_crit = 2 * std::sqrt(d * cone.b() * k3) / cone.I3();  // C1–C3
  double least = INFINITY, least_at = 0, step = 0, last = 0;
  for (const auto& row : csv.rows) {
    const double g = std::stod(row[0]), a = std::stod(row[1]);
    if (a < least) least = a, least_at = g;
    step = g - last;
    last = g;
  }
  EXPECT_NEAR(least_at, gamma_crit, step);
  EXPECT_NEAR(least, alpha_crit, 1e-3 * alpha_crit);
  const nlohmann::json manifest = testing::read_json(set_dir() / "figures.json");
  const nlohmann::json& fig = testing::figure_entry(manifest, "fig-frequency-b");
  EXPECT_NEAR(mark(fig, "C", "alpha_at_gamma_crit_rad_s"), alpha_crit, 1e-12 * alpha_crit);
  EXPECT_NEAR(mark(fig, "C", "alpha_crit_rad_s (C1-C3)"), alpha_crit, 1e-12 * alpha_crit);
  EXPECT_NEAR(mark(fig, "C", "gamma_crit_rad_s"), gamma_crit, 1e-12 * gamma_crit);
}

// The five cases side by side: the sign of C k3 decides A, B (crossing) against C, D (least).
TEST(FigureFrequency, CasesAToEAreTheFiveOfTheText) {
  const nlohmann::json manifest = testing::read_json(set_dir() / "figures.json");
  const nlohmann::json& fig = testing::figure_entry(manifest, "fig-frequency-cases");
  std::set<std::string> panels;
  for (const nlohmann::json& m : fig.at("marks")) panels.insert(m.at("panel"));
  EXPECT_EQ(panels, (std::set<std::string>{"A", "B", "C", "D", "E"}));
  EXPECT_LT(mark(fig, "A", "C (an33)") * mark(fig, "A", "k3"), 0);
  EXPECT_LT(mark(fig, "B", "C (an33)") * mark(fig, "B", "k3"), 0);
  EXPECT_GT(mark(fig, "C", "C (an33)") * mark(fig, "C", "k3"), 0);
  EXPECT_GT(mark(fig, "D", "C (an33)") * mark(fig, "D", "k3"), 0);
  EXPECT_NEAR(mark(fig, "E", "C (an33)"), 0.0, 1e-12);
}

// The 3D figures' traces, from the integration: the geometry each motion must keep.
// The numeric columns; the last one names the traced axis, R3 for every paper figure.
std::vector<std::vector<double>> trace_rows(const std::string& name) {
  const testing::CsvFile csv = read_csv(set_dir() / (name + ".csv"));
  EXPECT_EQ(csv.header, "panel,t_s,x,y,z,angle_to_k_deg,axis");
  std::vector<std::vector<double>> rows;
  for (const auto& row : csv.rows) {
    std::vector<double> v;
    for (std::size_t i = 0; i + 1 < row.size(); ++i) v.push_back(std::stod(row[i]));
    EXPECT_EQ(row.back(), "R3");
    rows.push_back(v);
  }
  return rows;
}

// Each awakened panel's run records R3's circles: the roots of the cubic, 0 and θmax (an19).
TEST(FigureTraces, AwakenedRunsRecordTheirBoundsFromTheCubic) {
  const nlohmann::json manifest = testing::read_json(set_dir() / "figures.json");
  const nlohmann::json& fig = testing::figure_entry(manifest, "fig-awakened");
  const std::vector<int> spins = {1, 10, 20, 26};
  ASSERT_EQ(fig.at("runs").size(), spins.size());
  for (std::size_t i = 0; i < spins.size(); ++i) {
    const nlohmann::json& run = fig.at("runs")[i];
    const Awakened top{Cone{}, static_cast<double>(spins[i])};
    EXPECT_EQ(run.at("traced_axis"), "R3");
    EXPECT_EQ(run.at("theta_bounds_from"), "cubic");
    EXPECT_NEAR(run.at("theta_bounds_deg")[0].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(run.at("theta_bounds_deg")[1].get<double>(), top.theta_max() * kDeg, 1e-7);
    EXPECT_TRUE(run.at("drift").at("omega3_invariant").get<bool>());
  }
  // Every run of every figure (3D panels, videos) records its circles.
  for (const nlohmann::json& f : manifest.at("figures"))
    for (const nlohmann::json& run : f.at("runs")) EXPECT_TRUE(run.contains("theta_bounds_deg"));
}

TEST(FigureTraces, HorizontalTraceStaysInThePlaneOrthogonalToK) {
  const auto rows = trace_rows("fig-horizontal");
  ASSERT_GT(rows.size(), 100u);
  double worst = 0;
  for (const auto& r : rows) worst = std::max(worst, std::abs(r[3]));  // k = e2: (R3, k) = y
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(rows.back()[1], 0.4);  // most of half a turn of precession
}

TEST(FigureTraces, InclinedTraceKeepsItsAngleToK) {
  const auto rows = trace_rows("fig-inclined");
  ASSERT_GT(rows.size(), 100u);
  for (const auto& r : rows) EXPECT_NEAR(r[5], 30.0, 1e-6) << "t = " << r[1];
}

// Each awakened panel ends at θmax (found here by bisection on U_eff = E) at the time Table 1's
// integration found for the first maximum, and the angle to k rises all the way there.
TEST(FigureTraces, AwakenedTracesReachThetaMaxAtTheTimeOfAn16) {
  const auto rows = trace_rows("fig-awakened");
  const testing::CsvFile table = read_csv(set_dir() / "table1.csv");
  std::map<int, double> t_integrated;
  for (const auto& row : table.rows) t_integrated[std::stoi(row[0])] = std::stod(row.back());
  const std::vector<int> spins = {1, 10, 20, 26};
  for (int panel = 0; panel < 4; ++panel) {
    SCOPED_TRACE("n = " + std::to_string(spins[panel]));
    std::vector<std::vector<double>> mine;
    for (const auto& r : rows)
      if (static_cast<int>(r[0]) == panel) mine.push_back(r);
    ASSERT_GT(mine.size(), 10u);
    const Awakened top{Cone{}, static_cast<double>(spins[panel])};
    EXPECT_NEAR(mine.back()[5], top.theta_max() * kDeg, 1e-6);
    EXPECT_NEAR(mine.back()[1], t_integrated.at(spins[panel]), 1e-8);
    EXPECT_NEAR(mine.front()[5], 0.0, 1e-9);
    for (std::size_t i = 1; i < mine.size(); ++i) EXPECT_GE(mine[i][5], mine[i - 1][5] - 1e-9);
  }
}

TEST(FigureSet, Table1FilesAreWhatTable1Prints) {
  for (const std::string format : {"md", "csv", "json"}) {
    const fs::path out =
        fs::path(TOPTRACE_FIGURE_SET_DIR).parent_path() / ("table1-check." + format);
    const std::string command = std::string("'") + TOPTRACE_BIN + "' table1 --format " + format +
                                " -o '" + out.string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(slurp(out), slurp(set_dir() / ("table1." + format))) << format;
    fs::remove(out);
  }
}

TEST(FigureSet, VideosAre720pAt60FpsAboutTenSecondsH264FastStart) {
  for (const std::string name : {"awakened", "sleeping", "horizontal", "inclined"}) {
    SCOPED_TRACE(name);
    const fs::path file = set_dir() / (name + ".mp4");
    const media::testing::DecodedMp4 v = media::testing::decode_mp4(file, false);
    EXPECT_EQ(v.codec, "h264");
    EXPECT_EQ(v.pix_fmt, "yuv420p");
    EXPECT_EQ(v.width, 1280);
    EXPECT_EQ(v.height, 720);
    ASSERT_GE(v.pts.size(), 2u);
    EXPECT_EQ(static_cast<std::int64_t>(v.pts.size()), v.stream_nb_frames);
    const double fps =
        static_cast<double>(v.stream_tb_den) /
        (static_cast<double>(v.stream_tb_num) * static_cast<double>(v.pts[1] - v.pts[0]));
    EXPECT_NEAR(fps, 60.0, 1e-9);
    const double seconds = static_cast<double>(v.pts.size()) / 60.0;
    EXPECT_GT(seconds, 9.0);
    EXPECT_LT(seconds, 11.0);
    const auto atoms = media::testing::top_level_atoms(file);
    const auto moov = std::find(atoms.begin(), atoms.end(), "moov");
    const auto mdat = std::find(atoms.begin(), atoms.end(), "mdat");
    EXPECT_LT(moov, mdat);  // +faststart: browsers play before the whole file is there
  }
}

// One motion, three ways: the numbers and what they say.
TEST(FigureSet, EquivalenceReportsTheMeasuredDifferences) {
  const nlohmann::json j = testing::read_json(set_dir() / "equivalence.json");
  const nlohmann::json& d = j.at("max_R3_difference_in_k_frame");
  EXPECT_LT(d.at("paper_ss6_vs_frame_free_hb8_hb9").get<double>(), 1e-8);
  EXPECT_LT(d.at("textbook_ss7_1_in_k_frame_vs_frame_free").get<double>(), 1e-8);
  EXPECT_GT(d.at("textbook_potential_in_paper_frame_vs_frame_free").get<double>(), 1e-2);
  const auto window = j.at("window_s");
  EXPECT_GT(window[1].get<double>() - window[0].get<double>(), 0.5);
  EXPECT_NE(j.at("meaning").get<std::string>().find("same motion"), std::string::npos);
}

// index.html: every figure, video and table; links relative and present; flagged entries marked.
TEST(FigureSet, PageLinksEveryFileRelativelyAndMarksTheFlaggedEntries) {
  const std::string page = slurp(set_dir() / "index.html");
  const std::regex link(R"re((?:src|href)="([^"]+)")re");
  std::set<std::string> targets;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), link); it != std::sregex_iterator();
       ++it)
    targets.insert((*it)[1]);
  for (const std::string& t : targets) {
    if (t.front() == '#') continue;
    EXPECT_EQ(t.find("://"), std::string::npos) << t;
    EXPECT_NE(t.front(), '/') << t;
    EXPECT_TRUE(fs::exists(set_dir() / t)) << t;
  }
  for (const std::string file :
       {"fig-heavy.png", "fig-potential.png", "fig-awakened.png", "fig-horizontal.png",
        "fig-inclined.png", "fig-frequency-a.png", "fig-frequency-b.png", "fig-frequency-cases.png",
        "awakened.mp4", "sleeping.mp4", "horizontal.mp4", "inclined.mp4", "table1.csv",
        "equivalence.json"})
    EXPECT_TRUE(targets.count(file)) << file;
  const nlohmann::json table = testing::read_json(set_dir() / "table1.json");
  int flagged = 0;
  for (const nlohmann::json& row : table.at("rows"))
    for (const char* q : {"theta_max_deg", "phi_dot0_rev_s", "phi_dot_at_theta_max_rev_s"})
      flagged += row.at(q).at("flagged").get<bool>();
  std::size_t highlighted = 0;
  for (std::size_t p = page.find("class=\"flagged\""); p != std::string::npos;
       p = page.find("class=\"flagged\"", p + 1))
    ++highlighted;
  EXPECT_GT(flagged, 0);
  EXPECT_EQ(highlighted, static_cast<std::size_t>(flagged));
}

}  // namespace
}  // namespace toptrace::figures

// The page's 3D views in a real browser: headless Chromium with WebGL on the CPU (SwiftShader)
// opens index.html from its folder; every video's view must load its model, draw a picture that
// is not blank, draw the top differently at two slider times, and show at a slider time the
// HUD numbers that `toptrace simulate` gives there (θ, φ̇, ψ̇ computed here from its R and Ω
// by (6.3)); its controls (look down k, reset view, play at a speed, pause) do what they say;
// the page logs no error. Skips, saying why, only where Chromium is not installed or
// WebGL cannot start. The canvases at both times are kept in <build>/figure-viewer/ to look at.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>

#include "figure_set_files.hpp"
#include "headless_chromium.hpp"
#include "scene/scene.hpp"
#include "temp_dir.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;

// For each view: its state, the times shown, the HUD's text at each, the pixels that differ
// from the background, the pixels in the body's screen box that differ between the two times,
// and both canvases as PNG data URLs.
constexpr const char* kProbe = R"js((async () => {
  const wait = (ms) => new Promise((r) => setTimeout(r, ms));
  const views = [...document.querySelectorAll('.motion-viewer')];
  const settled = () => views.every((v) => ['ready', 'no-webgl', 'error'].includes(v.dataset.state));
  for (let i = 0; i < 1200 && !settled(); ++i) await wait(100);
  const lines = [];
  for (const v of views) {
    const name = v.dataset.model;
    lines.push('VIEW ' + name + ' ' + v.dataset.state + ' ' +
               JSON.stringify(v.querySelector('.mv-message').textContent));
    if (v.dataset.state !== 'ready') continue;
    const viewer = v.toptraceViewer, slider = v.querySelector('.mv-time');
    const hud = () => ['t', 'theta', 'phi_dot', 'psi_dot'].map(
        (k) => v.querySelector('[data-hud="' + k + '"]').textContent).join(' ');
    const pixels = () => {
      const c = document.createElement('canvas');
      c.width = viewer.canvas.width;
      c.height = viewer.canvas.height;
      const g = c.getContext('2d');
      g.drawImage(viewer.canvas, 0, 0);
      return {data: g.getImageData(0, 0, c.width, c.height).data, url: c.toDataURL('image/png'),
              width: c.width, height: c.height};
    };
    // The body's bounding box on the canvas, in canvas pixels.
    const box = () => {
      const b = new THREE.Box3().setFromObject(viewer.body), r = {x0: 1e9, y0: 1e9, x1: -1e9, y1: -1e9};
      for (let i = 0; i < 8; ++i) {
        const p = new THREE.Vector3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                                    i & 4 ? b.max.z : b.min.z).project(viewer.camera);
        const x = (p.x + 1) / 2 * viewer.canvas.width, y = (1 - p.y) / 2 * viewer.canvas.height;
        r.x0 = Math.min(r.x0, x); r.x1 = Math.max(r.x1, x); r.y0 = Math.min(r.y0, y); r.y1 = Math.max(r.y1, y);
      }
      return r;
    };
    const shots = [];
    // Two times at which even a top asleep (5 rev/s) shows its sectors turned differently.
    for (const fraction of [0.213, 0.687]) {
      slider.value = String(fraction * Number(slider.max));
      slider.dispatchEvent(new Event('input'));
      await wait(50);
      shots.push({t: viewer.t, hud: hud(), pixels: pixels(), box: box()});
    }
    const [a, b] = shots, w = a.pixels.width, h = a.pixels.height;
    let drawn = 0;
    for (let i = 0; i < a.pixels.data.length; i += 4)
      if (Math.abs(a.pixels.data[i] - 255) + Math.abs(a.pixels.data[i + 1] - 255) +
          Math.abs(a.pixels.data[i + 2] - 255) > 30) ++drawn;
    const x0 = Math.max(0, Math.floor(Math.min(a.box.x0, b.box.x0)));
    const x1 = Math.min(w, Math.ceil(Math.max(a.box.x1, b.box.x1)));
    const y0 = Math.max(0, Math.floor(Math.min(a.box.y0, b.box.y0)));
    const y1 = Math.min(h, Math.ceil(Math.max(a.box.y1, b.box.y1)));
    let boxed = 0, changed = 0;
    for (let y = y0; y < y1; ++y)
      for (let x = x0; x < x1; ++x) {
        const i = 4 * (y * w + x);
        ++boxed;
        if (Math.abs(a.pixels.data[i] - b.pixels.data[i]) + Math.abs(a.pixels.data[i + 1] -
            b.pixels.data[i + 1]) + Math.abs(a.pixels.data[i + 2] - b.pixels.data[i + 2]) > 30) ++changed;
      }
    lines.push('PIXELS ' + name + ' ' + w * h + ' ' + drawn + ' ' + boxed + ' ' + changed);
    // The controls: "Look down k" puts the eye on k looking at the fixed point, "Reset view" puts
    // the scene's camera back, Play runs simulated time at the speed chosen, Pause stops it.
    v.querySelector('.mv-down-k').click();
    const look = new THREE.Vector3();
    viewer.camera.getWorldDirection(look);
    const downDeg = look.angleTo(new THREE.Vector3().fromArray(viewer.data.k).negate()) * 180 / Math.PI;
    v.querySelector('.mv-reset').click();
    const eyeMoved = viewer.camera.position.distanceTo(new THREE.Vector3().fromArray(viewer.data.camera.eye));
    slider.value = '0';
    slider.dispatchEvent(new Event('input'));
    const speed = v.querySelector('.mv-speed'), play = v.querySelector('.mv-play');
    speed.value = '0.25';
    speed.dispatchEvent(new Event('change'));
    const started = performance.now();
    play.click();
    const playingLabel = play.textContent;
    await wait(400);
    play.click();
    const wall = (performance.now() - started) / 1000, ran = viewer.t;
    await wait(150);
    lines.push('CONTROLS ' + name + ' ' + downDeg + ' ' + eyeMoved + ' ' + wall + ' ' + ran + ' ' +
               (viewer.t - ran) + ' ' + playingLabel + ' ' + play.textContent);
    for (const s of shots) {
      lines.push('HUD ' + name + ' ' + s.t.toPrecision(17) + ' ' + s.hud);
      lines.push('PNG ' + name + ' ' + s.t.toPrecision(17) + ' ' + s.pixels.url);
    }
  }
  return 'RESULT\n' + lines.join('\n') + '\nEND';
})())js";

// The scene behind each video of the set.
const std::map<std::string, std::string> kVideoScenes = {{"awakened", "video-awakened.toml"},
                                                         {"sleeping", "video-sleeping.toml"},
                                                         {"horizontal", "video-horizontal.toml"},
                                                         {"inclined", "video-inclined.toml"}};

struct Hud {
  double theta_deg, phi_dot_rev_s, psi_dot_rev_s;
};

// What `toptrace simulate` gives at t: R and Ω of its last row (t is its duration), and from
// them θ, φ̇, ψ̇ of R3 about k by (6.3): cos θ = (R3, k), φ̇ = ((R3 × Ṙ3), k) / sin²θ with
// Ṙ3 = R (Ω × e3) (hb9), ψ̇ = Ω3 − φ̇ cos θ.
Hud simulate_at(const fs::path& scene_file, double t, const toptrace::testing::TempDir& dir) {
  const fs::path csv = dir / "simulate.csv";
  char args[512];
  std::snprintf(args, sizeof args,
                " simulate '%s' --format csv --duration %.17g --dt %.17g -o '%s'",
                scene_file.c_str(), t, t, csv.c_str());
  EXPECT_EQ(std::system((std::string("'") + TOPTRACE_BIN + "'" + args + " 2>/dev/null").c_str()),
            0);
  std::istringstream text(toptrace::testing::read_file(csv));
  std::string line, last;
  while (std::getline(text, line))
    if (!line.empty()) last = line;
  std::vector<double> x;
  std::istringstream fields(last);
  for (std::string f; std::getline(fields, f, ',');) x.push_back(std::stod(f));
  EXPECT_NEAR(x.at(0), t, 1e-12);
  Eigen::Matrix3d R;
  R << x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9];
  const Eigen::Vector3d omega(x[10], x[11], x[12]);
  const Eigen::Vector3d k = scene::load_scene(scene_file).gravity.k;
  const Eigen::Vector3d a = R.col(2), a_dot = R * omega.cross(Eigen::Vector3d::UnitZ());
  const double c = std::clamp(a.dot(k), -1.0, 1.0), s2 = 1 - c * c;
  const double phi_dot = s2 > 1e-12 ? a.cross(a_dot).dot(k) / s2 : 0.0;  // asleep: shown as 0
  const double rev = 2 * std::numbers::pi;
  return {std::acos(c) * 180 / std::numbers::pi, phi_dot / rev, (omega.z() - phi_dot * c) / rev};
}

TEST(FigureViewer, EveryVideosViewDrawsTheMotionWithSimulatesNumbers) {
  const std::string browser = toptrace::testing::chromium_binary();
  if (browser.empty())
    GTEST_SKIP() << "Chromium is not installed (Debian package chromium, which "
                    "scripts/install-deps.sh test installs); the 3D views were not opened";
  const toptrace::testing::TempDir dir("figure-viewer");
  const auto found = toptrace::testing::probe_page(
      browser, fs::absolute(testing::set_dir() / "index.html"), dir.path() / "profile", kProbe, 300,
      {"--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1280,1000"});
  ASSERT_TRUE(found.ok) << found.error;
  const auto begin = found.value.find("RESULT"), end = found.value.find("\nEND", begin);
  ASSERT_NE(begin, std::string::npos) << found.value;
  std::istringstream lines(found.value.substr(begin, end - begin));
  const fs::path shots = fs::path(TOPTRACE_BINARY_DIR) / "figure-viewer";
  fs::remove_all(shots);
  fs::create_directories(shots);
  std::map<std::string, int> views_ready, huds, controls;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string kind, name;
    words >> kind >> name;
    if (kind == "VIEW") {
      std::string state;
      words >> state;
      if (state == "no-webgl")
        GTEST_SKIP() << "WebGL could not start in headless Chromium here: " << line;
      EXPECT_EQ(state, "ready") << line;
      ++views_ready[name];
    } else if (kind == "PIXELS") {
      long total = 0, drawn = 0, boxed = 0, changed = 0;
      words >> total >> drawn >> boxed >> changed;
      EXPECT_GT(drawn, total / 50) << name << ": the canvas is blank (" << line << ")";
      EXPECT_GT(boxed, 400) << name << ": the body is not on the canvas (" << line << ")";
      EXPECT_GT(changed, boxed / 50)
          << name << ": the top looks the same at both times (" << line << ")";
    } else if (kind == "CONTROLS") {
      double down_deg = 0, eye_moved = 0, wall = 0, ran = 0, after_pause = 0;
      std::string playing_label, paused_label;
      words >> down_deg >> eye_moved >> wall >> ran >> after_pause >> playing_label >> paused_label;
      ASSERT_FALSE(words.fail()) << line;
      // Where k is the camera's up axis the eye sits 1e-3 rad (0.057°) off it, by design.
      EXPECT_LT(down_deg, 0.06) << name << ": \"Look down k\" does not look down k (" << line
                                << ")";
      EXPECT_LT(eye_moved, 1e-6) << name << ": \"Reset view\" does not restore the eye (" << line
                                 << ")";
      // At 0.25 simulated seconds a second, the first animation frame only starting the clock.
      EXPECT_GT(ran, 0) << name << ": Play did not run (" << line << ")";
      EXPECT_LE(ran, 0.25 * wall + 1e-9)
          << name << ": Play ran faster than its speed (" << line << ")";
      EXPECT_EQ(after_pause, 0) << name << ": Pause did not stop (" << line << ")";
      EXPECT_EQ(playing_label, "Pause") << line;
      EXPECT_EQ(paused_label, "Play") << line;
      ++controls[name];
    } else if (kind == "HUD") {
      double t = 0, shown_t = 0, theta = 0, phi_dot = 0, psi_dot = 0;
      words >> t >> shown_t >> theta >> phi_dot >> psi_dot;
      ASSERT_FALSE(words.fail()) << line;
      const Hud sim = simulate_at(
          fs::path(TOPTRACE_SOURCE_DIR) / "scenes" / "paper" / kVideoScenes.at(name), t, dir);
      // The HUD rounds to 3, 2, 3, 3 decimals; the page's numbers come from the dense
      // trajectory, simulate's from the integrator (both ~1e-9 from each other).
      EXPECT_NEAR(shown_t, t, 0.5e-3 + 1e-9) << line;
      EXPECT_NEAR(theta, sim.theta_deg, 0.5e-2 + 1e-6) << line;
      EXPECT_NEAR(phi_dot, sim.phi_dot_rev_s, 0.5e-3 + 1e-6) << line;
      EXPECT_NEAR(psi_dot, sim.psi_dot_rev_s, 0.5e-3 + 1e-6) << line;
      ++huds[name];
    } else if (kind == "PNG") {
      std::string t, url;
      words >> t >> url;
      std::ofstream(shots / (name + "-t" + t.substr(0, 6) + ".png"), std::ios::binary)
          << testing::base64_decode(url.substr(url.find(',') + 1));
    }
  }
  for (const auto& [name, scene] : kVideoScenes) {
    EXPECT_EQ(views_ready[name], 1) << name << ": no 3D view on the page";
    EXPECT_EQ(huds[name], 2) << name;
    EXPECT_EQ(controls[name], 1) << name;
  }
  for (const std::string& e : found.console_errors) ADD_FAILURE() << "the page logged: " << e;
}

}  // namespace
}  // namespace toptrace::figures

// The shutter on real GL frames of a sleeping top (the axis stays put, only the spin turns the
// sectors): the blurred frame the shader draws equals the brute-force average of many
// instantaneous frames over the same exposure, a 40 rev/s spin at 30 fps is a different picture
// from the instant (smooth sectors, no strobed pattern), and a 0.3 rev/s spin is the instant.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/body.hpp"
#include "physics/sampling.hpp"
#include "render/renderer.hpp"
#include "viz/animation_frames.hpp"
#include "viz/shutter.hpp"

namespace toptrace::render {
namespace {

constexpr int kShutterW = 320, kShutterH = 240;

struct SleepingTop {
  explicit SleepingTop(double rev_per_s) : trajectory(make(rev_per_s)) {
    view.show.labels = false;
    view.show.trace = false;
    view.show.ground = false;  // the body alone over the background
    view.camera.elevation_deg = 35;
  }
  static physics::Trajectory make(double rev_per_s) {
    const physics::Model model = physics::make_model(physics::cone_body(0.1, 0.12, 0.06), {});
    physics::State s0;  // R = 1: upright, spinning about k = e3 (an4)
    s0.omega << 0.0, 0.0, 2 * std::numbers::pi * rev_per_s;
    return physics::Trajectory(model, s0, {}, 1.0);
  }
  physics::Trajectory trajectory;
  options::ViewOptions view;
};

options::RenderOptions small() {
  options::RenderOptions o;
  o.width = kShutterW;
  o.height = kShutterH;
  return o;
}

// The mean of images, per channel, in floats.
std::vector<double> mean_of(const std::vector<Image>& images) {
  std::vector<double> m(images.front().rgba.size(), 0.0);
  for (const Image& i : images)
    for (std::size_t j = 0; j < m.size(); ++j) m[j] += i.rgba[j];
  for (double& v : m) v /= static_cast<double>(images.size());
  return m;
}

// Pixels of the body: where a frame with the cone differs from one without it.
std::vector<bool> body_mask(Renderer& r, const SleepingTop& top, double t) {
  options::ViewOptions bare = top.view;
  bare.show.cone = false;
  const Image with = r.render(viz::still_frame(top.trajectory, top.view, t, kShutterH));
  const Image without = r.render(viz::still_frame(top.trajectory, bare, t, kShutterH));
  std::vector<bool> mask(static_cast<std::size_t>(kShutterW) * kShutterH);
  for (std::size_t p = 0; p < mask.size(); ++p)
    for (int c = 0; c < 3; ++c)
      if (with.rgba[4 * p + c] != without.rgba[4 * p + c]) mask[p] = true;
  return mask;
}

struct Difference {
  double mean_levels = 0;  // mean |a − b| over body pixels and RGB channels
  double over_8 = 0;       // share of body pixels with a channel more than 8 levels off
  long pixels = 0;
};

Difference compare(const std::vector<double>& a, const Image& b, const std::vector<bool>& mask) {
  Difference d;
  double sum = 0;
  long over = 0;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    ++d.pixels;
    bool far = false;
    for (int c = 0; c < 3; ++c) {
      const double e = std::abs(a[4 * p + c] - b.rgba[4 * p + c]);
      sum += e;
      far = far || e > 8;
    }
    over += far;
  }
  d.mean_levels = sum / (3.0 * static_cast<double>(d.pixels));
  d.over_8 = static_cast<double>(over) / static_cast<double>(d.pixels);
  return d;
}

std::vector<double> as_doubles(const Image& i) {
  return {i.rgba.begin(), i.rgba.end()};
}

// The average of `n` instants spread evenly over `span` seconds centred on t.
std::vector<double> brute_force(Renderer& r, const SleepingTop& top, double t, double span, int n) {
  std::vector<Image> instants;
  for (int i = 0; i < n; ++i) {
    const double ti = t + ((i + 0.5) / n - 0.5) * span;
    instants.push_back(r.render(viz::still_frame(top.trajectory, top.view, ti, kShutterH)));
  }
  return mean_of(instants);
}

// 2 rev/s at 30 fps turns 0.27 of the sectors' period (1/4 rev) per frame: the plain shutter,
// 180° = 1/60 s, a sweep of 12°.
TEST(RenderShutter, BlurEqualsTheBruteForceAverageOverTheShutter) {
  const SleepingTop top(2.0);
  Renderer r(small());
  const double t = 0.5;
  const viz::Exposure e{1.0 / 60, 1.0 / 30};
  ASSERT_NEAR(viz::shown_sweep_rad(2 * 2 * std::numbers::pi, e, std::numbers::pi / 2),
              2 * 2 * std::numbers::pi / 60, 1e-12);  // not widened
  const std::vector<bool> mask = body_mask(r, top, t);
  const Image blurred = r.render(viz::still_frame(top.trajectory, top.view, t, kShutterH, e));
  const Difference d = compare(brute_force(r, top, t, e.seconds, 96), blurred, mask);
  EXPECT_GT(d.pixels, 1000);
  EXPECT_LE(d.mean_levels, 2.0) << d.over_8;
  // And it is a blur: the instant differs from the average more than the blur does.
  const Image instant = r.render(viz::still_frame(top.trajectory, top.view, t, kShutterH));
  const Difference sharp = compare(brute_force(r, top, t, e.seconds, 96), instant, mask);
  EXPECT_GT(sharp.mean_levels, 2 * d.mean_levels);
}

// 40 rev/s at 30 fps turns 5.3 periods per frame, which a 180° shutter would strobe (2.7 periods
// swept leave a faint pattern): the sectors are averaged over 3 whole periods instead, which is
// the brute-force average over 3 periods of spin, and the sectors' mean colour.
TEST(RenderShutter, FastSpinIsAveragedOverWholePeriodsLikeTheBruteForceAverage) {
  const double rev = 40;
  const SleepingTop top(rev);
  Renderer r(small());
  const double t = 0.5;
  const viz::Exposure e{1.0 / 60, 1.0 / 30};
  const double period = std::numbers::pi / 2;
  const double sweep = viz::shown_sweep_rad(2 * std::numbers::pi * rev, e, period);
  ASSERT_NEAR(sweep, 3 * period, 1e-9);
  const std::vector<bool> mask = body_mask(r, top, t);
  const Image blurred = r.render(viz::still_frame(top.trajectory, top.view, t, kShutterH, e));
  const double span = sweep / (2 * std::numbers::pi * rev);
  const Difference d = compare(brute_force(r, top, t, span, 96), blurred, mask);
  EXPECT_LE(d.mean_levels, 2.0);
  // Visibly not the instant over most of the spinning body.
  const Image instant = r.render(viz::still_frame(top.trajectory, top.view, t, kShutterH));
  const Difference from_instant = compare(as_doubles(instant), blurred, mask);
  EXPECT_GT(from_instant.over_8, 0.5) << from_instant.mean_levels;
  // No pattern left: frames a quarter of a frame apart are the same picture.
  const Image later =
      r.render(viz::still_frame(top.trajectory, top.view, t + 0.25 / 30, kShutterH, e));
  EXPECT_LE(compare(as_doubles(blurred), later, mask).mean_levels, 1.0);
}

TEST(RenderShutter, SlowSpinMatchesTheInstant) {
  const SleepingTop top(0.3);
  Renderer r(small());
  const double t = 0.5;
  const std::vector<bool> mask = body_mask(r, top, t);
  const Image blurred =
      r.render(viz::still_frame(top.trajectory, top.view, t, kShutterH, {1.0 / 60, 1.0 / 30}));
  const Image instant = r.render(viz::still_frame(top.trajectory, top.view, t, kShutterH));
  const Difference d = compare(as_doubles(instant), blurred, mask);
  EXPECT_LE(d.mean_levels, 0.5);
  EXPECT_LE(d.over_8, 0.01);
}

}  // namespace
}  // namespace toptrace::render

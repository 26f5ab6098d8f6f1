#pragma once
// The inset strip chart of an animation ([animation].plot): θ(t), φ̇(t), ψ̇(t) about k and
// |ΔE|/E on a log scale, one strip each, growing with the video with a cursor at the frame's
// time. Drawn by PLplot (src/plot) once, as a plot::RevealChart, and revealed per frame: a full
// PLplot render costs ~4.5 ms, a revealed frame ~0.01 ms (bench/plot).
#include <memory>
#include <vector>

#include "options/animation_options.hpp"
#include "options/view_options.hpp"
#include "util/image.hpp"
#include "viz/frame_scene.hpp"
#include "viz/traced_axis.hpp"

namespace toptrace::physics {
class Trajectory;
}
namespace toptrace::plot {
class RevealChart;
}

namespace toptrace::viz {

// The chart's size for an image: 420 × (40 + 55 per strip) px at 720 px of height, scaled with
// the height like the HUD, and never wider than half the image (a side-by-side half keeps room
// for its title).
struct InsetSize {
  int width = 0;
  int height = 0;
  double scale = 1;  // px per point of the figure
};
InsetSize inset_size(std::size_t strips, int image_width, int image_height);

class InsetChart {
 public:
  // `energy_error`: |ΔE|/E at each of the trajectory's samples (the integrator's own states).
  InsetChart(const physics::Trajectory& trajectory, const TracedAxis& axis,
             const std::vector<double>& energy_error,
             const std::vector<options::PlotQuantity>& strips, double duration, int image_width,
             int image_height, const options::StyleOptions& style);
  ~InsetChart();
  InsetChart(const InsetChart&) = delete;
  InsetChart& operator=(const InsetChart&) = delete;

  // The overlay of the chart revealed up to t, in the bottom-right corner. Its pixels are
  // reused for the next frame once no FrameScene holds them any more.
  ImageOverlay overlay(double t);
  const plot::RevealChart& chart() const { return *chart_; }

 private:
  std::unique_ptr<plot::RevealChart> chart_;
  std::shared_ptr<Image> image_;
  double margin_px_ = 0;
};

}  // namespace toptrace::viz

#pragma once
// The inset strip chart of an animation ([animation].plot): θ(t), φ̇(t), ψ̇(t) about k and
// |ΔE|/E on a log scale, one strip each, growing with the video with a cursor at the frame's
// time. Described here once per video (viz::StripChartData: the data, limits, colours, labels);
// the renderer draws it (render/chart_overlay.hpp).
#include <memory>
#include <vector>

#include "options/animation_options.hpp"
#include "options/view_options.hpp"
#include "viz/frame_scene.hpp"
#include "viz/traced_axis.hpp"

namespace toptrace::physics {
class Trajectory;
}

namespace toptrace::viz {

// The chart's size for an image: 420 × (40 + 55 per strip) px at 720 px of height, scaled with
// the height like the HUD, and never wider than half the image (a side-by-side half keeps room
// for its title).
struct InsetSize {
  int width = 0;
  int height = 0;
  double scale = 1;  // px per point of the chart's page
};
InsetSize inset_size(std::size_t strips, int image_width, int image_height);

class InsetChart {
 public:
  // `energy_error`: |ΔE|/E at each of the trajectory's samples (the integrator's own states).
  InsetChart(const physics::Trajectory& trajectory, const TracedAxis& axis,
             const std::vector<double>& energy_error,
             const std::vector<options::PlotQuantity>& strips, double duration, int image_width,
             int image_height, const options::StyleOptions& style);

  // The chart drawn up to t, in the bottom-right corner; every frame shares data().
  StripChart at(double t) const;
  const StripChartData& data() const { return *data_; }

 private:
  std::shared_ptr<const StripChartData> data_;
  double margin_px_ = 0;
};

}  // namespace toptrace::viz

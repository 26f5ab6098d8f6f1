#pragma once
// The inset strip chart of an animation ([animation].plot): observables of the registry
// (physics/observable_registry.hpp: their symbols, units and values), θ(t), φ̇(t), ψ̇(t) of the
// traced axis about k and the energy error on a log scale, one strip each, growing with the video
// with a cursor at the frame's time. Described here once per video (viz::StripChartData: the data,
// limits, colours, labels); the renderer draws it (render/chart_overlay.hpp).
#include <memory>
#include <string>
#include <string_view>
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
  // `energy_error`: the registry's energy_error at each of the trajectory's samples (the
  // integrator's own states). `strips`: names of options::kPlotNames. `rate_unit`: the rates'
  // unit ([view.hud] units, a name of physics::unit_choices(Rate)).
  InsetChart(const physics::Trajectory& trajectory, const TracedAxis& axis,
             const std::vector<double>& energy_error, const std::vector<std::string>& strips,
             double duration, int image_width, int image_height, const options::StyleOptions& style,
             std::string_view rate_unit = "rev/s");

  // The chart drawn up to t, in the bottom-right corner; every frame shares data().
  StripChart at(double t) const;
  const StripChartData& data() const { return *data_; }

 private:
  std::shared_ptr<const StripChartData> data_;
  double margin_px_ = 0;
};

}  // namespace toptrace::viz

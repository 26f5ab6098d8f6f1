#pragma once
// The strip charts of a frame (viz::StripChart: an animation's inset) drawn over the finished
// image, straight alpha "over". The chart itself is drawn by PLplot (src/plot): its page once per
// video, complete and without its curves (plot::RevealChart), then revealed up to each frame's
// time by row copies, ~0.01 ms a frame against ~4.5 ms for a full draw (bench/plot).
#include <memory>
#include <vector>

#include "plot/figure.hpp"
#include "util/image.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::plot {
class RevealChart;
}  // namespace toptrace::plot

namespace toptrace::render {

// The 2D figure a chart's data describes: one panel per strip, stacked, sharing the time axis.
plot::Figure chart_figure(const viz::StripChartData& chart);

class ChartOverlay {
 public:
  ChartOverlay();
  ~ChartOverlay();
  ChartOverlay(ChartOverlay&&) noexcept;
  ChartOverlay& operator=(ChartOverlay&&) noexcept;

  // Each of scene.charts at its anchored place, clipped to the image. A chart whose data is the
  // one of the previous frame (the same shared data) is not drawn again, only revealed.
  void draw(Image& image, const viz::FrameScene& scene);

 private:
  struct Drawn {
    std::shared_ptr<const viz::StripChartData> data;  // held, so its address stays its own
    std::unique_ptr<plot::RevealChart> chart;
  };
  std::vector<Drawn> drawn_;  // by index in scene.charts
  Image revealed_;            // the chart of this frame, reused
};

}  // namespace toptrace::render

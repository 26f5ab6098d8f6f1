#pragma once
// The memory a render will need, estimated before it starts, so that a scene asking for more
// than the machine has is refused with a message instead of being killed half way (exit 2,
// nothing written). The peak is the program, the trajectory (kept for the whole render) and the
// largest of the jobs (a still, the glTF file, or the animation): its image buffers, encoder and
// trace, each output's part from its kind's writer (pipeline/output_writers.hpp). Each part is an
// upper bound measured on the component that holds it (docs/scenes.md).
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/render_plan.hpp"
#include "scene/scene.hpp"

namespace toptrace::pipeline {

struct MemoryPart {
  std::string what;  // "trajectory (2.4e6 samples)"
  std::uint64_t bytes = 0;
};

struct MemoryEstimate {
  std::vector<MemoryPart> parts;
  std::uint64_t total() const;
  // "1.4 GiB (program 120 MiB, trajectory (2.4e6 samples) 290 MiB, ...)"
  std::string describe() const;
};

// The drawing commands themselves: OSMesa with LLVM, libav, Cairo, measured at 117 MiB, and ~8 MiB
// that glibc's heap took while the drawing commands ran on huge pages (it grew in 2 MiB steps; that
// restart was dropped in issue 21), kept as margin.
inline constexpr std::uint64_t kProgramBytes = 133'000'000;

// One scene's motion, to `t_end`: how many trajectory samples it may take and how fast its traced
// axis and its body may move (physics::speed_bound).
struct MotionBound {
  double samples = 0;
  double axis_speed = 0;  // rad/s
  double omega = 0;       // rad/s: how fast the body may turn
};
MotionBound motion_bound(const scene::Scene& s, double t_end);
// The points of the trace over `seconds` of the motion, and their bytes with one more point a
// frame.
double trace_points(const MotionBound& m, double seconds);
double trace_bytes(const MotionBound& m, double seconds, std::int64_t frames);

// The peak of run_plan(s, plan, ., beside) on a machine with `cores` cores.
MemoryEstimate estimate_memory(const scene::Scene& s, const RenderPlan& plan,
                               const scene::Scene* beside, int cores);

// InputError naming the scene, the estimate's parts and `limit` when the estimate exceeds it,
// with what to change.
void check_memory(const scene::Scene& s, const MemoryEstimate& estimate,
                  const AvailableMemory& limit);

}  // namespace toptrace::pipeline

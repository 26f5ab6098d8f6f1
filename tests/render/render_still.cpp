// Test helper: renders the synthetic top at time T to a PNG or raw RGBA file.
// render_still OUT [--backend osmesa|egl] [--size WxH] [--msaa N] [--t T] [--no-trace]
//              [--raw] [--ortho] [--ground] [--shell] [--body-axes] [--transparent]
//              [--physics]   (a real physics::Trajectory instead of the synthetic motion)
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "options/image_size.hpp"
#include "options/names.hpp"
#include "physics/body.hpp"
#include "physics/sampling.hpp"
#include "render/renderer.hpp"
#include "synthetic_motion.hpp"
#include "viz/build_frame.hpp"
#include "viz/trajectory_trace.hpp"

using namespace toptrace;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: render_still OUT [options]\n");
    return 2;
  }
  const std::string out = argv[1];
  options::RenderOptions ro;
  options::ViewOptions vo;
  double t = 6.0;
  bool raw = false;
  bool physics = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&] { return std::string(i + 1 < argc ? argv[++i] : ""); };
    if (a == "--backend")
      ro.backend = options::backend_named(next()).value_or(options::Backend::OSMesa);
    else if (a == "--size") {
      options::ImageSize size;  // the rule of `render --size`, not a looser one of its own
      if (const options::Problem problem = options::parse_image_size(next(), size)) {
        std::fprintf(stderr, "render_still: --size: %s\n", problem->c_str());
        return 2;
      }
      ro.width = size.width;
      ro.height = size.height;
    } else if (a == "--msaa")
      ro.msaa = std::stoi(next());
    else if (a == "--t")
      t = std::stod(next());
    else if (a == "--no-trace")
      vo.show.trace = false;
    else if (a == "--raw")
      raw = true;
    else if (a == "--physics")
      physics = true;
    else if (a == "--ortho")
      vo.camera.orthographic = true;
    else if (a == "--ground")
      vo.show.ground = true;
    else if (a == "--shell")
      vo.show.sphere = options::SphereStyle::Shell;
    else if (a == "--body-axes")
      vo.show.body_axes = true;
    else if (a == "--transparent")
      ro.transparent = true;
    else {
      std::fprintf(stderr, "render_still: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  try {
    viz::FrameScene frame;
    if (physics) {
      // A heavy cone (an17) tilted 0.5 rad, fast spin plus a sideways kick: nutation loops.
      const auto model = physics::make_model(physics::cone_body(1.0, 0.1, 0.03), {});
      physics::State s0;
      s0.R << 1, 0, 0, 0, std::cos(0.5), -std::sin(0.5), 0, std::sin(0.5), std::cos(0.5);
      s0.omega << 4.0, 0.0, 60.0;
      const physics::Trajectory trajectory(model, s0, {}, t);
      const auto trace = viz::trace_points(trajectory, 0.0, t);
      frame =
          viz::build_frame(trajectory.at(t), glm::dvec3(0, 0, 1), trace.points, vo, trace.times);
    } else {
      const toptrace::testing::SyntheticTop top;
      std::vector<double> times;
      const auto trace = top.trace(t, 3000, &times);
      frame = viz::build_frame(top.rotation(t), glm::dvec3(0, 0, 1), trace, vo, times);
    }
    render::Renderer renderer(ro);
    const Image image = renderer.render(frame);
    if (raw) {
      std::ofstream file(out, std::ios::binary);
      file.write(reinterpret_cast<const char*>(image.rgba.data()),
                 static_cast<std::streamsize>(image.rgba.size()));
      if (!file) return 1;
    } else {
      // stb directly rather than media::write_png: this helper must not depend on the media
      // layer's build (it only writes test pictures to /tmp).
      if (!stbi_write_png(out.c_str(), image.width, image.height, 4, image.rgba.data(),
                          image.width * 4))
        return 1;
    }
    std::printf("%s\n", renderer.description().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_still: %s\n", e.what());
    return 1;
  }
  return 0;
}

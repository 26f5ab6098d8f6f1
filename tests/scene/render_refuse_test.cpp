// Refusals of the rendering sections ([view.*], [render], [animation], [[output]]): each names
// the file, the line, the key path, what was found and what was expected.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "refusal_case.hpp"

namespace toptrace::scene {
namespace {

// A valid scene of 2 simulated seconds; each case appends its rendering section.
const std::string kRefusedRenderBase =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nomega = [0.2, 0.0, 66.76]\n[simulation]\nduration = 2.0\n";

Refusal in(std::string name, std::string section, std::string at, std::string key,
           std::vector<std::string> says) {
  return {std::move(name), kRefusedRenderBase + section, std::move(at), std::move(key),
          std::move(says)};
}

class RenderRefuse : public ::testing::TestWithParam<Refusal> {};

TEST_P(RenderRefuse, NamesFileLineKeyAndExpectation) {
  expect_refused(GetParam());
}

std::vector<Refusal> render_refusals() {
  return {
      // top level
      in("root_key_typo", "[[outputs]]\nkind = \"png\"\n", "[[outputs]]", "outputs",
         {"unknown key 'outputs'", "did you mean 'output'?"}),
      in("view_part_typo", "[view.camra]\nazimuth = \"10 deg\"\n", "[view.camra]", "view.camra",
         {"did you mean 'camera'?", "camera, light, style, show, trace, geometry"}),
      // [view.camera]
      in("camera_key_typo", "[view.camera]\nazimut = \"10 deg\"\n", "azimut", "view.camera.azimut",
         {"unknown key 'azimut'", "did you mean 'azimuth'?"}),
      in("azimuth_plain_number_is_rad", "[view.camera]\nazimuth = 35\n", "azimuth",
         "view.camera.azimuth",
         {"found 2005.352283 deg", "expected -360 <= azimuth <= 360 deg",
          "a plain number is in rad; for deg write \"35 deg\""}),
      in("elevation_beyond_vertical", "[view.camera]\nelevation = \"100 deg\"\n", "elevation",
         "view.camera.elevation", {"found 100 deg", "expected -90 <= elevation <= 90 deg"}),
      in("fov_straight_angle", "[view.camera]\nfov = \"180 deg\"\n", "fov", "view.camera.fov",
         {"expected 0 < fov < 180 deg"}),
      in("distance_zero", "[view.camera]\ndistance = 0\n", "distance", "view.camera.distance",
         {"found 0, expected 0 < distance <= 1000"}),
      in("position_with_orbit", "[view.camera]\nposition = [3, 0, 1]\nelevation = \"5 deg\"\n",
         "elevation", "view.camera.elevation", {"found both 'position' and 'elevation'"}),
      in("position_at_target", "[view.camera]\ntarget = [0, 0, 1]\nposition = [0, 0, 1]\n",
         "position", "view.camera.position", {"found the eye at the target"}),
      in("up_zero", "[view.camera]\nup = [0, 0, 0]\n", "up", "view.camera.up",
         {"found [0, 0, 0], expected a non-zero direction"}),
      in("target_two_numbers", "[view.camera]\ntarget = [0, 1]\n", "target", "view.camera.target",
         {"found an array of 2 elements, expected an array of 3 numbers"}),
      // [view.light]
      in("light_ambient_above_one", "[view.light]\nambient = 1.5\n", "ambient",
         "view.light.ambient", {"found 1.5, expected 0 <= ambient <= 1"}),
      in("light_direction_zero", "[view.light]\ndirection = [0, 0, 0]\n", "direction",
         "view.light.direction", {"expected a non-zero direction"}),
      in("light_shininess_zero", "[view.light]\nshininess = 0\n", "shininess",
         "view.light.shininess", {"expected 0 < shininess <= 10000"}),
      // [view.style]
      in("color_without_hash", "[view.style]\nbackground = \"ffffff\"\n", "background",
         "view.style.background",
         {"found the string \"ffffff\" (not starting with '#'", "expected a colour: \"#rrggbb\""}),
      in("color_name", "[view.style]\ntrace = \"red\"\n", "trace =", "view.style.trace",
         {"colour names are not known"}),
      in("color_five_digits", "[view.style]\nground = \"#12345\"\n", "ground", "view.style.ground",
         {"(5 hex digits after '#', expected 6 or 8)"}),
      in("color_bad_digit", "[view.style]\nlabel = \"#12345g\"\n", "label", "view.style.label",
         {"('g' is not a hex digit)"}),
      in("color_0_255_array", "[view.style]\nk_vector = [255, 0, 0]\n", "k_vector",
         "view.style.k_vector[0]",
         {"found 255, expected 0 <= component <= 1", "for 0..255 values write \"#rrggbb\""}),
      in("color_two_components", "[view.style]\ngravity = [1, 0]\n", "gravity",
         "view.style.gravity", {"found an array of 2 elements, expected a colour"}),
      in("color_component_string", "[view.style]\nlab_axes = [0, \"1\", 0]\n", "lab_axes",
         "view.style.lab_axes[1]", {"found the string \"1\", expected a number in 0..1"}),
      in("cone_colors_empty", "[view.style]\ncone_colors = []\n", "cone_colors",
         "view.style.cone_colors",
         {"found an array of 0 elements, expected an array of 1 to 8 colours"}),
      in("cone_colors_nine",
         "[view.style]\ncone_colors = [\"#000000\", \"#000000\", \"#000000\", \"#000000\", "
         "\"#000000\", \"#000000\", \"#000000\", \"#000000\", \"#000000\"]\n",
         "cone_colors", "view.style.cone_colors", {"found an array of 9 elements"}),
      in("cone_colors_bad_element", "[view.style]\ncone_colors = [\"#e07b39\", \"#f4e6c\"]\n",
         "cone_colors", "view.style.cone_colors[1]", {"(5 hex digits after '#'"}),
      in("cone_sectors_65", "[view.style]\ncone_sectors = 65\n", "cone_sectors",
         "view.style.cone_sectors", {"found 65, expected an integer 0 <= cone_sectors <= 64"}),
      in("trace_width_zero", "[view.style]\ntrace_width = 0\n", "trace_width",
         "view.style.trace_width", {"found 0, expected 0 < trace_width <= 200"}),
      in("label_size_huge", "[view.style]\nlabel_size = 300\n", "label_size",
         "view.style.label_size", {"found 300, expected 0 < label_size <= 200"}),
      in("arrow_width_negative", "[view.style]\narrow_width = -1\n", "arrow_width",
         "view.style.arrow_width", {"expected 0 <= arrow_width <= 200"}),
      in("font_empty", "[view.style]\nfont = \"\"\n", "font", "view.style.font",
         {"found an empty string, expected a font family name"}),
      // [view.show]
      in("sphere_style_unknown", "[view.show]\nsphere = \"wire\"\n", "sphere", "view.show.sphere",
         {"found \"wire\", expected one of: \"grid\", \"shell\", \"none\""}),
      in("show_not_bool", "[view.show]\ncone = \"yes\"\n", "cone = \"yes\"", "view.show.cone",
         {"found the string \"yes\", expected true or false"}),
      // [view.trace]
      in("coloring_typo", "[view.trace]\ncoloring = \"bytime\"\n", "coloring",
         "view.trace.coloring",
         {"expected one of: \"solid\", \"by-time\", \"fade\"", "did you mean \"by-time\"?"}),
      in("tail_negative", "[view.trace]\ntail = \"-1 s\"\n", "tail", "view.trace.tail",
         {"found -1 s, expected 0 <= tail <= 3600 s"}),
      in("fade_alpha_above_one", "[view.trace]\nfade_min_alpha = 2\n", "fade_min_alpha",
         "view.trace.fade_min_alpha", {"expected 0 <= fade_min_alpha <= 1"}),
      // [view.geometry]
      in("cone_height_zero", "[view.geometry]\ncone_height = 0\n", "cone_height",
         "view.geometry.cone_height", {"found 0, expected 0 < cone_height <= 2"}),
      in("geometry_with_unit", "[view.geometry]\nk_length = \"12 cm\"\n", "k_length",
         "view.geometry.k_length",
         {"found the string \"12 cm\" (this value takes no unit), expected a plain number"}),
      in("grid_step_zero", "[view.geometry]\ngrid_step = \"0 deg\"\n", "grid_step",
         "view.geometry.grid_step", {"expected 0 < grid_step <= 90 deg"}),
      in("gravity_anchor_far", "[view.geometry]\ngravity_anchor = [3, 0, 0]\n", "gravity_anchor",
         "view.geometry.gravity_anchor", {"found a point 3 from the fixed point"}),
      // [render]
      in("size_odd", "[render]\nsize = \"1281x720\"\n", "size", "render.size",
         {"found 1281x720, expected even width and height", "e.g. 1282x720"}),
      in("size_bad_text", "[render]\nsize = \"1280*720\"\n", "size", "render.size",
         {"found \"1280*720\", expected an image size WIDTHxHEIGHT such as 1280x720"}),
      in("size_too_large", "[render]\nsize = [10000, 720]\n", "size", "render.size",
         {"found 10000x720, expected width and height in 2..8192 px"}),
      in("size_float_array", "[render]\nsize = [1280.5, 720]\n", "size", "render.size",
         {"found an array of 2 elements, expected an image size"}),
      in("size_upper_x_odd", "[render]\nsize = \"1281X720\"\n", "size", "render.size",
         {"found 1281X720, expected even width and height"}),
      in("size_number", "[render]\nsize = 1280\n", "size", "render.size",
         {"found the integer 1280, expected an image size \"WIDTHxHEIGHT\" such as \"1280x720\", "
          "or [1280, 720]"}),
      in("msaa_3", "[render]\nmsaa = 3\n", "msaa", "render.msaa",
         {"found 3, expected 1 (off), 2, 4 or 8 samples per pixel"}),
      in("msaa_string", "[render]\nmsaa = \"4\"\n", "msaa", "render.msaa",
         {"found the string \"4\", expected 1, 2, 4 or 8"}),
      in("backend_unknown", "[render]\nbackend = \"vulkan\"\n", "backend", "render.backend",
         {"found \"vulkan\", expected one of: \"osmesa\", \"egl\""}),
      in("backend_typo", "[render]\nbackend = \"osmessa\"\n", "backend", "render.backend",
         {"did you mean \"osmesa\"?"}),
      in("transparent_not_bool", "[render]\ntransparent = 1\n", "transparent", "render.transparent",
         {"found the integer 1, expected true or false"}),
      // [animation]
      in("shutter_beyond_a_turn", "[animation]\nshutter = \"400 deg\"\n", "shutter",
         "animation.shutter", {"found 400 deg", "expected 0 <= shutter <= 360 deg"}),
      in("plot_unknown_name", "[animation]\nplot = [\"theta\", \"thetta\"]\n", "plot",
         "animation.plot[1]",
         {"found \"thetta\", expected one of: \"theta\", \"phi_dot\", \"psi_dot\", "
          "\"energy_error\""}),
      in("plot_twice", "[animation]\nplot = [\"theta\", \"theta\"]\n", "plot", "animation.plot[1]",
         {"found \"theta\" twice, expected each quantity at most once"}),
      in("plot_not_an_array", "[animation]\nplot = \"theta\"\n", "plot", "animation.plot",
         {"expected an array of names"}),
      in("beside_missing_file", "[animation]\nbeside = \"nowhere.toml\"\n", "beside",
         "animation.beside", {"found \"nowhere.toml\"", "expected an existing scene file"}),
      in("beside_not_toml", "[animation]\nbeside = \"b.txt\"\n", "beside", "animation.beside",
         {"expected a scene file name ending in .toml"}),
      in("output_shutter_on_mp4",
         "[[output]]\nkind = \"mp4\"\npath = \"a.mp4\"\nshutter = \"90 deg\"\n", "shutter",
         "output[0].shutter", {"expected 'shutter' only for kind = \"png\""}),
      in("fps_zero", "[animation]\nfps = 0\n", "fps", "animation.fps",
         {"found 0, expected 0 < fps <= 240"}),
      in("speed_too_fast", "[animation]\nspeed = 2000\n", "speed", "animation.speed",
         {"found 2000, expected 0 < speed <= 1000"}),
      in("too_many_frames", "[animation]\nspeed = 1e-6\n", "speed", "animation.speed",
         {"found fps * duration / speed + 1 = 60000001 frames, expected at most 1000000"}),
      in("length_not_whole_frames", "[animation]\nlength = \"6.01 s\"\n", "length",
         "animation.length",
         {"found length = 6.01 s at 30 fps = 180.3 frames, expected a whole number of frames: "
          "6 s (180 frames) or 6.033333333 s (181 frames)"}),
      in("length_zero", "[animation]\nlength = 0\n", "length", "animation.length",
         {"found 0 s, expected 0 < length <= 36000 s"}),
      in("length_speed_duration_disagree",
         "[animation]\nspeed = 1\nduration = 1\nlength = \"2 s\"\n", "length", "animation.length",
         {"found length = 2 s at 30 fps = 60 frames with speed = 1 and duration = 1 s, which give "
          "31 frames (1.033333333 s), expected two of duration, speed and length"}),
      in("animation_beyond_simulation", "[animation]\nduration = \"3 s\"\n", "duration = \"3",
         "animation.duration", {"found 3 s, expected 0 < duration <= [simulation].duration (2 s)"}),
      in("orbit_plain_number_is_rad_per_s", "[animation]\norbit = 10\n", "orbit", "animation.orbit",
         {"found 572.9577951 deg/s, expected -360 <= orbit <= 360 deg/s",
          "a plain number is in rad/s; for deg/s write \"10 deg/s\""}),
      in("crf_60", "[animation]\ncrf = 60\n", "crf", "animation.crf",
         {"found 60, expected an integer 0 <= crf <= 51"}),
      in("crf_fraction", "[animation]\ncrf = 18.5\n", "crf", "animation.crf",
         {"found the number 18.5, expected an integer 0 <= crf <= 51"}),
      in("preset_unknown", "[animation]\npreset = \"fastest\"\n", "preset", "animation.preset",
         {"found \"fastest\", expected one of: \"ultrafast\",", "\"placebo\"",
          "did you mean \"faster\"?"}),
      in("hud_not_bool", "[animation]\nhud = \"on\"\n", "hud", "animation.hud",
         {"expected true or false"}),
      // [[output]]
      in("output_dotdot", "[[output]]\nkind = \"png\"\npath = \"../up.png\"\n", "path",
         "output[0].path", {"found \"../up.png\"", "no '..' component"}),
      in("output_dotdot_inside", "[[output]]\nkind = \"png\"\npath = \"a/../../b.png\"\n", "path",
         "output[0].path", {"no '..' component"}),
      in("output_absolute", "[[output]]\nkind = \"mp4\"\npath = \"/tmp/top.mp4\"\n", "path",
         "output[0].path", {"found \"/tmp/top.mp4\"", "no leading '/'"}),
      in("output_empty_path", "[[output]]\nkind = \"png\"\npath = \"\"\n", "path", "output[0].path",
         {"found an empty path"}),
      in("png_without_png_extension", "[[output]]\nkind = \"png\"\npath = \"still.jpg\"\n", "path",
         "output[0].path",
         {"found \"still.jpg\" for kind = \"png\", expected a file name ending in .png"}),
      in("mp4_named_png", "[[output]]\nkind = \"mp4\"\npath = \"movie.png\"\n", "path",
         "output[0].path", {"expected a file name ending in .mp4"}),
      in("frames_named_png", "[[output]]\nkind = \"frames\"\npath = \"frames.png\"\n", "path",
         "output[0].path", {"expected a folder name inside the output folder"}),
      in("frames_into_output_folder", "[[output]]\nkind = \"frames\"\npath = \"./\"\n", "path",
         "output[0].path", {"expected a folder name inside the output folder"}),
      in("at_beyond_duration", "[[output]]\nkind = \"png\"\npath = \"a.png\"\nat = \"2.5 s\"\n",
         "at =", "output[0].at", {"found 2.5 s, expected 0 <= at <= [simulation].duration (2 s)"}),
      in("at_negative", "[[output]]\nkind = \"png\"\npath = \"a.png\"\nat = -0.1\n",
         "at =", "output[0].at", {"found -0.1 s"}),
      in("at_for_mp4", "[[output]]\nkind = \"mp4\"\npath = \"a.mp4\"\nat = 1\n",
         "at =", "output[0].at",
         {"found 'at' with kind = \"mp4\"", "expected 'at' only for kind = \"png\""}),
      in("output_kind_missing", "[[output]]\npath = \"a.png\"\n", "[[output]]", "output[0].kind",
         {"missing required key 'kind'"}),
      in("output_kind_unknown", "[[output]]\nkind = \"gif\"\npath = \"a.gif\"\n", "kind",
         "output[0].kind", {"found \"gif\", expected one of: \"png\", \"mp4\", \"frames\""}),
      in("output_path_missing", "[[output]]\nkind = \"png\"\n", "[[output]]", "output[0].path",
         {"missing required key 'path'"}),
      in("output_key_typo", "[[output]]\nkind = \"png\"\npath = \"a.png\"\natt = 1\n", "att",
         "output[0].att", {"unknown key 'att'", "did you mean 'at'?"}),
      in("output_odd_size", "[[output]]\nkind = \"png\"\npath = \"a.png\"\nsize = \"1920x1081\"\n",
         "size", "output[0].size", {"found 1920x1081, expected even width and height"}),
      in("output_as_table", "[output]\nkind = \"png\"\npath = \"a.png\"\n", "[output]", "output",
         {"found a table, expected [[output]] tables"}),
      in("output_same_path_twice",
         "[[output]]\nkind = \"png\"\npath = \"a.png\"\n[[output]]\nkind = \"png\"\n"
         "path = \"./a.png\"\nat = 1\n",
         "path = \"./a.png\"", "output[1].path",
         {"found \"a.png\" again, expected each output to have its own path"}),
      in("two_mp4_outputs",
         "[[output]]\nkind = \"mp4\"\npath = \"a.mp4\"\n[[output]]\nkind = \"mp4\" # second\n"
         "path = \"b.mp4\"\n",
         "# second", "output[1].kind",
         {"found a second output of kind = \"mp4\"",
          "expected at most one mp4 and one frames output per scene"}),
      in("gltf_not_glb", "[[output]]\nkind = \"gltf\"\npath = \"top.gltf\"\n", "path",
         "output[0].path",
         {"found \"top.gltf\" for kind = \"gltf\", expected a file name ending in .glb"}),
      in("gltf_outside", "[[output]]\nkind = \"gltf\"\npath = \"../top.glb\"\n", "path",
         "output[0].path", {"expected a path inside the output folder (no '..' component)"}),
      in("gltf_with_size", "[[output]]\nkind = \"gltf\"\npath = \"a.glb\"\nsize = \"640x480\"\n",
         "size", "output[0].size",
         {"found 'size' with kind = \"gltf\"", "(a glTF file has no image size)"}),
      in("gltf_with_at", "[[output]]\nkind = \"gltf\"\npath = \"a.glb\"\nat = 1\n",
         "at =", "output[0].at", {"found 'at' with kind = \"gltf\""}),
      in("two_gltf_outputs",
         "[[output]]\nkind = \"gltf\"\npath = \"a.glb\"\n[[output]]\nkind = \"gltf\" # second\n"
         "path = \"b.glb\"\n",
         "# second", "output[1].kind",
         {"found a second output of kind = \"gltf\"", "expected at most one gltf output"}),
  };
}

INSTANTIATE_TEST_SUITE_P(Cases, RenderRefuse, ::testing::ValuesIn(render_refusals()),
                         [](const ::testing::TestParamInfo<Refusal>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace toptrace::scene

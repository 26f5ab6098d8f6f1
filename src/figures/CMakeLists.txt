# Figures: the paper's figure set (`toptrace figures`) — reads scenes/paper/, asks physics for the
# numbers, viz + render for the 3D panels, plot for the 2D ones, pipeline for the videos, and
# writes the files, the manifest and the page. It composes; it computes no physics of its own.
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED)  # base64 of the page's 3D models

# What the `toptrace` executable needs of the figure set without linking anything that draws:
# Table 1 as text, and a figure scene read and validated as `figures` reads it (its caption, its
# variants, its kind's checks), so that `toptrace check` refuses what `figures` refuses.
add_library(toptrace_figures_text STATIC table1_text.cpp scene_caption.cpp figure_input.cpp
  figure_set_input.cpp)
target_link_libraries(toptrace_figures_text
  PUBLIC toptrace_scene toptrace_physics toptrace_util
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json toptrace_warnings)

add_library(toptrace_figures STATIC
  image_sheet.cpp
  run_record.cpp
  title_band.cpp
  panels_3d.cpp
  potential_figure.cpp
  frequency_figure.cpp
  video_figure.cpp
  motion_viewer.cpp
  viewer_script.cpp
  equivalence_file.cpp
  page.cpp
  figure_set.cpp
  set_folder.cpp
  figure_picture.cpp
  figure_kinds.cpp
  observable_figure.cpp
  plot_keys.cpp
)
target_link_libraries(toptrace_figures
  PUBLIC toptrace_figures_text toptrace_pipeline toptrace_plot toptrace_scene toptrace_render toptrace_media toptrace_viz
         toptrace_gltf toptrace_physics toptrace_options toptrace_util
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto toptrace_warnings)

# Plot: 2D figures (PNG, PDF, SVG, RGBA images) through PLplot's extcairo driver.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(toptrace_plot STATIC
  palette.cpp
  styles.cpp
  markup.cpp
  tick_format.cpp
  validate.cpp
  ranges.cpp
  cairo_raii.cpp
  text_measure.cpp
  plplot_session.cpp
  plplot_version.cpp
  plplot_colors.cpp
  axis_ticks.cpp
  legend.cpp
  placement.cpp
  annotations.cpp
  layout.cpp
  marker_shapes.cpp
  panel_draw.cpp
  figure_draw.cpp
  raster.cpp
  svg_ids.cpp
  output.cpp
  reveal.cpp
)
# PLplot and cairo headers are included by .cpp files only.
target_link_libraries(toptrace_plot
  PUBLIC toptrace_util
  PRIVATE PkgConfig::PLPLOT PkgConfig::CAIRO)

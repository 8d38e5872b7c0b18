# render: offscreen snapshots (OSMesa), plots (PLplot), images (libpng, giflib), text (FreeType) and
# ParaView files, from plain meshes and fields. No Simbody. OSMesa is linked alone through pkg-config
# (never -lGL first: with glvnd's libGL first glGetString returns NULL and images come out blank).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(GIF 5 REQUIRED)

add_library(rtb_render
  colour_map.cpp
  image.cpp
  png_file.cpp
  text_renderer.cpp
  nice_ticks.cpp
  colour_bar.cpp
  camera.cpp
  scene.cpp
  offscreen_context.cpp
  snapshot_options.cpp
  snapshot_renderer.cpp
  contact_sheet.cpp
  gif_file.cpp
  plot_page.cpp
  line_plot.cpp
  map_plot.cpp
  bar_chart.cpp
  vtk_file.cpp
  demo_reflector.cpp
)
target_include_directories(rtb_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rtb_render
  PUBLIC rtb_core Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::PLPLOT PkgConfig::FREETYPE PkgConfig::LIBPNG GIF::GIF)
rtb_warnings(rtb_render)

# A demo that renders sample snapshots and plots of a synthetic 5 m reflector into a folder. No test runs it, so
# the sanitizer build (which builds only what `ctest -L unit` runs) leaves it out.
if(NOT RTB_SANITIZE)
  add_executable(rtb_render_demo render_demo.cpp)
  target_link_libraries(rtb_render_demo PRIVATE rtb_render)
  rtb_warnings(rtb_render_demo)
endif()

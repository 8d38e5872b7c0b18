# rf: electrical performance of the reflector from its deformed surface (docs/pattern.md): feed illumination,
# aperture field of a paraboloid, far-field pattern by direct summation or FFT (FFTW3), pattern figures.
# Depends on core and Eigen only (and FFTW3 from Debian).
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
add_library(rtb_rf
  feed_illumination.cpp
  reflector_aperture.cpp
  far_field.cpp
  pattern_figures.cpp
)
target_include_directories(rtb_rf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rtb_rf PUBLIC rtb_core Eigen3::Eigen PRIVATE PkgConfig::FFTW3 fmt::fmt)
rtb_warnings(rtb_rf)

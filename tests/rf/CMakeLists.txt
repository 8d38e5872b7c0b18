# rf: the far-field pattern against closed forms (uniform and tapered circular apertures, beam steering, Ruze's
# law over random surfaces), the FFT against direct summation, the reflector's feed and spillover.
rtb_test(rf_tests LABEL unit
  SOURCES circular_aperture_test.cpp beam_steering_test.cpp ruze_statistics_test.cpp reflector_feed_test.cpp
  LIBS rtb_rf)

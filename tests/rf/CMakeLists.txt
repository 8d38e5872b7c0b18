# rf: the far-field pattern against closed forms (uniform and tapered circular apertures, beam steering, Ruze's
# law over random surfaces), the FFT against direct summation, the reflector's feed and spillover.
rtb_test(rf_tests LABEL unit
  SOURCES circular_aperture_test.cpp beam_steering_test.cpp ruze_statistics_test.cpp reflector_feed_test.cpp
    offset_reflector_test.cpp far_field_line_test.cpp
  LIBS rtb_rf)

# `rtb pattern` on the command line: the JSON keys of docs/pattern.md on the equinox case (one truth-plant solve,
# ~15 s: validation label), no NaN (nlohmann writes a non-finite number as null), and bad options as exit 2.
if(TARGET rtb)
  rtb_cli_test(PatternCli.EquinoxJson validation 0
    "\"first_sidelobe_db\": -.*\"frequency_ghz\": 183.31,.*\"gain_loss_db\": .*\"hpbw_deg\": .*\"peak_gain_dbi\": .*\"pointing_error_deg\": \\["
    null pattern --frequency-ghz 183.31 --json)
  rtb_cli_test(PatternCli.ZeroFrequencyIsExit2 unit 2 "--frequency-ghz 0: a frequency must be a finite number > 0" ""
    pattern --frequency-ghz 0)
  rtb_cli_test(PatternCli.PositiveTaperIsExit2 unit 2 "--edge-taper-db 3: the edge illumination must be < 0 dB" ""
    pattern --edge-taper-db 3)
  rtb_cli_test(PatternCli.TaperWeakerThanSpreadingIsExit2 validation 2
    "edge_taper_db -0.5: the spherical spreading loss alone tapers the rim by" "" pattern --edge-taper-db -0.5)
  rtb_cli_test(PatternCli.BadSubdivisionsIsExit2 unit 2 "--subdivisions 0: expected 1 .. 32" "" pattern --subdivisions 0)
  rtb_cli_test(PatternCli.BadHourIsExit2 unit 2 "--hour: thermal case: hour = 25 must be" "" pattern --hour 25)
  rtb_cli_test(PatternCli.FlatDescriptionIsExit2 unit 2 "surface is flat" ""
    pattern --config ${PROJECT_SOURCE_DIR}/examples/validation/ss_plate_uniform.json)
  # The selectors of the initial state: a load case of the description, or a season and hour (their values echoed
  # in the JSON), and bad values as exit 2 naming the option.
  rtb_cli_test(PatternCli.LoadCaseJson validation 0
    "\"frequency_ghz\": 54(\\.0)?,.*\"load_case\": \"LL4_100V\".*\"pointing_error_deg\": \\[[^],]+,[^],]+\\]" null
    pattern --load-case LL4_100V --frequency-ghz 54 --json)
  rtb_cli_test(PatternCli.SeasonHourJson validation 0
    "\"frequency_ghz\": 118.75,.*\"hour\": 6(\\.0)?,.*\"season\": \"summer_solstice\"" null
    pattern --season summer --hour 6 --frequency-ghz 118.75 --json)
  rtb_cli_test(PatternCli.UnknownLoadCaseIsExit2 unit 2
    "--load-case NOPE: the description has no such load case \\(load cases: .*LL4_100V" "" pattern --load-case NOPE)
  rtb_cli_test(PatternCli.LoadCaseWithSeasonIsExit2 unit 2 "--load-case excludes --season" ""
    pattern --load-case LL4_100V --season summer)
  rtb_cli_test(PatternCli.BadSeasonIsExit2 unit 2 "--season: thermal season 'spring'" "" pattern --season spring)
  rtb_cli_test(PatternCli.NonNumericFrequencyIsExit2 unit 2 "--frequency-ghz" "" pattern --frequency-ghz high)
endif()

# Thermal load cases on the truth plant: free-expansion and thermal-curvature validation of the coupling, and
# the "thermal" section reader.
rtb_test(thermal_load_tests LABEL validation SOURCES thermal_load_test.cpp LIBS rtb_thermal_load)
# Closed-loop shape adjustment on the truth plant (issue 6): linear loop theory, least-squares bound, stroke limits.
rtb_test(adjustment_tests LABEL validation SOURCES adjustment_test.cpp LIBS rtb_verify)

# `rtb adjust` on the command line: exit codes and the issue-6 JSON keys (tests/lqr/run_cli.cmake runs one command).
if(TARGET rtb)
  function(rtb_adjust_cli_test name rc regex)
    add_test(NAME AdjustCli.${name}
             COMMAND ${CMAKE_COMMAND} -DRTB=$<TARGET_FILE:rtb> "-DARGS=${ARGN}" -DEXPECT_RC=${rc}
                     "-DEXPECT_REGEX=${regex}" -P ${PROJECT_SOURCE_DIR}/tests/lqr/run_cli.cmake)
    set_tests_properties(AdjustCli.${name} PROPERTIES LABELS validation)
  endfunction()
  rtb_adjust_cli_test(UnknownPlateIsExit2 2 "--plate nowhere: the description has no such plate" adjust --plate nowhere)
  rtb_adjust_cli_test(UnknownControllerIsExit2 2 "--controller" adjust --controller pid)
  rtb_adjust_cli_test(MissingConfigIsExit2 2 "no_such_file.json" adjust --config no_such_file.json)
  rtb_adjust_cli_test(Json 0
    "\"adjustments\": 2.*\"max_voltage_v\":.*\"plate\": \"lower_left\".*\"rms_nodes_after_m\":.*\"rms_nodes_before_m\":.*\"rms_panel_after_m\":.*\"rms_panel_before_m\":.*\"steps\": \\[.*\"k\": 0.*\"rms_nodes_m\":.*\"rms_panel_m\":"
    adjust --plate lower_left --steps 2 --json)
endif()
# The main job's validation table: each case within the bound it reports.
rtb_test(validation_suite_tests LABEL validation SOURCES validation_suite_test.cpp LIBS rtb_verify)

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
# The model-versus-truth procedure of issue 4 on the truth plant (lower_left models, a simply supported plate).
rtb_test(plate_models_tests LABEL validation SOURCES plate_models_test.cpp LIBS rtb_verify)

# `rtb model` and `rtb compare`: JSON keys, no NaN (nlohmann writes a non-finite number as null), exit 2 for an
# unknown plate.
if(TARGET rtb)
  function(rtb_model_cli_test name rc regex)
    add_test(NAME ModelCli.${name}
             COMMAND ${CMAKE_COMMAND} -DRTB=$<TARGET_FILE:rtb> "-DARGS=${ARGN}" -DEXPECT_RC=${rc}
                     "-DEXPECT_REGEX=${regex}" "-DFORBID_REGEX=null"
                     -P ${PROJECT_SOURCE_DIR}/tests/lqr/run_cli.cmake)
    set_tests_properties(ModelCli.${name} PROPERTIES LABELS validation)
  endfunction()
  rtb_model_cli_test(ModelJson 0
                     "\"Z\": \\[.*\"condition_number\":.*\"fit_rms_rel\":.*\"method\": \"paper\".*\"modes_used\": \\[.*\"plate\": \"lower_left\""
                     model --plate lower_left --json)
  rtb_model_cli_test(ModelResidualJson 0 "\"method\": \"modal_residual\""
                     model --plate lower_left --method modal_residual --json)
  rtb_model_cli_test(CompareJson 0
                     "\"cases\": \\[.*\"methods\": {.*\"measured\": {.*\"correlation\":.*\"max_node_rel_error\":.*\"rel_error_fro\":.*\"modal\": {.*\"paper\": {.*\"nodal\": {.*\"plate\": \"lower_left\""
                     compare --plate lower_left --json)
  rtb_model_cli_test(CompareAllPlatesJson 0
                     "\"plates\": \\[.*\"plate\": \"retainer\".*\"plate\": \"lower_left\".*\"plate\": \"upper_left\".*\"plate\": \"lower_right\".*\"plate\": \"upper_right\""
                     compare --plate all --json)
  rtb_model_cli_test(ModelAllIsExit2 2 "builds one plate" model --plate all)
  rtb_model_cli_test(CompareUnknownPlateIsExit2 2 "no such plate" compare --plate nosuch)
  rtb_model_cli_test(ModelUnknownPlateIsExit2 2 "no such plate" model --plate nosuch --json)
endif()

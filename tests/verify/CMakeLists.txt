# Thermal load cases on the truth plant: free-expansion and thermal-curvature validation of the coupling, and
# the "thermal" section reader.
rtb_test(thermal_load_tests LABEL validation SOURCES thermal_load_test.cpp LIBS rtb_thermal_load)
# Closed-loop shape adjustment on the truth plant (issue 6): linear loop theory, least-squares bound, stroke limits.
rtb_test(adjustment_tests LABEL validation SOURCES adjustment_test.cpp LIBS rtb_verify)

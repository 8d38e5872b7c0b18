# Runs one `rtb` command line and checks its exit code and output.
# -DRTB=<path> -DARGS=<;-list> -DEXPECT_RC=<int> -DEXPECT_REGEX=<regex matched against stdout+stderr>
# [-DFORBID_REGEX=<regex that must not match stdout>]
execute_process(COMMAND ${RTB} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match '${EXPECT_REGEX}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED FORBID_REGEX AND "${out}" MATCHES "${FORBID_REGEX}")
  message(FATAL_ERROR "output matches the forbidden '${FORBID_REGEX}' (${CMAKE_MATCH_0})\nstdout:\n${out}")
endif()

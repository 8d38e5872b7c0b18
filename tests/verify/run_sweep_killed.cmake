# `rtb sweep` killed midway (SIGKILL from timeout(1) after 4 s, workers included) and restarted into the same folder
# gives the same results.csv as a sweep run without interruption, and the restart reports the tasks it resumed.
# -DRTB=<path> -DCAMPAIGN=<file> -DPARENT=<folder>
file(REMOVE_RECURSE ${PARENT}/sweep_killed ${PARENT}/sweep_whole)
execute_process(COMMAND timeout -s KILL 4 ${RTB} sweep ${CAMPAIGN} --out ${PARENT}/sweep_killed --jobs 2
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(EXISTS ${PARENT}/sweep_killed/results.csv)
  message(FATAL_ERROR "the sweep finished within 4 s: the test did not interrupt it (make the campaign larger)")
endif()
file(GLOB rows ${PARENT}/sweep_killed/journal/tasks/task_*.csv)
list(LENGTH rows done_before)
execute_process(COMMAND ${RTB} sweep ${CAMPAIGN} --out ${PARENT}/sweep_killed --jobs 2 --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE restarted ERROR_VARIABLE stderr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "restart failed (${rc}):\n${stderr}")
endif()
if(NOT restarted MATCHES "\"resumed\": ${done_before},")
  message(FATAL_ERROR "the restart did not resume the ${done_before} finished tasks:\n${restarted}")
endif()
execute_process(COMMAND ${RTB} sweep ${CAMPAIGN} --out ${PARENT}/sweep_whole --jobs 1 RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE stderr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "uninterrupted sweep failed (${rc}):\n${stderr}")
endif()
file(READ ${PARENT}/sweep_killed/results.csv a)
file(READ ${PARENT}/sweep_whole/results.csv b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the restarted sweep's table differs from the uninterrupted one")
endif()
message(STATUS "killed after ${done_before} tasks, restarted: same table")

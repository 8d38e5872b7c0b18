# `rtb sweep` killed midway (SIGKILL to the parent as soon as two task rows are in the journal; the workers die with
# it) and restarted into the same folder gives the same results.csv as a sweep run without interruption, and the
# restart reports the tasks it resumed.
# -DRTB=<path> -DCAMPAIGN=<file> -DPARENT=<folder>
set(killed ${PARENT}/sweep_killed)
file(REMOVE_RECURSE ${killed} ${PARENT}/sweep_whole)
execute_process(COMMAND sh -c "'${RTB}' sweep '${CAMPAIGN}' --out '${killed}' --jobs 2 2>/dev/null & pid=$!; \
while [ \"$(ls '${killed}/journal/tasks' 2>/dev/null | grep -c '^task_')\" -lt 2 ]; do \
  kill -0 $pid 2>/dev/null || exit 1; sleep 0.1; done; kill -KILL $pid; wait $pid; exit 0"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the sweep ended before two tasks were done (${rc})")
endif()
if(EXISTS ${killed}/results.csv)
  message(FATAL_ERROR "the sweep finished before the kill: the test did not interrupt it (make the campaign larger)")
endif()
file(GLOB rows ${killed}/journal/tasks/task_*.csv)
list(LENGTH rows done_before)
execute_process(COMMAND ${RTB} sweep ${CAMPAIGN} --out ${killed} --jobs 2 --json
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
file(READ ${killed}/results.csv a)
file(READ ${PARENT}/sweep_whole/results.csv b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the restarted sweep's table differs from the uninterrupted one")
endif()
message(STATUS "killed after ${done_before} tasks, restarted: same table")

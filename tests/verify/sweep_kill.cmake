# kill_sweep_midway(<sh command line> <out folder> <victim>): starts the sweep command in the background, waits until
# two task rows are in <out>/journal/tasks and SIGKILLs <victim>: "launcher" (the started process itself: `rtb sweep`
# whose forked workers die with it) or "child" (its first child: one rank under mpirun, which then ends the job);
# waits for the started process to end. Fails when the sweep ended before two rows or had finished before the kill.
# Included by run_sweep_killed.cmake and run_sweep_mpi.cmake.
function(kill_sweep_midway command out victim)
  # The children are read from every /proc/PID/stat through cat: a process that ends between the glob and the read
  # is skipped (awk given the files itself stops at the first one that has gone, and the list came out empty under
  # load). The first rank may not be forked yet when the rows appear: looked for again for up to 10 s.
  set(list_children "children=$(cat /proc/[0-9]*/stat 2>/dev/null | awk -v p=$pid '$4 == p {print $1}')")
  if(victim STREQUAL "child")
    set(target "$(echo $children | cut -d' ' -f1)")
    set(find_children "n=0; ${list_children}; while [ -z \"$children\" ] && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); ${list_children}; done")
  else()
    set(target "$pid")
    set(find_children "${list_children}")
  endif()
  # The children of the started process (the ranks under mpirun) are waited for too (at most 30 s, zombies not
  # counted): a rank that outlived mpirun could still write a row after the rows are counted.
  execute_process(COMMAND sh -c "${command} >/dev/null 2>&1 & pid=$!; \
while [ \"$(ls '${out}/journal/tasks' 2>/dev/null | grep -c '^task_')\" -lt 2 ]; do \
  kill -0 $pid 2>/dev/null || exit 1; sleep 0.1; done; \
${find_children}; \
victim=${target}; [ -n \"$victim\" ] || exit 2; kill -KILL $victim; wait $pid; \
for c in $children; do n=0; while [ $n -lt 300 ] && [ -e /proc/$c ] && ! grep -q '^[0-9]* ([^)]*) Z' /proc/$c/stat 2>/dev/null; do \
  n=$((n + 1)); sleep 0.1; done; done; exit 0"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the sweep ended before two tasks were done, or its ${victim} was not found (${rc})")
  endif()
  if(EXISTS ${out}/results.csv)
    message(FATAL_ERROR "the sweep finished before the kill: the test did not interrupt it (make the campaign larger)")
  endif()
endfunction()

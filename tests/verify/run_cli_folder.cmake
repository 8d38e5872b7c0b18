# Runs one `rtb` command line that must fail on its output folder, and checks the exit code, the message and
# that nothing half-written was left: no staging folder beside the output folder, and the output folder either
# absent (EXPECT_ABSENT) or still holding the file KEEP with its contents.
# -DRTB=<path> -DARGS=<;-list> -DEXPECT_RC=<int> -DEXPECT_REGEX=<regex> -DOUT=<out folder> -DPARENT=<its parent>
# [-DEXPECT_ABSENT=<path>] [-DKEEP=<file that must still exist>] [-DSETUP=foreign|readonly]
if(SETUP STREQUAL "foreign")
  file(REMOVE_RECURSE ${OUT})
  file(MAKE_DIRECTORY ${OUT})
  file(WRITE ${OUT}/notes.txt "not a report")
elseif(SETUP STREQUAL "readonly")
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(uid STREQUAL "0")
    # root may write into any folder: permissions cannot make one unwritable, so this case cannot be run.
    message("skipped: running as root")
    return()
  endif()
  file(REMOVE_RECURSE ${PARENT})
  file(MAKE_DIRECTORY ${PARENT})
  execute_process(COMMAND chmod 0555 ${PARENT})
endif()
# Exit code and message as for every CLI test (a failure there leaves the read-only folder empty, and the next
# run removes it).
include(${CMAKE_CURRENT_LIST_DIR}/../lqr/run_cli.cmake)
if(SETUP STREQUAL "readonly")
  execute_process(COMMAND chmod 0755 ${PARENT})
endif()
get_filename_component(name ${OUT} NAME)
if(IS_DIRECTORY ${PARENT})
  # Only this output's staging names: other tests may be writing beside it at the same time.
  file(GLOB staging LIST_DIRECTORIES true "${PARENT}/.${name}.staging-*" "${PARENT}/.${name}.old-*")
  if(staging)
    message(FATAL_ERROR "half-written folders left behind: ${staging}")
  endif()
endif()
if(DEFINED EXPECT_ABSENT AND EXISTS ${EXPECT_ABSENT})
  message(FATAL_ERROR "${EXPECT_ABSENT} was created by a failed run")
endif()
if(DEFINED KEEP)
  file(READ ${KEEP} kept)
  if(NOT kept STREQUAL "not a report")
    message(FATAL_ERROR "${KEEP} was changed by a refused run")
  endif()
endif()

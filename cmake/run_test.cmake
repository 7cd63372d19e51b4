# Runs one ifem test (deal.II style):
#   1. run TEST_COMMAND (a ;-list) in TEST_DIR, stdout to TEST_DIR/output
#   2. fail on a non-zero exit code (the test's own assertions)
#   3. if EXPECTED names a stored result, compare RESULT_FILE (default: the
#      captured stdout) with it by numdiff, relative/absolute tolerances
#      NUMDIFF_REL / NUMDIFF_ABS.
#   EXPECT_FAILURE=regex turns it into a test of bad input.
# The command arrives with its list separators escaped (\;) so that it
# survives add_test(); turn it back into a list.
string(REPLACE "\\;" ";" TEST_COMMAND "${TEST_COMMAND}")
file(REMOVE_RECURSE ${TEST_DIR})
file(MAKE_DIRECTORY ${TEST_DIR})
execute_process(COMMAND ${TEST_COMMAND}
  WORKING_DIRECTORY ${TEST_DIR}
  OUTPUT_FILE ${TEST_DIR}/output
  ERROR_FILE ${TEST_DIR}/error
  RESULT_VARIABLE _rc)
file(READ ${TEST_DIR}/output _out)
file(READ ${TEST_DIR}/error _err)
message("${_out}")
if(EXPECT_FAILURE)
  # A test of bad input: the run must stop with a non-zero exit code and a
  # message that matches EXPECT_FAILURE (a regular expression).
  message("${_err}")
  if("${_rc}" STREQUAL "0")
    message(FATAL_ERROR "the run succeeded, but it was expected to fail")
  endif()
  if(NOT "${_out}${_err}" MATCHES "${EXPECT_FAILURE}")
    message(FATAL_ERROR "the error message does not match '${EXPECT_FAILURE}'")
  endif()
  message("failed as expected, exit code ${_rc}")
  return()
endif()
if(NOT "${_rc}" STREQUAL "0")
  message("${_err}")
  message(FATAL_ERROR "test command failed with exit code ${_rc}")
endif()
if(EXPECTED)
  if(NOT RESULT_FILE)
    set(RESULT_FILE ${TEST_DIR}/output)
  else()
    set(RESULT_FILE ${TEST_DIR}/${RESULT_FILE})
  endif()
  if(NOT NUMDIFF_REL)
    set(NUMDIFF_REL 1e-6)
  endif()
  if(NOT NUMDIFF_ABS)
    set(NUMDIFF_ABS 1e-10)
  endif()
  execute_process(COMMAND ${NUMDIFF} -q -r ${NUMDIFF_REL} -a ${NUMDIFF_ABS}
      -s " \t\n,;:=()[]|" ${RESULT_FILE} ${EXPECTED}
    RESULT_VARIABLE _diff)
  if(NOT "${_diff}" STREQUAL "0")
    execute_process(COMMAND ${NUMDIFF} -r ${NUMDIFF_REL} -a ${NUMDIFF_ABS}
      -s " \t\n,;:=()[]|" ${RESULT_FILE} ${EXPECTED})
    message(FATAL_ERROR "${RESULT_FILE} differs from ${EXPECTED}")
  endif()
endif()

# Builds TARGET in BUILD_DIR and checks the outcome (the Layers tests of CMakeLists.txt):
#   EXPECT=success  the build succeeds;
#   EXPECT=missing  the build fails, and only because HEADER (a header that exists under
#                   SOURCE_DIR/src) is not found: the compiler's "not found" error names it.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(log "${out}${err}")
if(EXPECT STREQUAL "success")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building ${TARGET} failed (exit ${rc}):\n${log}")
  endif()
  message(STATUS "${TARGET} builds")
elseif(EXPECT STREQUAL "missing")
  if(NOT EXISTS ${SOURCE_DIR}/src/${HEADER})
    message(FATAL_ERROR "the probe's header src/${HEADER} does not exist: choose another")
  endif()
  if(rc EQUAL 0)
    message(FATAL_ERROR "building ${TARGET} succeeded: its include of ${HEADER} was not refused")
  endif()
  string(REGEX REPLACE "([.+])" "\\\\\\1" header_re "${HEADER}")
  # GCC: "fatal error: cli/exit_status.hpp: No such file or directory"; clang:
  # "fatal error: 'cli/exit_status.hpp' file not found".
  if(NOT log MATCHES "${header_re}: No such file or directory" AND NOT log MATCHES "'${header_re}' file not found")
    message(FATAL_ERROR "building ${TARGET} failed, but not for want of ${HEADER}:\n${log}")
  endif()
  message(STATUS "${TARGET}: ${HEADER} not found in its layer, as it must be")
else()
  message(FATAL_ERROR "EXPECT must be success or missing, not '${EXPECT}'")
endif()

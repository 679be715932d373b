# Runs COMMAND ('|'-separated) and passes only if it exits with EXPECT_EXIT
# and its output matches EXPECT_OUTPUT: a test that the failure paths fail.
string(REPLACE "|" ";" command "${COMMAND}")
execute_process(COMMAND ${command} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "expected exit status ${EXPECT_EXIT}, got '${rc}'")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "expected output matching '${EXPECT_OUTPUT}'")
endif()
message("exit status ${rc} as expected")

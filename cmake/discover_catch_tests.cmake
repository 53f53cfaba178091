# Run at build time (after a test executable is linked): lists its Catch2 test cases and
# writes one ctest test per case, named "LABEL: case", with labels LABEL;exercise for cases
# tagged [exercise] and LABEL;framework for the rest. Written for both Catch2 v2 and v3.
foreach(var EXE LABEL OUT CATCH_MAJOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "discover_catch_tests.cmake: -D${var}=... is required")
  endif()
endforeach()

if(CATCH_MAJOR GREATER_EQUAL 3)
  set(list_args --list-tests --verbosity quiet)
else()
  set(list_args --list-test-names-only)
endif()

set(script "")
foreach(kind exercise framework)
  if(kind STREQUAL "exercise")
    set(spec "[exercise]")
  else()
    set(spec "~[exercise]")
  endif()
  execute_process(COMMAND "${EXE}" "${spec}" ${list_args}
                  OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
  if(rc LESS 0 OR rc MATCHES "[A-Za-z]")
    message(FATAL_ERROR "${EXE} could not list its tests: ${rc}")
  endif()
  string(REPLACE ";" "\\;" listing "${listing}")
  string(REPLACE "\n" ";" listing "${listing}")
  foreach(name IN LISTS listing)
    string(STRIP "${name}" name)
    if(name STREQUAL "")
      continue()
    endif()
    # Catch2 reads , [ ] and \ in a test spec as syntax; escape them to select by name.
    set(selector "${name}")
    foreach(char \\ , [ ])
      string(REPLACE "${char}" "\\${char}" selector "${selector}")
    endforeach()
    string(APPEND script
      "add_test([==[${LABEL}: ${name}]==] [==[${EXE}]==] [==[${selector}]==] --abortx 3)\n"
      "set_tests_properties([==[${LABEL}: ${name}]==] PROPERTIES LABELS [==[${LABEL};${kind}]==])\n")
  endforeach()
endforeach()
file(WRITE "${OUT}" "${script}")

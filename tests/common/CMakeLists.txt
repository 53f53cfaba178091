rt_test_executable(test_common LABEL common
  SOURCES interval_test.cpp image_test.cpp camera_spec_test.cpp cli_test.cpp
          floating_point_test.cpp todo_test.cpp progress_report_test.cpp
          mesh_test.cpp basis_test.cpp exact_test.cpp search_test.cpp
          looks_like_test.cpp
  LINK rt_common rt_progress_report)

# A check written as a CMake script: ctest runs `cmake -D... -P SCRIPT` (labels common and
# framework); PASS, where given, is what its output must match (a check run on a fixture that
# it must fail on, each flagged line named).
function(rt_script_test name)
  cmake_parse_arguments(PARSE_ARGV 1 check "" "SCRIPT;PASS" "DEFINES")
  add_test(NAME "${name}" COMMAND ${CMAKE_COMMAND} ${check_DEFINES} -P ${check_SCRIPT})
  set_tests_properties("${name}" PROPERTIES LABELS "common;framework")
  if(check_PASS)
    set_tests_properties("${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${check_PASS}")
  endif()
endfunction()

# Tests reach Catch2 only through tests/support/rt_test.h (Catch2 2 and 3 differ).
rt_script_test("common: tests reach Catch2 only through rt_test.h"
  SCRIPT ${PROJECT_SOURCE_DIR}/cmake/check_catch2_api.cmake
  DEFINES -DROOT=${PROJECT_SOURCE_DIR}/tests "-DSKIP=support|common/catch2_api_fixtures")
# ... and the check can fail: a fixture with one version-specific name per line is flagged.
rt_script_test("common: the Catch2 check flags each version-specific name"
  SCRIPT ${PROJECT_SOURCE_DIR}/cmake/check_catch2_api.cmake
  DEFINES -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/catch2_api_fixtures
  PASS "names_catch2_directly.cpp:3:.*names_catch2_directly.cpp:8:.*names_catch2_directly.cpp:9:.*names_catch2_directly.cpp:10:.*names_catch2_directly.cpp:11:.*5 line")

# A typical mistake's edit applies however clang-format lays out the solution (cmake/RtEdit.cmake).
rt_script_test("common: a typical mistake's edit applies however the solution is formatted"
  SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/edit_test.cmake
  DEFINES -DROOT=${PROJECT_SOURCE_DIR})

# The structure drawn from the code: every include and link points to common/ or an earlier
# chapter (cmake/check_structure.cmake prints the arrows, and each offending line as FILE:LINE).
rt_script_test("common: each chapter builds only on common/ and earlier chapters"
  SCRIPT ${PROJECT_SOURCE_DIR}/cmake/check_structure.cmake
  DEFINES -DROOT=${PROJECT_SOURCE_DIR} -DSKIP=tests/common/structure_fixtures)
# ... and the check can fail: each marked line of the fixture tree is flagged, with its line.
string(CONCAT structure_flags "02_early/CMakeLists.txt:2: .*02_early/early.h:2: .*"
              "05_late/late.h:4: .*common/include/rt/common.h:2: .*"
              "tests/ch02/early_test.cpp:3: .*tests/ch02/early_test.cpp:4: .*"
              "tests/support/support.h:2: .*7 line")
rt_script_test("common: the structure check flags each arrow to a later chapter"
  SCRIPT ${PROJECT_SOURCE_DIR}/cmake/check_structure.cmake
  DEFINES -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/structure_fixtures
  PASS "${structure_flags}")

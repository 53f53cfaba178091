rt_test_executable(test_common LABEL common
  SOURCES interval_test.cpp image_test.cpp camera_spec_test.cpp cli_test.cpp
          floating_point_test.cpp todo_test.cpp progress_report_test.cpp
          mesh_test.cpp basis_test.cpp exact_test.cpp search_test.cpp
          looks_like_test.cpp
  LINK rt_common rt_progress_report)

# Tests reach Catch2 only through tests/support/rt_test.h (Catch2 2 and 3 differ).
add_test(NAME "common: tests reach Catch2 only through rt_test.h"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/tests
                 "-DSKIP=support|common/catch2_api_fixtures"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_catch2_api.cmake)
# ... and the check can fail: a fixture with one version-specific name per line is flagged.
add_test(NAME "common: the Catch2 check flags each version-specific name"
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/catch2_api_fixtures
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_catch2_api.cmake)
set_tests_properties("common: tests reach Catch2 only through rt_test.h"
                     PROPERTIES LABELS "common;framework")
set_tests_properties("common: the Catch2 check flags each version-specific name"
                     PROPERTIES LABELS "common;framework"
                     PASS_REGULAR_EXPRESSION "names_catch2_directly.cpp:3:.*names_catch2_directly.cpp:8:.*names_catch2_directly.cpp:9:.*names_catch2_directly.cpp:10:.*names_catch2_directly.cpp:11:.*5 line")
# A typical mistake's edit applies however clang-format lays out the solution (cmake/RtEdit.cmake).
add_test(NAME "common: a typical mistake's edit applies however the solution is formatted"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/edit_test.cmake)
set_tests_properties("common: a typical mistake's edit applies however the solution is formatted"
                     PROPERTIES LABELS "common;framework")
# The structure drawn from the code: every include and link points to common/ or an earlier
# chapter (cmake/check_structure.cmake prints the arrows, and each offending line as FILE:LINE).
add_test(NAME "common: each chapter builds only on common/ and earlier chapters"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -DSKIP=tests/common/structure_fixtures
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_structure.cmake)
# ... and the check can fail: each marked line of the fixture tree is flagged, with its line.
add_test(NAME "common: the structure check flags each arrow to a later chapter"
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/structure_fixtures
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_structure.cmake)
set_tests_properties("common: each chapter builds only on common/ and earlier chapters"
                     PROPERTIES LABELS "common;framework")
string(CONCAT structure_flags "02_early/CMakeLists.txt:2: .*02_early/early.h:2: .*"
              "05_late/late.h:4: .*common/include/rt/common.h:2: .*"
              "tests/ch02/early_test.cpp:3: .*tests/ch02/early_test.cpp:4: .*"
              "tests/support/support.h:2: .*7 line")
set_tests_properties("common: the structure check flags each arrow to a later chapter"
                     PROPERTIES LABELS "common;framework" PASS_REGULAR_EXPRESSION "${structure_flags}")

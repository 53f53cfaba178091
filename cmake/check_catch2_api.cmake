# Tests reach Catch2 only through tests/support/rt_test.h, which adapts to Catch2 2 and 3.
# This script fails when a test file under ROOT names a Catch2 header or an API that exists
# in only one of the two versions (a test that builds here could then break for students
# with the other one). Run by ctest (label common); ROOT and SKIP (|-separated folders) given.
#   cmake -DROOT=tests -DSKIP="tests/support|tests/common/catch2_api_fixtures" -P cmake/check_catch2_api.cmake
foreach(var ROOT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_catch2_api.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" skip "${SKIP}")

# Each pattern with what to write instead. Macros shared by both versions (TEST_CASE, CHECK,
# CHECK_THAT, INFO, GENERATE, ...) are fine; these are not.
set(patterns
  "Catch::"                 "a Catch2 name differs between versions (Catch::Contains is Catch::Matchers::ContainsSubstring in 3): use rt::test::contains, starts_with, ends_with or matches_regex, or add an adapter to rt_test.h"
  "catch2/"                 "include \"rt_test.h\", not a Catch2 header (their names differ between 2 and 3)"
  "(^|[^A-Za-z_:])Approx[ (]" "Approx is global in Catch2 2 and Catch::Approx in 3: compare with a named tolerance (std::abs(a - b) <= k_...)"
  "(^|[^A-Za-z_:])(Contains|ContainsSubstring|StartsWith|EndsWith|Matches|WithinAbs|WithinRel|WithinULP)[ (]" "a Catch2 matcher by its own name: use rt::test::contains, starts_with, ends_with or matches_regex (rt_test.h)"
  "(^|[^A-Za-z_])SKIP[ (]"  "SKIP exists only in Catch2 3.3 and newer"
  "BENCHMARK"               "Catch2 2 needs CATCH_CONFIG_ENABLE_BENCHMARKING for BENCHMARK; measure in a chapter's executable, never in a test")

file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE "${ROOT}" "${ROOT}/*.cpp" "${ROOT}/*.h" "${ROOT}/*.hpp")
set(found 0)
list(LENGTH patterns count)
math(EXPR last "${count} - 1")
foreach(file IN LISTS files)
  set(skipped OFF)
  foreach(folder IN LISTS skip)
    if("${ROOT}/${file}" MATCHES "^${folder}/" OR "${file}" MATCHES "^${folder}/")
      set(skipped ON)
    endif()
  endforeach()
  if(skipped)
    continue()
  endif()
  file(STRINGS "${ROOT}/${file}" lines)
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    string(REGEX REPLACE "//.*$" "" code "${line}")  # a comment may name them
    foreach(i RANGE 0 ${last} 2)
      list(GET patterns ${i} pattern)
      if(code MATCHES "${pattern}")
        math(EXPR j "${i} + 1")
        list(GET patterns ${j} advice)
        string(STRIP "${code}" shown)
        message("${file}:${number}: ${shown}\n    ${advice}")
        math(EXPR found "${found} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()
if(found GREATER 0)
  message(FATAL_ERROR "${found} line(s) name Catch2 directly: tests reach Catch2 only through tests/support/rt_test.h")
endif()
list(LENGTH files checked)
message("checked ${checked} files under ${ROOT}: every test reaches Catch2 through rt_test.h")

# A command-line test that stops at an unfinished exercise prints this line
# (cmake/expect_command.cmake): ctest then reports it as skipped, waiting for the exercise.
set(RT_WAITING_FOR_EXERCISE "\\[rt-progress\\] NOT IMPLEMENTED")

# rt_test_executable(NAME LABEL SOURCES... LINK libs...)
#
# One Catch2 executable; every TEST_CASE becomes one ctest test named "LABEL: <name>".
# Test cases tagged [exercise] check a student's code and get the labels LABEL;exercise;
# all others check the framework and get LABEL;framework. tools/progress reads the labels.

add_library(rt_test_support STATIC "${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp")
target_include_directories(rt_test_support PUBLIC "${PROJECT_SOURCE_DIR}/tests")  # "support/rt_test.h", "ch02/..."
# Catch2 breaks a message's lines at its console width, also after '.', '-' and '/': at the
# default 80 it cut the numbers a student should paste back and the links to the pages. The
# width is part of Catch2's own compiled code: with Catch2 2 (one header) the tests compile
# Catch2's main themselves (test_support.cpp) with this width in every file; Catch2 3 was
# given it when it was built (tools/catch2_3_glm_1.sh builds it so), or keeps its own.
set(RT_CATCH2_CONSOLE_WIDTH 120)
if(RT_CATCH2_MAJOR LESS 3)
  target_link_libraries(rt_test_support PUBLIC rt_common Catch2::Catch2)
  target_compile_definitions(rt_test_support PUBLIC CATCH_CONFIG_CONSOLE_WIDTH=${RT_CATCH2_CONSOLE_WIDTH}
                                             PRIVATE RT_CATCH2_MAIN_HERE=1)
else()
  target_link_libraries(rt_test_support PUBLIC rt_common Catch2::Catch2WithMain)
endif()
target_compile_definitions(rt_test_support PUBLIC RT_CATCH2_MAJOR=${RT_CATCH2_MAJOR})

function(rt_test_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 t "" "LABEL" "SOURCES;LINK")
  add_executable(${name} ${t_SOURCES})
  target_link_libraries(${name} PRIVATE rt_test_support ${t_LINK})
  # Catch2's own catch_discover_tests loses a trailing space in a prefix and cannot give a
  # test two labels; this does the same job in a few lines (cmake/discover_catch_tests.cmake).
  set(tests_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_tests.cmake")
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND "${CMAKE_COMMAND}" -DEXE=$<TARGET_FILE:${name}> -DLABEL=${t_LABEL}
            -DOUT=${tests_file} -DCATCH_MAJOR=${RT_CATCH2_MAJOR}
            -P "${PROJECT_SOURCE_DIR}/cmake/discover_catch_tests.cmake"
    BYPRODUCTS "${tests_file}"
    VERBATIM)
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_include.cmake")
  file(WRITE "${include_file}"
    "if(EXISTS [==[${tests_file}]==])\n"
    "  include([==[${tests_file}]==])\n"
    "else()\n"
    "  add_test(${name}_NOT_BUILT ${name}_NOT_BUILT)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()

# rt_chapter_tests(NN sources...): the tests of chapter NN, label chNN. The sources are
# compiled once (test_chNN_objects) so that rt_mistake() can link them again against a
# chapter library with a mistake in it.
function(rt_chapter_tests number)
  add_library(test_ch${number}_objects OBJECT ${ARGN})
  target_link_libraries(test_ch${number}_objects PUBLIC rt_test_support rt_ch${number})
  target_compile_definitions(test_ch${number}_objects PRIVATE RT_TEST_CHAPTER="${number}")
  rt_test_executable(test_ch${number} LABEL ch${number}
                     SOURCES $<TARGET_OBJECTS:test_ch${number}_objects>
                     LINK rt_ch${number})
endfunction()

# rt_mistake(CHAPTER NN NAME name FILE file.cpp REPLACE "from" "to" [REPLACE ...]
#            TEST "test case name" HINT "regex")
#
# A typical student mistake, made by editing the reference solution: the chapter's tests,
# linked against the edited code, must fail the named test with a message matching HINT.
# The edit must apply to the solution as it is, so a mistake never drifts out of date: each
# "from" must occur exactly once in the file, compared modulo white space (cmake/RtEdit.cmake),
# so that reformatting the solution does not break its mistakes; that one place becomes "to".
# Only in a build with that chapter's solution and RT_MISTAKES on (label "mistakes").
# A failing test is read by a student: it stops after its third failed check (--abortx 3,
# also in ctest's command lines), and a typical mistake's test must say it all in this many
# lines, Catch2's own header included.
set(RT_MAX_FAILURE_LINES 40)
include("${CMAKE_CURRENT_LIST_DIR}/RtEdit.cmake")

# Every typical-mistake program: built by the test workflow (build preset "reference"), not
# by "all", so that the tour and a student's build do not compile some fifty programs.
add_custom_target(mistakes)

function(rt_mistake)
  cmake_parse_arguments(PARSE_ARGV 0 m "" "CHAPTER;NAME;FILE;TEST;HINT" "REPLACE")
  rt_chapter_uses_solution(${m_CHAPTER} solved)
  if(NOT solved OR NOT RT_MISTAKES)  # RT_MISTAKES=OFF: a second compiler's build skips them
    return()
  endif()
  get_property(dir GLOBAL PROPERTY RT_CH${m_CHAPTER}_DIR)
  get_property(sources GLOBAL PROPERTY RT_CH${m_CHAPTER}_SOURCES)
  get_property(depends GLOBAL PROPERTY RT_CH${m_CHAPTER}_DEPENDS)
  get_property(framework GLOBAL PROPERTY RT_CH${m_CHAPTER}_FRAMEWORK)
  file(READ "${dir}/solution/${m_FILE}" text)
  rt_edit_pairs(text m_REPLACE error WHERE "solution/${m_FILE}")
  if(NOT error STREQUAL "")
    message(FATAL_ERROR "mistake ch${m_CHAPTER}/${m_NAME}: ${error}; update the mistake")
  endif()
  set(out "${CMAKE_CURRENT_BINARY_DIR}/mistakes/ch${m_CHAPTER}_${m_NAME}")
  file(CONFIGURE OUTPUT "${out}/${m_FILE}" CONTENT "${text}" @ONLY)
  set(lib_sources "")
  foreach(source IN LISTS sources)
    if(source STREQUAL m_FILE)
      list(APPEND lib_sources "${out}/${source}")
    else()
      list(APPEND lib_sources "${dir}/solution/${source}")
    endif()
  endforeach()
  # Not in "all": the test workflow builds them (target mistakes), the tour does not.
  set(lib rt_ch${m_CHAPTER}_mistake_${m_NAME})
  add_library(${lib} STATIC EXCLUDE_FROM_ALL ${lib_sources} ${framework})
  target_compile_options(${lib} PRIVATE -w)  # a mistake may well leave a variable unused
  target_include_directories(${lib} PUBLIC "${PROJECT_SOURCE_DIR}/chapters")
  target_link_libraries(${lib} PUBLIC rt_common ${depends})
  add_executable(test_ch${m_CHAPTER}_mistake_${m_NAME} EXCLUDE_FROM_ALL $<TARGET_OBJECTS:test_ch${m_CHAPTER}_objects>)
  add_dependencies(mistakes test_ch${m_CHAPTER}_mistake_${m_NAME})
  target_link_libraries(test_ch${m_CHAPTER}_mistake_${m_NAME} PRIVATE rt_test_support ${lib})
  set(test "ch${m_CHAPTER} mistake ${m_NAME}: a test fails and names it")
  string(REPLACE "," "\\," selector "${m_TEST}")  # a comma separates Catch2 test specs
  add_test(NAME "${test}"
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:test_ch${m_CHAPTER}_mistake_${m_NAME}> "-DTEST=${selector}"
                   "-DHINT=${m_HINT}" -DMAX_LINES=${RT_MAX_FAILURE_LINES}
                   -P "${PROJECT_SOURCE_DIR}/cmake/check_mistake.cmake")
  set_tests_properties("${test}" PROPERTIES LABELS "ch${m_CHAPTER};mistakes")
endfunction()

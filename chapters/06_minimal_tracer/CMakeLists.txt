rt_chapter(NUMBER 06 NAME minimal_tracer SOURCES shading.cpp
           FRAMEWORK command_lines.cpp contest_scene.cpp minimal_tracer.cpp tracer/scene.cpp tracer/tracer.cpp tracer/tracer_cli.cpp
           DEPENDS rt_ch05 nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(rt_ch06 PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/tracer")

# The contest's tracer on its own command line. The course's, `tracer`, is linked by chapter
# 07, which adds cylinders, cones and tori to it (tracer/tracer_cli.cpp is its command line).
add_executable(minimal_tracer minimal_tracer_main.cpp)
target_link_libraries(minimal_tracer PRIVATE rt_ch06)
target_compile_definitions(rt_ch06 PUBLIC RT_CH06_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")

add_executable(ch06_benchmark benchmark.cpp)
target_link_libraries(ch06_benchmark PRIVATE rt_ch06)

# The command lines: what they print for the contest scene, and how they refuse bad input.
if(RT_BUILD_TESTS)
  set(scenes "${CMAKE_CURRENT_SOURCE_DIR}/scenes")
  set(bad "${PROJECT_SOURCE_DIR}/tests/ch06/bad_scenes")
  function(rt_command_test name labels)
    add_test(NAME "ch06: ${name}" COMMAND ${CMAKE_COMMAND} ${ARGN} -P "${PROJECT_SOURCE_DIR}/cmake/expect_command.cmake")
    set_tests_properties("ch06: ${name}" PROPERTIES LABELS "${labels}" SKIP_REGULAR_EXPRESSION "${RT_WAITING_FOR_EXERCISE}")
  endfunction()
  rt_chapter_uses_solution(06 solved)
  if(solved)
    rt_command_test("minimal_tracer prints test1.double.ap byte for byte" "ch06;cli"
      "-DCOMMAND=$<TARGET_FILE:minimal_tracer>|${scenes}/contest/test1.h" -DEXIT=0 "-DSTDOUT_FILE=${scenes}/contest/test1.double.ap")
    rt_command_test("minimal_tracer --png FILE --ap prints test1.double.ap too" "ch06;cli"
      "-DCOMMAND=$<TARGET_FILE:minimal_tracer>|${scenes}/contest/test1.h|--png|${CMAKE_CURRENT_BINARY_DIR}/cli_png_ap.png|--ap"
      -DEXIT=0 "-DSTDOUT_FILE=${scenes}/contest/test1.double.ap")
    rt_command_test("minimal_tracer --png FILE writes the PNG and prints nothing" "ch06;cli"
      "-DCOMMAND=$<TARGET_FILE:minimal_tracer>|${scenes}/contest/test1.h|--png|${CMAKE_CURRENT_BINARY_DIR}/cli_png_only.png"
      -DEXIT=0 "-DSTDOUT_REGEX=^$")
    rt_command_test("tracer --ap prints test1.double.ap byte for byte" "ch06;cli"
      "-DCOMMAND=$<TARGET_FILE:tracer>|${scenes}/contest/test1.h|--ap" -DEXIT=0 "-DSTDOUT_FILE=${scenes}/contest/test1.double.ap")
  endif()
  rt_command_test("minimal_tracer refuses a negative radius with its line" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:minimal_tracer>|${bad}/negative_radius.h" -DEXIT=1
    "-DSTDERR_REGEX=negative_radius.h:6: sphere 1 has radius -1; expected a radius > 0")
  rt_command_test("minimal_tracer refuses NSPHERE not matching the list" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:minimal_tracer>|${bad}/nsphere_mismatch.h" -DEXIT=1
    "-DSTDERR_REGEX=nsphere_mismatch.h:6: SPHERE lists 1 spheres but NSPHERE is 3")
  rt_command_test("minimal_tracer refuses SIZE 0" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:minimal_tracer>|${bad}/size_zero.h" -DEXIT=1 "-DSTDERR_REGEX=size_zero.h:2: SIZE is 0")
  rt_command_test("minimal_tracer says when the scene file is missing" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:minimal_tracer>|${bad}/no_such_file.h" -DEXIT=1 "-DSTDERR_REGEX=cannot open the scene file")
  rt_command_test("tracer refuses an unknown key and writes no picture" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:tracer>|${bad}/unknown_key.json|--png|${CMAKE_CURRENT_BINARY_DIR}/never.png" -DEXIT=1
    "-DSTDERR_REGEX=unknown_key.json: objects.0.: unknown key 'colour'" "-DNO_FILE=${CMAKE_CURRENT_BINARY_DIR}/never.png")
  rt_command_test("tracer refuses a zero-length plane normal" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:tracer>|${bad}/zero_normal.json" -DEXIT=1 "-DSTDERR_REGEX=objects.0..plane.normal: has length 0")
  rt_command_test("tracer refuses an unknown option" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:tracer>|${scenes}/matte.json|--fast" -DEXIT=1 "-DSTDERR_REGEX=unknown option '--fast'")
  rt_command_test("tracer refuses 0 threads" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:tracer>|${scenes}/matte.json|--threads|0" -DEXIT=1 "-DSTDERR_REGEX=--threads: '0' is not valid")
  rt_command_test("tracer reports an unwritable picture before it renders" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:tracer>|${scenes}/matte.json|--png|/proc/no/such/dir/x.png" -DEXIT=1 "-DSTDERR_REGEX=cannot create this output folder")
endif()
if(RT_BUILD_TESTS)
  rt_command_test("tracer takes the scene after its options: tracer --compare SCENE.h" "ch06;cli"
    "-DCOMMAND=$<TARGET_FILE:tracer>|--compare|--size|8|--diff|${CMAKE_CURRENT_BINARY_DIR}/compare_difference.png|${bad}/no_such_scene.h"
    -DEXIT=1 "-DSTDERR_REGEX=no_such_scene.h: cannot open the scene file")
endif()

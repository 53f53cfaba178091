# One test executable per chapter (label chNN) and one for common/ (label common).
# Each chapter's mistakes.cmake checks that its typical student mistakes make a test fail.
add_subdirectory(common)

rt_chapter_tests(01 ch01/rays_test.cpp)
include(ch01/mistakes.cmake OPTIONAL)  # not in the student edition: it quotes the solution

rt_chapter_tests(02 ch02/sphere_test.cpp)
include(ch02/mistakes.cmake OPTIONAL)

rt_chapter_tests(03 ch03/plane_test.cpp)
include(ch03/mistakes.cmake OPTIONAL)

rt_chapter_tests(04 ch04/triangle_implicit_test.cpp)
include(ch04/mistakes.cmake OPTIONAL)

rt_chapter_tests(05 ch05/triangle_barycentric_test.cpp)
include(ch05/mistakes.cmake OPTIONAL)

rt_chapter_tests(06 ch06/shading_test.cpp ch06/tracer_test.cpp ch06/scene_errors_test.cpp ch06/scene_search_test.cpp)
include(ch06/mistakes.cmake OPTIONAL)

rt_chapter_tests(07 ch07/cylinder_test.cpp ch07/torus_cone_test.cpp ch07/scene_test.cpp)
include(ch07/mistakes.cmake OPTIONAL)

rt_chapter_tests(08 ch08/accuracy_test.cpp)
include(ch08/mistakes.cmake OPTIONAL)

rt_chapter_tests(09 ch09/box_test.cpp ch09/bvh_test.cpp ch09/obj_test.cpp ch09/filters_test.cpp)
target_compile_definitions(test_ch09_objects PRIVATE RT_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
include(ch09/mistakes.cmake OPTIONAL)

# Your own typical mistakes, kept outside the repository (an instructor trying a class's
# slips, an audit): -DRT_EXTRA_MISTAKES=a.cmake;b.cmake, rt_mistake() lines as in chNN/mistakes.cmake.
set(RT_EXTRA_MISTAKES "" CACHE STRING "Files of extra rt_mistake() lines, outside the repository")
foreach(extra IN LISTS RT_EXTRA_MISTAKES)
  include(${extra})
endforeach()

include(command_lines.cmake)  # every executable on bad command lines and bad files

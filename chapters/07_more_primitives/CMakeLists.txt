rt_chapter(NUMBER 07 NAME more_primitives SOURCES cylinder.cpp
           FRAMEWORK cone.cpp quadric.cpp quartic.cpp torus.cpp more_primitives.cpp primitive_cases.cpp
           DEPENDS rt_ch06)
target_compile_definitions(rt_ch07 PUBLIC RT_CH07_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")

# The course tracer (chapter 06's command line) with this chapter's primitives among its kinds
# of object: it is linked here, after the last chapter that adds any, so that chapter 06 need
# not know chapter 07.
add_executable(tracer tracer_main.cpp)
target_link_libraries(tracer PRIVATE rt_ch07)

if(RT_BUILD_TESTS)
  set(bad "${PROJECT_SOURCE_DIR}/tests/ch07/bad_scenes")
  add_test(NAME "ch07: tracer refuses a torus without a hole and writes no picture"
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:tracer>|${bad}/torus_without_hole.json|--png|${CMAKE_CURRENT_BINARY_DIR}/never.png"
                   -DEXIT=1 "-DSTDERR_REGEX=torus_without_hole.json: objects.0..torus.minor_radius: is not below major_radius"
                   "-DNO_FILE=${CMAKE_CURRENT_BINARY_DIR}/never.png" -P "${PROJECT_SOURCE_DIR}/cmake/expect_command.cmake")
  set_tests_properties("ch07: tracer refuses a torus without a hole and writes no picture" PROPERTIES LABELS "ch07;cli"
                     SKIP_REGULAR_EXPRESSION "${RT_WAITING_FOR_EXERCISE}")
endif()

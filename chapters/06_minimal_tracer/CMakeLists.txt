rt_chapter(NUMBER 06 NAME minimal_tracer SOURCES shading.cpp
           FRAMEWORK command_lines.cpp contest_scene.cpp minimal_tracer.cpp tracer/scene.cpp tracer/scene_search.cpp tracer/tracer.cpp tracer/tracer_cli.cpp
           DEPENDS rt_ch05 nlohmann_json::nlohmann_json Threads::Threads)

# The contest's tracer on its own command line. The course's, `tracer`, is linked by chapter
# 09, the last chapter it needs (tracer/tracer_cli.cpp is its command line).
add_executable(minimal_tracer minimal_tracer_main.cpp)
target_link_libraries(minimal_tracer PRIVATE rt_ch06)
target_compile_definitions(rt_ch06 PUBLIC RT_CH06_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")

add_executable(ch06_benchmark benchmark.cpp)
target_link_libraries(ch06_benchmark PRIVATE rt_ch06)

# Its programs' command-line tests (what minimal_tracer prints for the contest scene, how the
# programs refuse bad input) are rows of tests/command_lines/cases.txt.

# Tools for students, instructors and the build: not part of any chapter.
# Their command lines, declared once (the fuzzer parses the same ones).
add_library(rt_tool_command_lines STATIC tool_command_lines.cpp)
target_include_directories(rt_tool_command_lines PUBLIC "${PROJECT_SOURCE_DIR}")  # "tools/..."
target_link_libraries(rt_tool_command_lines PUBLIC rt_common)

add_executable(rt_image_diff image_diff.cpp)
target_link_libraries(rt_image_diff PRIVATE rt_tool_command_lines rt_common)

add_library(rt_progress_report STATIC progress_report.cpp progress_html.cpp)
target_include_directories(rt_progress_report PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(rt_progress_report PUBLIC rt_common)
add_executable(rt_progress progress.cpp)
target_link_libraries(rt_progress PRIVATE rt_progress_report rt_tool_command_lines rt_common)
target_compile_definitions(rt_progress PRIVATE RT_CTEST_COMMAND="${CMAKE_CTEST_COMMAND}")

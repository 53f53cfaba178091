# libFuzzer targets, one per parser (-DRT_FUZZ=ON with clang++; the fuzz preset). Each links
# libFuzzer's main: run it with a corpus folder, or with files to replay them. tools/fuzz.sh
# runs them all for a bounded time, the way CI does.
function(rt_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}")  # "fuzz/fuzz_support.h"
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

rt_fuzz_target(fuzz_contest_scene rt_ch06)
rt_fuzz_target(fuzz_json_scene rt_ch07)
rt_fuzz_target(fuzz_command_line rt_ch06 rt_tool_command_lines)
rt_fuzz_target(fuzz_obj rt_ch09_bvh)

add_custom_target(fuzz-targets DEPENDS fuzz_contest_scene fuzz_json_scene fuzz_command_line fuzz_obj)

# common/: what every chapter needs and no chapter teaches. It knows no chapter.
add_library(rt_common STATIC
  src/camera.cpp
  src/cli.cpp
  src/exact.cpp
  src/file.cpp
  src/image.cpp
  src/machine.cpp
  src/mesh.cpp
  src/progress.cpp
  src/todo.cpp)
if(RT_STB_COMPILE_IMPLEMENTATION)
  target_sources(rt_common PRIVATE src/stb_implementation.cpp)
endif()
target_include_directories(rt_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# The chapters' programs write their pictures into the build tree, not the current folder.
target_compile_definitions(rt_common PUBLIC RT_DEFAULT_IMAGE_DIR="${RT_IMAGE_DIR}")
target_link_libraries(rt_common PUBLIC glm::glm PRIVATE rt_stb)

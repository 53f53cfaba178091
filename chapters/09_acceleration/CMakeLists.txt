# The chapter's exercise: the ray-box slab test (box.h), its naive variant and the measurement.
rt_chapter(NUMBER 09 NAME acceleration SOURCES box.cpp FRAMEWORK box_variants.cpp DEPENDS rt_ch01 rt_ch09_bvh)
# The chapter's program compares the BVH's slab test with chapter 08's scalar bound (study.h);
# only the program: the chapter's tests and mistakes need nothing of chapter 08.
target_link_libraries(ch09_acceleration PRIVATE rt_ch08)

# Chapter 09: acceleration. For now it is where the course tracer is made: `tracer` needs every
# chapter's shapes (02-05, 07's cylinders, cones and tori) and chapter 06's shading, so it is
# linked here, after the last chapter it needs, and no earlier chapter's tests run it.
add_executable(tracer tracer_main.cpp)
target_link_libraries(tracer PRIVATE rt_ch09_bvh)

# The BVH (not an exercise): over boxes (bvh.cpp), and over a course scene for the tracer
# (scene_bvh.cpp); and meshes from OBJ files in JSON scenes (obj_mesh.cpp).
add_library(rt_ch09_bvh STATIC bvh.cpp scene_bvh.cpp obj_mesh.cpp)
target_include_directories(rt_ch09_bvh PUBLIC "${PROJECT_SOURCE_DIR}/chapters")
target_link_libraries(rt_ch09_bvh PUBLIC rt_ch07 PRIVATE tinyobjloader::tinyobjloader_double)
target_compile_definitions(rt_ch09_bvh PUBLIC RT_CH09_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")

# Its command-line tests are rows of tests/command_lines/cases.txt.

# What the BVH buys: ch09_benchmark (a benchmark, not a test), against Embree 3 where the build
# finds it (Debian libembree-dev; optional: without it the benchmark says so and skips it).
add_executable(ch09_benchmark bvh_benchmark.cpp)
target_link_libraries(ch09_benchmark PRIVATE rt_ch09_bvh rt_ch08)
find_package(embree 3 CONFIG QUIET)
if(embree_FOUND)
  message(STATUS "intersect: Embree ${embree_VERSION} (ch09_benchmark compares with it)")
  target_link_libraries(ch09_benchmark PRIVATE embree)
  target_compile_definitions(ch09_benchmark PRIVATE RT_HAVE_EMBREE=1)
else()
  message(STATUS "intersect: Embree 3 not found (ch09_benchmark runs without it; libembree-dev)")
  target_compile_definitions(ch09_benchmark PRIVATE RT_HAVE_EMBREE=0)
endif()

# intersect: a step-by-step course in ray tracing, from the ray equation to a Whitted tracer.
cmake_minimum_required(VERSION 3.25)
project(intersect VERSION 0.1 LANGUAGES CXX
        DESCRIPTION "Ray tracing: intersections, a course codebase")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# --- Which code a chapter is built from -------------------------------------------------
# The reference edition has a solution/ folder next to every exercise/; the student edition
# (tools/export_student_edition.cmake) has none, so its default is the student's own code.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/chapters/01_rays/solution")
  set(rt_default_solutions ON)
else()
  set(rt_default_solutions OFF)
endif()
option(RT_USE_SOLUTIONS "Build every chapter from solution/ (ON) or from exercise/ (OFF)"
       ${rt_default_solutions})
set(RT_SOLVED "" CACHE STRING
    "Chapters (e.g. \"01;02\") built from solution/ even when RT_USE_SOLUTIONS is OFF")
option(RT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RT_WERROR "Treat warnings as errors" OFF)
option(RT_BUILD_TESTS "Build the tests" ON)
option(RT_FUZZ "Build the libFuzzer targets in fuzz/ (clang++ only; adds ASan and UBSan)" OFF)
option(RT_MISTAKES "Build the typical-mistake checks (label mistakes) in a build with solutions" ON)

# Every chapter's executable writes its images here when the tour runs it.
set(RT_IMAGE_DIR "${CMAKE_BINARY_DIR}/images")

include(RtFlags)
include(RtDependencies)
include(RtChapter)

if(RT_BUILD_TESTS)
  enable_testing()
  include(RtTests)
endif()

add_subdirectory(common)
# Every program a user runs, the chapters' and the tools', in one place: build/<preset>/bin/.
# (The tests' executables stay beside their CMakeLists, out of a student's way.)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
add_subdirectory(chapters)
add_subdirectory(tools)
unset(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
if(RT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RT_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- The tour: every chapter renders its images into one folder --------------------------
# It builds only what it runs: the chapters' executables (not the tests, not the mistakes).
get_property(rt_tour_commands GLOBAL PROPERTY RT_TOUR_COMMANDS)
get_property(rt_chapter_executables GLOBAL PROPERTY RT_CHAPTER_EXECUTABLES)
add_custom_target(tour
  ${rt_tour_commands}
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
  COMMENT "The tour: every chapter renders into ${RT_IMAGE_DIR}"
  VERBATIM)
add_dependencies(tour ${rt_chapter_executables})

# The pictures in docs/ are written by the chapters themselves, never by hand.
get_property(rt_docs_commands GLOBAL PROPERTY RT_DOCS_COMMANDS)
add_custom_target(docs-images
  ${rt_docs_commands}
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
  COMMENT "Regenerating the images in docs/images from the chapters"
  VERBATIM)

# A student's progress: per chapter, how many exercise tests pass and what is left. It builds
# first every executable that "all" builds (the tests and the programs they run), so that it
# reports the code on disk, not the last build.
function(rt_executables_in_all directory out_var)
  set(found "")
  get_property(targets DIRECTORY "${directory}" PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    get_target_property(excluded ${target} EXCLUDE_FROM_ALL)
    if(type STREQUAL "EXECUTABLE" AND NOT excluded)
      list(APPEND found ${target})
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY "${directory}" PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    rt_executables_in_all("${subdirectory}" more)
    list(APPEND found ${more})
  endforeach()
  set(${out_var} ${found} PARENT_SCOPE)
endfunction()
rt_executables_in_all("${CMAKE_CURRENT_SOURCE_DIR}" rt_all_executables)
add_custom_target(progress
  COMMAND rt_progress --build-dir "${CMAKE_BINARY_DIR}"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
  USES_TERMINAL
  VERBATIM)
add_dependencies(progress ${rt_all_executables})

message(STATUS "intersect: chapters from ${rt_edition_summary}")

# The progress page (tools/progress_html.h): the tests as `progress` reports them, and every
# chapter's pictures beside the reference in docs/images, in build/<preset>/report/index.html.
# rt_report.txt tells rt_progress --html what it cannot know: the sources, the build, the
# chapters' programs.
get_property(rt_report_chapters GLOBAL PROPERTY RT_REPORT_CHAPTERS)
get_filename_component(rt_build_name "${CMAKE_BINARY_DIR}" NAME)
string(STRIP "${rt_edition_summary}" rt_report_edition)
string(CONCAT rt_report_setup
  "source\t${PROJECT_SOURCE_DIR}\nbuild_dir\t${CMAKE_BINARY_DIR}\n"
  "build\t${rt_build_name}, ${CMAKE_BUILD_TYPE}, chapters from ${rt_report_edition}\n"
  "compiler\t${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\n${rt_report_chapters}")
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/rt_report.txt" CONTENT "${rt_report_setup}")
add_custom_target(report
  COMMAND rt_progress --build-dir "${CMAKE_BINARY_DIR}" --html "${CMAKE_BINARY_DIR}/report"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
  USES_TERMINAL
  VERBATIM)
add_dependencies(report ${rt_all_executables})
# The same page, then opened in headless Chromium (tools/check_report.py: every picture loads,
# no console error, each chapter shows its tests' status; skipped where no browser is installed).
find_program(RT_PYTHON3 python3)
if(RT_PYTHON3)
  add_custom_target(report-check
    COMMAND "${RT_PYTHON3}" "${PROJECT_SOURCE_DIR}/tools/check_report.py" "${CMAKE_BINARY_DIR}/report"
    USES_TERMINAL
    VERBATIM)
  add_dependencies(report-check report)
endif()

# clang-tidy and cppcheck on this build's sources (tools/lint.sh; best with the clang preset).
add_custom_target(lint
  COMMAND "${PROJECT_SOURCE_DIR}/tools/lint.sh" "${CMAKE_BINARY_DIR}"
  USES_TERMINAL
  VERBATIM)

# rt_chapter(): one chapter of the course.
#
#   rt_chapter(NUMBER 02 NAME sphere
#              SOURCES sphere.cpp            # file names inside exercise/ and solution/
#              FRAMEWORK sphere_cases.cpp    # the chapter's own code that is no exercise
#              DEPENDS rt_ch01)              # earlier chapters this one calls
#
# Optional: EXECUTABLE name (instead of chNN_NAME); RUN_ARGS for the tour and the docs check
# (chapter 08 runs --quick there; docs-images always runs the full chapter).
#
# makes the library rt_chNN from exercise/ or solution/ (same file names, same signatures,
# the header next to them), the executable chNN_NAME from main.cpp, its step of the tour,
# its step of docs-images, and (in a solved chapter) the test that the pictures in docs/
# are still the ones the chapter renders.
set_property(GLOBAL PROPERTY RT_TOUR_COMMANDS "")
set_property(GLOBAL PROPERTY RT_DOCS_COMMANDS "")
set(rt_edition_summary "" CACHE INTERNAL "")

# The tolerance for docs images: the committed PNG and a fresh render are both 8-bit; a
# different libm or compiler may move an edge pixel, not more than a few values.
set(RT_DOC_IMAGE_MAX_RMSE 0.01 CACHE STRING "Largest RMSE (0..1 scale) between a docs image and a fresh render")

function(rt_chapter_uses_solution number out_var)
  if(RT_USE_SOLUTIONS OR "${number}" IN_LIST RT_SOLVED)
    set(${out_var} ON PARENT_SCOPE)
  else()
    set(${out_var} OFF PARENT_SCOPE)
  endif()
endfunction()

function(rt_chapter)
  cmake_parse_arguments(PARSE_ARGV 0 ch "" "NUMBER;NAME;EXECUTABLE" "SOURCES;FRAMEWORK;DEPENDS;RUN_ARGS")
  set(lib rt_ch${ch_NUMBER})
  set(exe ch${ch_NUMBER}_${ch_NAME})
  if(ch_EXECUTABLE)
    set(exe ${ch_EXECUTABLE})
  endif()
  string(REPLACE ";" "|" run_args "${ch_RUN_ARGS}")

  rt_chapter_uses_solution(${ch_NUMBER} solved)
  if(solved)
    set(code_dir "${CMAKE_CURRENT_SOURCE_DIR}/solution")
    if(NOT EXISTS "${code_dir}")
      message(FATAL_ERROR "chapter ${ch_NUMBER}: ${code_dir} does not exist: this is the "
                          "student edition, which has no solutions; configure with "
                          "-DRT_USE_SOLUTIONS=OFF (cmake --workflow --preset student)")
    endif()
    set(which solution)
  else()
    set(code_dir "${CMAKE_CURRENT_SOURCE_DIR}/exercise")
    set(which exercise)
  endif()
  set(rt_edition_summary "${rt_edition_summary} ${ch_NUMBER}:${which}" CACHE INTERNAL "")

  list(TRANSFORM ch_SOURCES PREPEND "${code_dir}/" OUTPUT_VARIABLE lib_sources)
  add_library(${lib} STATIC ${lib_sources})
  # One include root for all chapters: an include says which chapter a header lives in
  # (#include "02_sphere/sphere.h").
  target_include_directories(${lib} PUBLIC "${PROJECT_SOURCE_DIR}/chapters")
  target_link_libraries(${lib} PUBLIC rt_common ${ch_DEPENDS})
  # The chapter's own code that is no exercise, compiled once: the chapter library and every
  # typical-mistake library (rt_mistake) link the same objects.
  if(ch_FRAMEWORK)
    add_library(${lib}_framework OBJECT ${ch_FRAMEWORK})
    target_include_directories(${lib}_framework PUBLIC "${PROJECT_SOURCE_DIR}/chapters")
    target_link_libraries(${lib}_framework PUBLIC rt_common ${ch_DEPENDS})
    target_sources(${lib} PRIVATE $<TARGET_OBJECTS:${lib}_framework>)
  endif()
  target_compile_definitions(${lib} PUBLIC RT_CH${ch_NUMBER}_SOLVED=$<BOOL:${solved}>)

  # What rt_mistake() needs to rebuild this chapter with one edit in it.
  set_property(GLOBAL PROPERTY RT_CH${ch_NUMBER}_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set_property(GLOBAL PROPERTY RT_CH${ch_NUMBER}_SOURCES "${ch_SOURCES}")
  set_property(GLOBAL PROPERTY RT_CH${ch_NUMBER}_DEPENDS "${ch_DEPENDS}")
  set(framework "")
  if(ch_FRAMEWORK)
    set(framework "$<TARGET_OBJECTS:${lib}_framework>")
  endif()
  set_property(GLOBAL PROPERTY RT_CH${ch_NUMBER}_FRAMEWORK "${framework}")

  add_executable(${exe} main.cpp)
  target_link_libraries(${exe} PRIVATE ${lib})
  set_property(GLOBAL APPEND PROPERTY RT_CHAPTER_EXECUTABLES ${exe})  # what the tour runs

  set_property(GLOBAL APPEND PROPERTY RT_TOUR_COMMANDS
               COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DOUT=${RT_IMAGE_DIR} "-DARGS=${run_args}"
                       -P ${PROJECT_SOURCE_DIR}/cmake/run_chapter.cmake)
  # What the progress page runs (rt_report.txt, CMakeLists.txt): number, folder, program, args.
  get_filename_component(folder "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  set_property(GLOBAL APPEND_STRING PROPERTY RT_REPORT_CHAPTERS
               "chapter\t${ch_NUMBER}\t${folder}\t$<TARGET_FILE:${exe}>\t${run_args}\n")
  set_property(GLOBAL APPEND PROPERTY RT_DOCS_COMMANDS
               COMMAND $<TARGET_FILE:${exe}> --out "${PROJECT_SOURCE_DIR}/docs/images")

  if(RT_BUILD_TESTS AND solved)
    add_test(NAME "ch${ch_NUMBER}: the images in docs/ are the ones the chapter renders"
             COMMAND ${CMAKE_COMMAND}
                     -DEXE=$<TARGET_FILE:${exe}>
                     -DDIFF=$<TARGET_FILE:rt_image_diff>
                     -DDOCS=${PROJECT_SOURCE_DIR}/docs/images
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/docs_check
                     -DMAX_RMSE=${RT_DOC_IMAGE_MAX_RMSE}
                     "-DARGS=${run_args}"
                     -P ${PROJECT_SOURCE_DIR}/cmake/check_doc_images.cmake)
    set_tests_properties("ch${ch_NUMBER}: the images in docs/ are the ones the chapter renders"
                         PROPERTIES LABELS "ch${ch_NUMBER};docs")
  endif()
endfunction()

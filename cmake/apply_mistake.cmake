# Makes one typical mistake of tests/chNN/mistakes.cmake in a tree's exercise/ code, as a student
# would: the same edit rt_mistake (cmake/RtTests.cmake) makes in the solution. For checking what
# a student build shows of a mistake (.ci/run: the progress page of a build with one).
#   cmake -DTREE=dir -DCHAPTER=02 -DMISTAKE=missing_factor_2 [-DHINT_OUT=file] -P apply_mistake.cmake
# The exercise must hold the solution (pasted into it); HINT_OUT receives the mistake's HINT.
cmake_minimum_required(VERSION 3.25)  # the policies RtEdit.cmake is written for
foreach(var TREE CHAPTER MISTAKE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "apply_mistake.cmake: -D${var}=... is required")
  endif()
endforeach()
include("${CMAKE_CURRENT_LIST_DIR}/RtEdit.cmake")
file(GLOB chapter_dir LIST_DIRECTORIES true "${TREE}/chapters/${CHAPTER}_*")
if(NOT IS_DIRECTORY "${chapter_dir}")
  message(FATAL_ERROR "apply_mistake.cmake: ${TREE}/chapters has no chapter ${CHAPTER}_*; expected the project's tree")
endif()
set(rt_mistake_applied FALSE)

# The mistakes file calls this once per mistake; only the named one is made.
function(rt_mistake)
  cmake_parse_arguments(PARSE_ARGV 0 m "" "CHAPTER;NAME;FILE;TEST;HINT" "REPLACE")
  if(NOT m_NAME STREQUAL MISTAKE)
    return()
  endif()
  set(path "${chapter_dir}/exercise/${m_FILE}")
  file(READ "${path}" text)
  rt_edit_pairs(text m_REPLACE error WHERE "${path}")
  if(NOT error STREQUAL "")
    message(FATAL_ERROR "mistake ch${CHAPTER}/${MISTAKE}: ${error}; expected the solution pasted into exercise/")
  endif()
  file(WRITE "${path}" "${text}")
  if(DEFINED HINT_OUT)
    file(WRITE "${HINT_OUT}" "${m_HINT}")
  endif()
  message("ch${CHAPTER} mistake ${MISTAKE} made in ${path}; its hint: ${m_HINT}")
  set(rt_mistake_applied TRUE PARENT_SCOPE)
endfunction()

include("${TREE}/tests/ch${CHAPTER}/mistakes.cmake")
if(NOT rt_mistake_applied)
  message(FATAL_ERROR "tests/ch${CHAPTER}/mistakes.cmake has no mistake named ${MISTAKE}")
endif()

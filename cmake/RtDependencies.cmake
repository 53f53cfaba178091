# The dependencies, found on the system (never downloaded, never vendored).
# A missing one stops the configure step with one line naming the package to install.

function(rt_missing what debian_package)
  message(FATAL_ERROR "${what} not found: install it, e.g. 'sudo apt-get install "
                      "${debian_package}' on Debian/Ubuntu (README.md, 'Install', lists "
                      "other systems)")
endfunction()

# --- GLM: vectors and matrices --------------------------------------------------------
find_package(glm CONFIG QUIET)
if(NOT TARGET glm::glm)
  if(TARGET glm)
    add_library(glm::glm ALIAS glm)
  else()
    find_path(RT_GLM_INCLUDE_DIR glm/glm.hpp)
    if(NOT RT_GLM_INCLUDE_DIR)
      rt_missing("GLM" "libglm-dev")
    endif()
    add_library(glm::glm INTERFACE IMPORTED)
    target_include_directories(glm::glm INTERFACE "${RT_GLM_INCLUDE_DIR}")
  endif()
endif()

if(glm_VERSION)
  message(STATUS "intersect: GLM ${glm_VERSION}")
endif()

# --- stb: PNG reading and writing -----------------------------------------------------
# Debian ships the headers in /usr/include/stb and their implementations in libstb. Where
# only the headers exist (Homebrew, vcpkg), common/src/stb_implementation.cpp compiles them.
find_path(RT_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb)
if(NOT RT_STB_INCLUDE_DIR)
  rt_missing("stb (stb_image.h, stb_image_write.h)" "libstb-dev")
endif()
find_library(RT_STB_LIBRARY stb)
add_library(rt_stb INTERFACE)
target_include_directories(rt_stb SYSTEM INTERFACE "${RT_STB_INCLUDE_DIR}")
if(RT_STB_LIBRARY)
  target_link_libraries(rt_stb INTERFACE "${RT_STB_LIBRARY}")
  set(RT_STB_COMPILE_IMPLEMENTATION OFF)
else()
  set(RT_STB_COMPILE_IMPLEMENTATION ON)
endif()

# --- nlohmann-json: the course tracer's scene files (chapter 06) ------------------------
find_package(nlohmann_json 3 CONFIG QUIET)
if(NOT nlohmann_json_FOUND)
  rt_missing("nlohmann-json (JSON scene files)" "nlohmann-json3-dev")
endif()

# --- tinyobjloader: Wavefront OBJ meshes in JSON scenes (chapter 09) ---------------------
# Its double-precision build: coordinates are read as the file writes them, not rounded to float.
find_package(tinyobjloader CONFIG QUIET)
if(NOT TARGET tinyobjloader::tinyobjloader_double)
  rt_missing("tinyobjloader (OBJ meshes, in double precision)" "libtinyobjloader-dev")
endif()

set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

# --- Catch2: the tests ----------------------------------------------------------------
if(RT_BUILD_TESTS)
  find_package(Catch2 CONFIG QUIET)
  if(NOT Catch2_FOUND)
    rt_missing("Catch2" "catch2")
  endif()
  if(NOT TARGET Catch2::Catch2WithMain)
    message(FATAL_ERROR "Catch2 ${Catch2_VERSION} has no Catch2::Catch2WithMain target: "
                        "install Catch2 2.13.5 or newer (Debian/Ubuntu: 'catch2')")
  endif()
  string(REGEX MATCH "^[0-9]+" RT_CATCH2_MAJOR "${Catch2_VERSION}")
  message(STATUS "intersect: Catch2 ${Catch2_VERSION}")
endif()

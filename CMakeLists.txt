cmake_minimum_required(VERSION 3.25)
# C is needed by VTK's MPI dependency (see docs/building.md).
project(InertiaLab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(INERTIALAB_BUILD_GUI "Build the Qt/VTK workbench and its widgets" ON)
option(INERTIALAB_BUILD_TESTS "Build the test suite" ON)
option(INERTIALAB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(INERTIALAB_FUZZ "Build only core and its libFuzzer harnesses (the fuzz preset, clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

# Faster builds (docs/building.md): ccache when installed (packaging/ lists it), else
# precompiled headers for the heavy Eigen, Qt and VTK headers each library includes everywhere.
# Not both: a precompiled header differs from one build tree to the next, so every file that
# uses it would miss the cache in each fresh clone, where ccache alone compiles nothing twice.
find_program(INERTIALAB_CCACHE ccache)
if(INERTIALAB_CCACHE)
  set(INERTIALAB_PCH_DEFAULT OFF)
else()
  set(INERTIALAB_PCH_DEFAULT ON)
endif()
option(INERTIALAB_PCH "Precompile the heavy headers (off for clang-tidy, which cannot read GCC's)"
       ${INERTIALAB_PCH_DEFAULT})
if(INERTIALAB_CCACHE)
  # Paths relative to the source tree, so that a fresh clone elsewhere (CI's) reuses what an
  # earlier clone compiled.
  set(INERTIALAB_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=1
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${INERTIALAB_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${INERTIALAB_LAUNCHER})
  set(CMAKE_C_COMPILER_LAUNCHER ${INERTIALAB_LAUNCHER})
endif()
function(inertialab_precompile target)
  if(INERTIALAB_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(pugixml 1.13 REQUIRED) # ELAN .eaf annotation files
find_package(PkgConfig REQUIRED)
pkg_check_modules(AVUTIL REQUIRED IMPORTED_TARGET libavutil)
# Video decoding and encoding in core (core/video): FFmpeg's own libraries.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)

if(INERTIALAB_FUZZ)
  # Everything is instrumented for coverage (fuzzer-no-link in the preset's flags); only the
  # harnesses link libFuzzer's main (docs/fuzzing.md).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "The fuzz preset needs clang (Debian's clang-14 and libclang-rt-14-dev).")
  endif()
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

if(INERTIALAB_BUILD_GUI OR INERTIALAB_BUILD_TESTS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets PrintSupport Svg Concurrent Test)
  set(CMAKE_AUTOMOC ON)
endif()

if(INERTIALAB_BUILD_GUI)
  # VTK's config refers to VTK::mpi; it resolves only after MPI's C component is found.
  find_package(MPI COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonTransforms FiltersCore FiltersGeneral FiltersSources
    RenderingCore RenderingOpenGL2
    RenderingAnnotation InteractionStyle RenderingFreeType)
  find_package(QCustomPlotQt6 REQUIRED)
endif()

add_subdirectory(core)
add_subdirectory(resources)
if(INERTIALAB_BUILD_GUI)
  add_subdirectory(scene)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(INERTIALAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

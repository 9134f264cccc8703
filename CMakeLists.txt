cmake_minimum_required(VERSION 3.22)
project(hamilton VERSION 0.1.0 LANGUAGES C CXX)

# Modules are folders are library targets are dependency layers (see docs/architecture.md):
#   core  <-  synthetic, calib, reconstruct, solve, report  <-  app, bench, tests
# Stages never link each other; what two stages share lives in core/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAMILTON_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HAMILTON_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(HAMILTON_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(HAMILTON_WERROR "Treat warnings as errors" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco videoio)
find_package(Ceres 2.1 REQUIRED)
find_package(apriltag REQUIRED)
find_package(flann REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # report/: the page's compressed point tracks
# core/io/grey_png.h inflates PNG frames with libdeflate; core/io/grey_video.h decodes grey videos
# with FFmpeg's libraries directly (both are Debian packages OpenCV itself links).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
pkg_check_modules(SPNG IMPORTED_TARGET spng)  # optional: bench/decode_bench's libspng row

include(cmake/HamiltonHelpers.cmake)

add_subdirectory(core)
if(HAMILTON_BUILD_FUZZ)
  # A fuzz configuration builds hamilton_core (instrumented) and the fuzz targets only: the other
  # libraries, the program, the tests and the benchmarks would link the instrumented core without the
  # sanitiser and libFuzzer runtimes. scripts/fuzz.sh is the recipe; tests/fuzz runs it in ctest.
  if(HAMILTON_BUILD_TESTS OR HAMILTON_BUILD_BENCH)
    message(STATUS "HAMILTON_BUILD_FUZZ: building the fuzz targets only (tests and benchmarks off)")
  endif()
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(synthetic)
add_subdirectory(calib)
add_subdirectory(reconstruct)
add_subdirectory(solve)
add_subdirectory(report)
add_subdirectory(app)

if(HAMILTON_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HAMILTON_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

cmake_minimum_required(VERSION 3.25)
project(hipan VERSION 0.1.0 LANGUAGES CXX)

# release by default; ccache when present
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# the build machine's own vector units (issue #46): eigen's matrix products (the torch-free
# policies, batched over robots on the physics tier) run 3x faster with avx-512 than with the sse2
# of the default x86-64 target (docs/PERFORMANCE.md). the binaries then need this cpu; turn it off
# to build for another machine. libtorch, mujoco and openblas choose their kernels at run time.
# -ffp-contract=off: no fused multiply-adds the source did not ask for, so scalar arithmetic
# rounds as on any x86-64 (g++ contracts by default in c++ wherever the cpu has fma)
option(HIPAN_NATIVE_ARCH "compile for the build machine's cpu (-march=native)" ON)
if(HIPAN_NATIVE_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native HIPAN_HAS_MARCH_NATIVE)
  if(HIPAN_HAS_MARCH_NATIVE)
    add_compile_options(-march=native -ffp-contract=off)
  endif()
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # gcc 12 reports false maybe-uninitialized warnings inside eigen's sse code
  add_compile_options(-Wno-maybe-uninitialized)
endif()

# the fuzz build (scripts/fuzz, issue #23): clang, every library instrumented for libFuzzer with
# ASan and UBSan; a build of its own, beside the normal one
option(HIPAN_FUZZ "build the libFuzzer targets in tests/fuzz (clang) instead of the program's tests" OFF)
if(HIPAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HIPAN_FUZZ needs clang (scripts/fuzz sets CXX=clang++-14)")
  endif()
  set(HIPAN_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_options(${HIPAN_SANITIZERS} -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g)
  add_link_options(${HIPAN_SANITIZERS})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TBB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# libtorch (debian 1.13): found here so its imported targets are visible everywhere
find_package(Torch REQUIRED)

# the source tree root, so configs/ and assets/ can be found from any build directory
add_compile_definitions(HIPAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(src/hipan)
add_subdirectory(apps/hipan)
add_subdirectory(apps/hipan_ros)

if(HIPAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
option(HIPAN_BUILD_TESTS "build the tests" ON)
option(HIPAN_BUILD_BENCH "build the benchmarks" ON)
if(HIPAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HIPAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

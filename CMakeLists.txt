cmake_minimum_required(VERSION 3.25)
project(mpc_builder VERSION 0.1.0 LANGUAGES CXX)

# Release by default: everything timed must be optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# A compiler cache when the machine has one (scripts/setup.sh installs it): rebuilds of the same
# sources (CI on a fresh clone, a second worktree) reuse the objects; results are unchanged.
# Paths are hashed relative to the source tree, so another clone or worktree hits the same entries.
find_program(MPCB_CCACHE ccache)
if(MPCB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
                                  CCACHE_NOHASHDIR=1 ${MPCB_CCACHE})
endif()

option(MPCB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MPCB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The build runs where it runs (the drives, the benches): use every instruction this CPU has
# (AVX2/AVX-512 make the Dual<K> derivative lanes one or two vector operations). OFF for binaries
# that must run on other machines. No -ffast-math: NaN checks and IEEE results must hold.
option(MPCB_NATIVE "Compile with -march=native" ON)
# The Python module (python/, docs/python.md). Not with MPCB_SANITIZE: an ASan-instrumented module
# needs the ASan runtime loaded before the interpreter starts (LD_PRELOAD into python3), which
# Debian's python3 and pytest do not do; the sanitizer build tests the C++ code only.
option(MPCB_BUILD_PYTHON "Build the Python module mpcbuilder (pybind11)" ON)
if(MPCB_BUILD_PYTHON AND MPCB_SANITIZE)
  message(STATUS "MPCB_SANITIZE is ON: the Python module is not built (see MPCB_BUILD_PYTHON)")
  set(MPCB_BUILD_PYTHON OFF)
endif()
if(MPCB_BUILD_PYTHON)
  # The libraries are linked into a shared module as well as into the programs. Calls between
  # their functions stay direct and inlinable (no interposition through the PLT), as in -fPIE.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# No errno from math functions: lets sqrt and friends compile to single instructions.
add_compile_options(-fno-math-errno)
if(MPCB_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native MPCB_HAVE_MARCH_NATIVE)
  if(MPCB_HAVE_MARCH_NATIVE)
    add_compile_options(-march=native)
    # LaneDual values are kilobytes: copy them with vector moves, not calls to memcpy.
    add_compile_options(-minline-all-stringops)
  endif()
endif()
if(MPCB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (fuzz/, `make fuzz`): clang only; every library gets the coverage
# instrumentation and ASan/UBSan.
option(MPCB_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(MPCB_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# xsimd is header-only; its CMake package would also link xtl, which it does not need.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

enable_testing()
include(GoogleTest)

# One library per layer of the architecture; each depends only on the ones above it.
add_subdirectory(config_io)
add_subdirectory(ocp)
add_subdirectory(solver)
add_subdirectory(primitives)
add_subdirectory(builder)
add_subdirectory(sim)
add_subdirectory(commonroad)
add_subdirectory(report)
add_subdirectory(apps)
add_subdirectory(examples)
add_subdirectory(fuzz)
if(MPCB_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MPCB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

cmake_minimum_required(VERSION 3.20)
project(tutrace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TUTRACE_BUILD_TESTS "Build the GoogleTest suite" ON)

# The real DAVIS mask sequences (one folder each) that the tests and benchmarks run
# on: non-commercial data, kept outside the repository, by default beside the checkout.
# A TUTRACE_REAL_DATA environment variable seeds the first configure; at run time, when
# set, it overrides the folder for the test and bench executables (the Xvfb window
# test's command is fixed when CMake configures).
if(NOT "$ENV{TUTRACE_REAL_DATA}" STREQUAL "")
  set(TUTRACE_REAL_DATA_DEFAULT "$ENV{TUTRACE_REAL_DATA}")
else()
  get_filename_component(TUTRACE_REAL_DATA_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data/real" ABSOLUTE)
endif()
set(TUTRACE_REAL_DATA "${TUTRACE_REAL_DATA_DEFAULT}" CACHE PATH
  "Folder of the real mask sequences (one sub-folder each) for the tests and benchmarks")

# Reliability builds (docs/reliability.md). One clang tree can have both: the test
# suite then runs under ASan+UBSan and the fuzz targets are built beside it.
option(TUTRACE_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer; any report aborts" OFF)
option(TUTRACE_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# The core's portable code paths on x86-64 too (CI builds them once: they are what other
# architectures run, and must give the same bits as the SSE2 ones).
option(TUTRACE_NO_SIMD "Build the core without its SSE2 and little-endian fast paths" OFF)
if(TUTRACE_NO_SIMD)
  add_compile_definitions(TUTRACE_NO_SIMD)
endif()
if(TUTRACE_SANITIZE)
  # no-recover: a UBSan report would otherwise print and carry on, leaving CI green.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(TUTRACE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TUTRACE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for all code; only the fuzz targets link libFuzzer's main().
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings are errors for project code only (third-party headers come in as SYSTEM).
add_library(tutrace_warnings INTERFACE)
# -Wrestrict/-Wstringop-overflow: GCC 12 false positives inside libstdc++ string code (GCC bug 105329).
target_compile_options(tutrace_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-stringop-overflow>)

include(third_party/dependencies.cmake)
add_subdirectory(core)
add_subdirectory(hosts)

if(TUTRACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # Benchmarks (docs/evaluation.md, docs/reliability.md): built with the tests (they share
  # the generated shots), run by hand only, never by ctest or CI.
  add_subdirectory(bench)
endif()

option(TUTRACE_BUILD_GUI "Build the editor (tutrace-gui) and its tests" ON)
if(TUTRACE_BUILD_GUI)
  add_subdirectory(app)
  if(TUTRACE_BUILD_TESTS)
    add_subdirectory(tests/gui)
  endif()
endif()

# The Python module (python/): built into build/python/tutrace, installed by pip from
# the repository root (pyproject.toml).
# Off by default in the sanitizer and fuzz trees: an instrumented module only loads into
# a Python started with the sanitizer's run-time preloaded.
if(TUTRACE_SANITIZE OR TUTRACE_FUZZ)
  set(TUTRACE_PYTHON_DEFAULT OFF)
else()
  set(TUTRACE_PYTHON_DEFAULT ON)
endif()
option(TUTRACE_PYTHON "Build the Python module tutrace (pybind11)" ${TUTRACE_PYTHON_DEFAULT})
if(TUTRACE_PYTHON)
  add_subdirectory(python)
endif()

if(TUTRACE_FUZZ)
  add_subdirectory(fuzz)
endif()

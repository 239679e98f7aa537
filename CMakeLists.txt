cmake_minimum_required(VERSION 3.20)
project(tutrace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TUTRACE_BUILD_TESTS "Build the GoogleTest suite" ON)

# Warnings are errors for project code only (third-party headers come in as SYSTEM).
add_library(tutrace_warnings INTERFACE)
# -Wrestrict/-Wstringop-overflow: GCC 12 false positives inside libstdc++ string code (GCC bug 105329).
target_compile_options(tutrace_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-stringop-overflow>)

include(third_party/dependencies.cmake)
add_subdirectory(core)

if(TUTRACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()

option(TUTRACE_BUILD_GUI "Build the editor (tutrace-gui) and its tests" ON)
if(TUTRACE_BUILD_GUI)
  add_subdirectory(app)
  if(TUTRACE_BUILD_TESTS)
    add_subdirectory(tests/gui)
  endif()
endif()

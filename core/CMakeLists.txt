# tutrace_core: the plain C++ library (no GL, no UI). One stage per file pair, in a folder
# per pipeline stage (src/input, contour, match, untangle, prune, shape, export) beside
# src/support (geometry, grids, worker pool, files); private headers are included by
# their path below src/.
file(GLOB_RECURSE TUTRACE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tutrace_core STATIC ${TUTRACE_CORE_SOURCES})
target_include_directories(tutrace_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tutrace_core
  PUBLIC Threads::Threads
  PRIVATE tutrace_warnings tutrace_stb JPEG::JPEG ZLIB::ZLIB nlohmann_json::nlohmann_json
    PkgConfig::OPENEXR PkgConfig::TIFF PkgConfig::FFMPEG)

# The command line's parsing on its own, so fuzz/fuzz_cli_options.cpp can drive it.
add_library(tutrace_cli_options STATIC tools/cli_options.cpp)
target_include_directories(tutrace_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(tutrace_cli_options PUBLIC tutrace_core PRIVATE tutrace_warnings CLI11::CLI11)

add_executable(tutrace tools/cli.cpp)
target_link_libraries(tutrace PRIVATE tutrace_cli_options tutrace_core tutrace_warnings nlohmann_json::nlohmann_json)

# Writes the synthetic sample sequence committed as assets/sample (see assets/README.md).
add_executable(tutrace-make-sample tools/make_sample.cpp)
target_link_libraries(tutrace-make-sample PRIVATE tutrace_warnings tutrace_stb)

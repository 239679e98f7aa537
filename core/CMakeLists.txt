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
    PkgConfig::OPENEXR PkgConfig::TIFF PkgConfig::DEFLATE ${CMAKE_DL_LIBS})
# FFmpeg's headers only: its libraries are opened when a video is read
# (src/input/video_library.h), not loaded with every program.
target_include_directories(tutrace_core SYSTEM PRIVATE $<TARGET_PROPERTY:PkgConfig::FFMPEG,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(tutrace_core PRIVATE $<TARGET_PROPERTY:PkgConfig::FFMPEG,INTERFACE_COMPILE_OPTIONS>)
# Linked into the Python extension module (python/) as well as the executables. Position-
# independent code would otherwise let every exported function be interposed, and so
# never be inlined: 30 % more CPU on the pipeline.
set_target_properties(tutrace_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(tutrace_core PRIVATE -fno-semantic-interposition)

# The command line's parsing on its own, so fuzz/fuzz_cli_options.cpp can drive it.
add_library(tutrace_cli_options STATIC tools/cli_options.cpp tools/batch_manifest.cpp)
target_include_directories(tutrace_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(tutrace_cli_options PUBLIC tutrace_core PRIVATE tutrace_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)

# What run and eval do around the pipeline (loading the matte, the eval figures and
# report), shared with the Python module so both trace and measure alike.
add_library(tutrace_cli_run STATIC tools/run_steps.cpp tools/eval_report.cpp)
target_link_libraries(tutrace_cli_run PUBLIC tutrace_cli_options nlohmann_json::nlohmann_json PRIVATE tutrace_warnings)
set_target_properties(tutrace_cli_options tutrace_cli_run PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(tutrace tools/cli.cpp tools/cli_batch.cpp)
target_link_libraries(tutrace PRIVATE tutrace_cli_run tutrace_core tutrace_warnings nlohmann_json::nlohmann_json)

# Writes the synthetic sample sequence committed as assets/sample (see assets/README.md).
add_executable(tutrace-make-sample tools/make_sample.cpp)
target_link_libraries(tutrace-make-sample PRIVATE tutrace_warnings tutrace_stb)

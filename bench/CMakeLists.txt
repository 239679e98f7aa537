# Benchmarks and bench tools: built with the project, never run by ctest.
add_executable(tutrace-make-shot make_shot.cpp)
target_link_libraries(tutrace-make-shot PRIVATE tutrace_synthetic tutrace_warnings)

add_library(tutrace_alloc_tracker OBJECT alloc_tracker.cpp)
target_link_libraries(tutrace_alloc_tracker PRIVATE tutrace_warnings)

add_executable(tutrace-bench-untangle untangle_scaling.cpp $<TARGET_OBJECTS:tutrace_alloc_tracker>)
target_link_libraries(tutrace-bench-untangle PRIVATE tutrace_synthetic tutrace_warnings)

add_executable(tutrace-bench-e2e end_to_end.cpp $<TARGET_OBJECTS:tutrace_alloc_tracker>)
target_link_libraries(tutrace-bench-e2e PRIVATE tutrace_synthetic tutrace_real_data tutrace_warnings)

# What a pruning slider costs (docs/evaluation.md): cached re-runs against the targets.
add_executable(tutrace-bench-rerun rerun.cpp)
target_link_libraries(tutrace-bench-rerun PRIVATE tutrace_synthetic tutrace_real_data tutrace_warnings)

# Memory bench for big shots (docs/evaluation.md). Built with everything, never run
# by ctest or CI: it writes about 100 8K PNGs and takes minutes.
add_executable(tutrace-bench-8k bench_8k.cpp)
target_link_libraries(tutrace-bench-8k PRIVATE tutrace_core tutrace_warnings tutrace_stb)

# Quality and speed evaluation against frame-by-frame tracers: libpotrace
# in-process (Debian libpotrace-dev, no pkg-config file), VTracer through Node
# (bench/vtracer/trace_polygons.mjs). The library is also linked by the tests.
find_path(POTRACE_INCLUDE_DIR potracelib.h REQUIRED)
find_library(POTRACE_LIBRARY potrace REQUIRED)
add_library(tutrace_baselines STATIC baselines/paths.cpp baselines/potrace_baseline.cpp baselines/process.cpp
  baselines/path_distance.cpp baselines/vtracer_baseline.cpp compare_table.cpp artist_figures.cpp curve_comparison.cpp shape_set_figures.cpp)
target_include_directories(tutrace_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tutrace_baselines SYSTEM PRIVATE ${POTRACE_INCLUDE_DIR})
target_link_libraries(tutrace_baselines PUBLIC tutrace_core tutrace_synthetic
  PRIVATE ${POTRACE_LIBRARY} tutrace_stb nlohmann_json::nlohmann_json tutrace_warnings)

add_executable(tutrace-bench-compare compare.cpp)
target_link_libraries(tutrace-bench-compare PRIVATE tutrace_baselines tutrace_synthetic tutrace_real_data CLI11::CLI11
  tutrace_warnings)
target_compile_definitions(tutrace-bench-compare PRIVATE TUTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TUTRACE_BINARY_DIR="${PROJECT_BINARY_DIR}" TUTRACE_CLI_PATH="$<TARGET_FILE:tutrace>")
add_dependencies(tutrace-bench-compare tutrace)

# OpenEXR decode time per frame against PNG at 854 x 480 (docs/evaluation.md).
add_executable(tutrace-bench-inputs input_decode.cpp)
target_link_libraries(tutrace-bench-inputs PRIVATE tutrace_core tutrace_matte_writers tutrace_warnings tutrace_stb)
target_include_directories(tutrace-bench-inputs PRIVATE ${PROJECT_SOURCE_DIR}/core/src)

# Benchmarks and bench tools: built with the project, never run by ctest.
add_executable(tutrace-make-shot make_shot.cpp)
target_link_libraries(tutrace-make-shot PRIVATE tutrace_synthetic tutrace_warnings)

add_library(tutrace_alloc_tracker OBJECT alloc_tracker.cpp)
target_link_libraries(tutrace_alloc_tracker PRIVATE tutrace_warnings)

add_executable(tutrace-bench-untangle untangle_scaling.cpp $<TARGET_OBJECTS:tutrace_alloc_tracker>)
target_link_libraries(tutrace-bench-untangle PRIVATE tutrace_synthetic tutrace_warnings)

add_executable(tutrace-bench-e2e end_to_end.cpp $<TARGET_OBJECTS:tutrace_alloc_tracker>)
target_link_libraries(tutrace-bench-e2e PRIVATE tutrace_synthetic tutrace_warnings)
target_compile_definitions(tutrace-bench-e2e PRIVATE TUTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Memory bench for big shots (README "Reliability"). Built with everything, never run
# by ctest or CI: it writes about 100 8K PNGs and takes minutes.
add_executable(tutrace-bench-8k bench_8k.cpp)
target_link_libraries(tutrace-bench-8k PRIVATE tutrace_core tutrace_warnings tutrace_stb)

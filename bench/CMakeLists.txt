# Memory bench for big shots (README "Reliability"). Built with everything, never run
# by ctest or CI: it writes about 100 8K PNGs and takes minutes.
add_executable(tutrace-bench-8k bench_8k.cpp)
target_link_libraries(tutrace-bench-8k PRIVATE tutrace_core tutrace_warnings tutrace_stb)

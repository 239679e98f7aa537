# Benchmarks and bench tools: built with the project, never run by ctest.
add_executable(tutrace-make-shot make_shot.cpp)
target_link_libraries(tutrace-make-shot PRIVATE tutrace_synthetic tutrace_warnings)

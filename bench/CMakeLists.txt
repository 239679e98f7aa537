# Benchmarks and bench tools: built with the project, never run by ctest.
add_executable(tutrace-make-shot make_shot.cpp)
target_link_libraries(tutrace-make-shot PRIVATE tutrace_synthetic tutrace_warnings)

add_library(tutrace_alloc_tracker OBJECT alloc_tracker.cpp)
target_link_libraries(tutrace_alloc_tracker PRIVATE tutrace_warnings)

add_executable(tutrace-bench-untangle untangle_scaling.cpp $<TARGET_OBJECTS:tutrace_alloc_tracker>)
target_link_libraries(tutrace-bench-untangle PRIVATE tutrace_synthetic tutrace_warnings)

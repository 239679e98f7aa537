# GUI tests: screenshot goldens and synthetic-input interaction tests, rendered
# offscreen with OSMesa (llvmpipe), so they run in ctest with no display.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(tutrace_gui_tests test_screenshots.cpp test_interaction.cpp test_worker.cpp test_project_file.cpp
  gui_test_support.cpp)
target_link_libraries(tutrace_gui_tests PRIVATE tutrace_editor tutrace_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(tutrace_gui_tests PRIVATE TUTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TUTRACE_GUI_ARTIFACTS="${CMAKE_CURRENT_BINARY_DIR}/artifacts")
gtest_discover_tests(tutrace_gui_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 LABELS gui ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;LP_NUM_THREADS=1")

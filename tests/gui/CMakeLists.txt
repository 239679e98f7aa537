# GUI tests: screenshot goldens and synthetic-input interaction tests, rendered
# offscreen with OSMesa (llvmpipe), so they run in ctest with no display.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(tutrace_gui_tests test_screenshots.cpp test_interaction.cpp test_worker.cpp test_project_file.cpp test_files.cpp
  gui_test_support.cpp)
target_link_libraries(tutrace_gui_tests PRIVATE tutrace_editor tutrace_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(tutrace_gui_tests PRIVATE TUTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TUTRACE_GUI_ARTIFACTS="${CMAKE_CURRENT_BINARY_DIR}/artifacts")
gtest_discover_tests(tutrace_gui_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 LABELS gui ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;LP_NUM_THREADS=1")

# The documented headless command itself, end to end (no display needed).
add_test(NAME gui_headless_screenshot
  COMMAND tutrace-gui --headless --size 1280x800 --frame 10 --layers shape,complex,qc
          --screenshot ${CMAKE_CURRENT_BINARY_DIR}/headless.png ${PROJECT_SOURCE_DIR}/assets/sample)
set_tests_properties(gui_headless_screenshot PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;LP_NUM_THREADS=1;DISPLAY=;WAYLAND_DISPLAY=")

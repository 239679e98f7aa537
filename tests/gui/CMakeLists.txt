# GUI tests: screenshot goldens and synthetic-input interaction tests, rendered
# offscreen with OSMesa (llvmpipe), so they run in ctest with no display.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(tutrace_gui_tests test_screenshots.cpp test_interaction.cpp test_bezier_editing.cpp test_worker.cpp
  test_project_file.cpp test_files.cpp test_editor_parameters.cpp test_shape_set.cpp test_label_map_editor.cpp
  test_action_script.cpp test_conventions.cpp test_debugger_view.cpp
  test_point_edits.cpp test_timeline.cpp test_ripple_range.cpp test_view_goldens.cpp test_transform_box.cpp
  gui_test_support.cpp)
target_link_libraries(tutrace_gui_tests PRIVATE tutrace_editor tutrace_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(tutrace_gui_tests PRIVATE TUTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TUTRACE_GUI_ARTIFACTS="${CMAKE_CURRENT_BINARY_DIR}/artifacts" TUTRACE_GUI_PATH="$<TARGET_FILE:tutrace-gui>")
add_dependencies(tutrace_gui_tests tutrace-gui)
gtest_discover_tests(tutrace_gui_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 LABELS gui ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;LP_NUM_THREADS=1")

# The documented headless command itself, end to end (no display needed).
add_test(NAME gui_headless_screenshot
  COMMAND tutrace-gui --headless --size 1280x800 --frame 10 --layers shape,complex,qc
          --screenshot ${CMAKE_CURRENT_BINARY_DIR}/headless.png ${PROJECT_SOURCE_DIR}/assets/sample)
set_tests_properties(gui_headless_screenshot PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;LP_NUM_THREADS=1;DISPLAY=;WAYLAND_DISPLAY=")

# The editor in a real window (GLFW + GLX) under Xvfb for 10 s on a real sequence
# (TUTRACE_REAL_DATA, top-level CMakeLists.txt), then a grab of the window. Not in the
# sanitizer tree: X and Mesa's GLX libraries keep allocations alive that LeakSanitizer
# would report as theirs. Without xvfb-run (Debian package xvfb) it is left out.
if(NOT TUTRACE_SANITIZE)
  find_program(TUTRACE_XVFB_RUN xvfb-run)
  if(TUTRACE_XVFB_RUN)
    add_test(NAME gui_window_under_xvfb
      COMMAND ${TUTRACE_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
              $<TARGET_FILE:tutrace-gui> --exit-after 10 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/xvfb_window.png
              ${TUTRACE_REAL_DATA}/parkour)
    set_tests_properties(gui_window_under_xvfb PROPERTIES LABELS gui TIMEOUT 120)
  else()
    message(STATUS "xvfb-run not found (Debian package xvfb; scripts/deps.sh installs it): "
                   "the window test gui_window_under_xvfb is skipped")
  endif()
endif()

# The UI thread while scrubbing a 1080p shot with every layer on (bench/ui_scrub.cpp):
# built here, beside the editor it drives; run by hand only.
add_executable(tutrace-bench-ui ${PROJECT_SOURCE_DIR}/bench/ui_scrub.cpp)
target_link_libraries(tutrace-bench-ui PRIVATE tutrace_editor tutrace_synthetic tutrace_warnings)

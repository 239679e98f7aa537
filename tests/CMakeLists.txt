find_package(GTest REQUIRED)

# Where the tests and benchmarks find the real sequences: realDataFolder() in
# support/real_data.h, from TUTRACE_REAL_DATA (top-level CMakeLists.txt).
add_library(tutrace_real_data INTERFACE)
target_include_directories(tutrace_real_data INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(tutrace_real_data INTERFACE TUTRACE_REAL_DATA_DIR="${TUTRACE_REAL_DATA}")

# Generated shots with known motion, shared by the tests and the benchmarks.
add_library(tutrace_synthetic STATIC support/synthetic_shots.cpp support/truth_shots.cpp)
target_include_directories(tutrace_synthetic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(tutrace_synthetic PUBLIC tutrace_core PRIVATE tutrace_warnings tutrace_stb)
# The truth shots index their outlines with core's private segment grid.
target_include_directories(tutrace_synthetic PRIVATE ${PROJECT_SOURCE_DIR}/core/src)

# OpenEXR, TIFF and video mattes written with the libraries the loader reads them with
# (tests, fuzz seeds, the input bench).
add_library(tutrace_matte_writers STATIC support/matte_writers.cpp)
target_include_directories(tutrace_matte_writers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(tutrace_matte_writers PRIVATE tutrace_warnings PkgConfig::OPENEXR PkgConfig::TIFF PkgConfig::FFMPEG)

include(GoogleTest)
file(GLOB TUTRACE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(tutrace_tests ${TUTRACE_TEST_SOURCES})
target_link_libraries(tutrace_tests PRIVATE tutrace_core tutrace_synthetic tutrace_real_data tutrace_warnings
  tutrace_stb nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
# The hostile-input tests write PNGs with zlib (one whose data inflates to 1 GiB).
target_link_libraries(tutrace_tests PRIVATE ZLIB::ZLIB tutrace_matte_writers PkgConfig::OPENEXR)
target_compile_definitions(tutrace_tests PRIVATE
  TUTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TUTRACE_CLI_PATH="$<TARGET_FILE:tutrace>")
add_dependencies(tutrace_tests tutrace)
gtest_discover_tests(tutrace_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# White-box tests of private core helpers (e.g. core/src/match/knn.h).
target_include_directories(tutrace_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# Exporter round trips render with Debian's librlottie (a real Lottie reader).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RLOTTIE REQUIRED IMPORTED_TARGET rlottie)
target_link_libraries(tutrace_tests PRIVATE PkgConfig::RLOTTIE)
# The evaluation instrument (bench/): Potrace baseline, VTracer SVG reader, table generator.
target_link_libraries(tutrace_tests PRIVATE tutrace_baselines)

# The source tree's standing rules (file length, no path outside the repository).
add_test(NAME SourceTree.NoFileOver600LinesAndNoPathOutsideTheRepository
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/check_layout.cmake)

# The host plug-ins. Nuke's runs against the stand-in `nuke` module of the exporter tests
# (tests/export/nuke_stub), not a real Nuke.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME HostPlugins.NukeTracesTheSelectedRead
  COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/hosts -p test_nuke_plugin.py -v)
set_tests_properties(HostPlugins.NukeTracesTheSelectedRead PROPERTIES TIMEOUT 300 ENVIRONMENT
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/export/nuke_stub:${PROJECT_SOURCE_DIR}/hosts/nuke;TUTRACE_CLI=$<TARGET_FILE:tutrace>;TUTRACE_SAMPLE=${PROJECT_SOURCE_DIR}/assets/sample")
# Blender's runs in the real Blender 3.4, headless, installing the add-on zip the build
# writes into a user scripts folder of the build tree.
add_test(NAME HostPlugins.BlenderAddonBuildsTheTracedMask
  COMMAND blender -b --factory-startup --python-exit-code 9 --python ${CMAKE_CURRENT_SOURCE_DIR}/hosts/test_blender_addon.py)
set_tests_properties(HostPlugins.BlenderAddonBuildsTheTracedMask PROPERTIES TIMEOUT 600 ENVIRONMENT
  "BLENDER_USER_SCRIPTS=${CMAKE_CURRENT_BINARY_DIR}/blender_user_scripts;TUTRACE_ADDON_ZIP=${TUTRACE_BLENDER_ADDON_ZIP};TUTRACE_CLI=$<TARGET_FILE:tutrace>;TUTRACE_SAMPLE=${PROJECT_SOURCE_DIR}/assets/sample")

# libFuzzer targets (TUTRACE_FUZZ=ON, clang). Seed corpora: fuzz/corpus/<target>/.
# scripts/fuzz.sh runs each for a fixed time; any crash, leak, sanitizer report or
# timeout makes it fail.
set(TUTRACE_FUZZ_TARGETS fuzz_mask_decode fuzz_label_decode fuzz_sequence_names fuzz_shape_json fuzz_project_file fuzz_contour
    fuzz_cli_options fuzz_exr_decode fuzz_tiff_decode fuzz_video_decode)
# The editor's command line needs the GUI tree (its parser lives in app/host/).
if(TARGET tutrace_command_line)
  list(APPEND TUTRACE_FUZZ_TARGETS fuzz_gui_command_line)
endif()
foreach(target IN LISTS TUTRACE_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE tutrace_core tutrace_warnings)
  # The decoder targets drive private decoders (core/src/input/mask_decode.h, label_decode.h,
  # exr_decode.h, tiff_decode.h, video_decode.h).
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# Repair PNG CRCs before decoding, so mutations reach the inflate and the decoders.
target_link_libraries(fuzz_mask_decode PRIVATE ZLIB::ZLIB)
target_link_libraries(fuzz_label_decode PRIVATE ZLIB::ZLIB)
target_link_libraries(fuzz_cli_options PRIVATE tutrace_cli_options)
if(TARGET tutrace_command_line)
  target_link_libraries(fuzz_gui_command_line PRIVATE tutrace_command_line)
endif()

# Writes the committed seed corpora (plain executable, not a fuzzer).
add_executable(tutrace-fuzz-seeds make_seeds.cpp)
target_link_libraries(tutrace-fuzz-seeds PRIVATE tutrace_core tutrace_warnings tutrace_stb JPEG::JPEG ZLIB::ZLIB)

# Writes the OpenEXR, TIFF and video seeds with the libraries the loader reads them with.
if(TARGET tutrace_matte_writers)
  add_executable(tutrace-fuzz-input-seeds make_input_seeds.cpp)
  target_link_libraries(tutrace-fuzz-input-seeds PRIVATE tutrace_matte_writers tutrace_warnings)
endif()

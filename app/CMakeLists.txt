# tutrace-gui: the editor. tutrace_editor holds everything but the window loop, so
# the GUI tests link it with the OSMesa host and never need GLFW or a display.
# Debian's imgui 1.86: libimgui.a already contains the GLFW backend (used as is) and
# an OpenGL3 backend bound to libGL (not used: we compile our own copy against the
# run-time GL table, see gl/imgui_impl_opengl3_custom.cpp). Default imconfig (ABI).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
set(TUTRACE_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "imgui backend sources of the Debian libimgui-dev package")
find_file(TUTRACE_IMGUI_OPENGL3_SOURCE imgui_impl_opengl3.cpp PATHS ${TUTRACE_IMGUI_BACKENDS} NO_DEFAULT_PATH REQUIRED)
find_path(TUTRACE_GLCOREARB GL/glcorearb.h REQUIRED)
find_file(TUTRACE_FONT_SANS DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED)
find_file(TUTRACE_FONT_MONO DejaVuSansMono.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED)

# Shaders embedded at build time (no run-time file access).
file(GLOB TUTRACE_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(TUTRACE_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders_embedded.h)
add_custom_command(OUTPUT ${TUTRACE_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${TUTRACE_SHADER_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${TUTRACE_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders/")

# Our build of the OpenGL3 backend: third-party code, so no -Werror here.
add_library(tutrace_imgui_gl3 STATIC gl/imgui_impl_opengl3_custom.cpp gl/gl_api.cpp)
target_include_directories(tutrace_imgui_gl3 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tutrace_imgui_gl3 SYSTEM PUBLIC ${TUTRACE_GLCOREARB})
target_compile_definitions(tutrace_imgui_gl3 PRIVATE IMGUI_OPENGL3_BACKEND_SOURCE="${TUTRACE_IMGUI_OPENGL3_SOURCE}")
target_link_libraries(tutrace_imgui_gl3 PUBLIC PkgConfig::IMGUI)
target_include_directories(tutrace_imgui_gl3 SYSTEM PUBLIC /usr/include/imgui/backends)

add_library(tutrace_editor STATIC
  editor/document.cpp editor/document_files.cpp editor/edit_model.cpp editor/pipeline_worker.cpp
  editor/editor.cpp editor/editor_edits.cpp editor/editor_shape_edits.cpp editor/editor_key_edits.cpp editor/editor_documents.cpp editor/frame_textures.cpp
  editor/menu_bar.cpp editor/modals.cpp editor/status_bar.cpp editor/shortcuts.cpp
  editor/viewport_view.cpp editor/viewport_shape.cpp editor/viewport_motion.cpp editor/viewport_transform_box.cpp editor/transform_box.cpp
  editor/timeline_view.cpp editor/timeline_keys.cpp editor/timeline_ripple.cpp editor/panels.cpp editor/shapes_panel.cpp
  editor/shape_style.cpp editor/file_browser.cpp
  editor/exporters.cpp editor/theme.cpp editor/plate_image.cpp editor/point_edits.cpp
  editor/parameter_panel.cpp editor/error_figures.cpp editor/complex_marks.cpp editor/viewport_debug.cpp
  editor/complex_debugger.cpp
  render/viewport_renderer.cpp gl/offscreen_context.cpp host/offscreen_host.cpp host/headless.cpp host/action_script.cpp
  ${TUTRACE_SHADER_HEADER})
target_include_directories(tutrace_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(tutrace_editor PRIVATE TUTRACE_FONT_SANS="${TUTRACE_FONT_SANS}"
  TUTRACE_FONT_MONO="${TUTRACE_FONT_MONO}")
set_source_files_properties(editor/theme.cpp PROPERTIES OBJECT_DEPENDS "${TUTRACE_FONT_SANS};${TUTRACE_FONT_MONO}")
target_link_libraries(tutrace_editor PUBLIC tutrace_core tutrace_imgui_gl3 tutrace_stb Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE tutrace_warnings)

# The command line's parsing, free of GL, GLFW and ImGui so fuzz/fuzz_gui_command_line.cpp
# links it alone.
add_library(tutrace_command_line STATIC host/command_line.cpp)
target_include_directories(tutrace_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tutrace_command_line PUBLIC tutrace_core PRIVATE tutrace_warnings)

add_executable(tutrace-gui main.cpp)
target_link_libraries(tutrace-gui PRIVATE tutrace_command_line tutrace_editor PkgConfig::GLFW3 tutrace_warnings)

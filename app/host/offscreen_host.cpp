// Offscreen editor host (see offscreen_host.h).
#include "host/offscreen_host.h"

#include <chrono>
#include <ctime>

#include <stb_image_write.h>

#include "editor/keys.h"
#include "editor/theme.h"
#include "gl/gl_api.h"
#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "imgui_impl_opengl3.h"

namespace tutrace::app {

namespace {
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

OffscreenHost::~OffscreenHost() {
  editor_.reset();  // GL objects go while the context is current
  if (backend_) ImGui_ImplOpenGL3_Shutdown();
  if (imgui_) ImGui::DestroyContext(imgui_);
}

bool OffscreenHost::create(int width, int height, EditorConfig config, std::string* error) {
  if (!context_.create(width, height)) {
    if (error) *error = context_.error();
    return false;
  }
  IMGUI_CHECKVERSION();
  imgui_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no layout state between runs
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.BackendPlatformName = "tutrace_offscreen";
  keys::installKeyMap(io);
  theme::apply(config.ui_scale);
  theme::loadFonts(config.ui_scale);
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    if (error) *error = "the imgui OpenGL3 backend failed to initialise";
    return false;
  }
  backend_ = true;
  editor_ = std::make_unique<Editor>(std::move(config));
  return editor_->initGraphics(error);
}

double OffscreenHost::frame(double delta_seconds) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = threadCpuSeconds();
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = static_cast<float>(delta_seconds);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  editor_->draw();
  ImGui::Render();
  last_ui_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  last_ui_cpu_seconds_ = threadCpuSeconds() - cpu_start;
  gl::api.Viewport(0, 0, context_.width(), context_.height());
  gl::api.ClearColor(0.1f, 0.1f, 0.11f, 1.0f);
  gl::api.Clear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  gl::api.Finish();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void OffscreenHost::settle(int extra_frames) {
  // Several passes: a snapshot can trigger more work (e.g. remapped pins).
  for (int pass = 0; pass < 4; ++pass) {
    editor_->worker().waitIdle();
    editor_->waitForPlate();
    frame();
  }
  for (int i = 0; i < extra_frames; ++i) frame();
}

bool OffscreenHost::writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
  // Encode in memory, then write atomically like every other Tutrace output.
  std::string png;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, width, height, 4, rgba.data(), width * 4)) return false;
  try {
    writeFileAtomically(path, png);
  } catch (const Error&) {
    return false;
  }
  return true;
}

}  // namespace tutrace::app

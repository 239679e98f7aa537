// GPU side of the viewport: uploads the current frame's layers (raw mask, cleaned
// mask, shape raster) and an optional plate as textures, and composites them with
// shaders/plate.* from inside the ImGui draw list (a draw callback), so the image
// sits under the vector overlays ImGui draws. Needs the GL context current and
// gl::api loaded; no ImGui state is kept here besides the callback.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "imgui.h"

namespace tutrace::app {

struct CompositeSettings {
  float mask_opacity = 0.55f;
  bool mask_outline = false;  // the cleaned mask's edge in outline_color, not a tint
  ImVec4 outline_color{0.35f, 0.95f, 0.45f, 1.0f};
  float plate_opacity = 1.0f;
  bool qc = false;
  float qc_opacity = 0.85f;
  ImVec4 mask_color{0.82f, 0.84f, 0.86f, 1.0f};
  ImVec4 cleaned_color{0.85f, 0.62f, 0.18f, 1.0f};  // raw pixels the cleaning dropped
  ImVec4 added_color{0.93f, 0.20f, 0.42f, 1.0f};    // shape covers, mask does not
  ImVec4 missed_color{0.16f, 0.78f, 0.90f, 1.0f};   // mask covers, shape does not
};

class ViewportRenderer {
 public:
  ViewportRenderer() = default;
  ~ViewportRenderer();
  ViewportRenderer(const ViewportRenderer&) = delete;
  ViewportRenderer& operator=(const ViewportRenderer&) = delete;

  // Compiles the shaders; false (with the log in `error`) on failure.
  bool init(std::string* error);
  // layers: RGBA8 [w*h*4], R raw, G cleaned, B shape raster (0 or 255), top row first.
  void uploadLayers(int width, int height, const std::vector<std::uint8_t>& layers);
  void uploadPlate(int width, int height, const std::vector<std::uint8_t>& rgba);
  void clearPlate() { has_plate_ = false; }
  bool hasPlate() const { return has_plate_; }

  // The UI's font atlas, rebuilt at another size, into the texture ImGui draws text
  // with, in place: the texture keeps its name, which draw data may still hold.
  static void uploadFontAtlas();

  // Queues the image quad [image_min, image_max] (screen pixels) into `list`.
  void draw(ImDrawList* list, ImVec2 image_min, ImVec2 image_max, const CompositeSettings& settings);

 private:
  static void callback(const ImDrawList* list, const ImDrawCmd* cmd);
  void render();

  unsigned int program_ = 0, vao_ = 0, vbo_ = 0;
  unsigned int layers_tex_ = 0, plate_tex_ = 0;
  int layers_w_ = 0, layers_h_ = 0;
  int plate_w_ = 0, plate_h_ = 0;
  bool has_plate_ = false;
  bool has_layers_ = false;
  // What the pending callback draws (one viewport per frame).
  ImVec2 min_{}, max_{};
  ImVec2 display_pos_{}, display_size_{};
  CompositeSettings settings_;
};

}  // namespace tutrace::app

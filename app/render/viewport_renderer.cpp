// Viewport image compositing with the embedded shaders (see viewport_renderer.h).
#include "render/viewport_renderer.h"

#include <cstdint>
#include <string>

#include "gl/gl_api.h"
#include "shaders_embedded.h"

namespace tutrace::app {

namespace {

unsigned int compile(GLenum type, const char* source, std::string* error) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    if (error) *error = std::string("shader compile error: ") + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

void setupTexture(unsigned int* tex) {
  glGenTextures(1, tex);
  glBindTexture(GL_TEXTURE_2D, *tex);
  // Nearest: zoomed-in mask pixels stay square, as in a compositing viewer.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace

ViewportRenderer::~ViewportRenderer() {
  if (!program_) return;  // never initialised (or no context)
  glDeleteProgram(program_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteTextures(1, &layers_tex_);
  glDeleteTextures(1, &plate_tex_);
}

bool ViewportRenderer::init(std::string* error) {
  const GLuint vs = compile(GL_VERTEX_SHADER, shaders::kShader_plate_vert, error);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, shaders::kShader_plate_frag, error);
  if (!vs || !fs) return false;
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDetachShader(program_, vs);
  glDetachShader(program_, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    if (error) *error = std::string("shader link error: ") + log;
    return false;
  }
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, 16 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), reinterpret_cast<void*>(2 * sizeof(float)));
  glBindVertexArray(0);
  setupTexture(&layers_tex_);
  setupTexture(&plate_tex_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);  // the plate is a photo
  return true;
}

void ViewportRenderer::uploadLayers(int width, int height, const std::vector<std::uint8_t>& layers) {
  glBindTexture(GL_TEXTURE_2D, layers_tex_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (width != layers_w_ || height != layers_h_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, layers.data());
    layers_w_ = width;
    layers_h_ = height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, layers.data());
  }
  has_layers_ = true;
}

void ViewportRenderer::uploadPlate(int width, int height, const std::vector<std::uint8_t>& rgba) {
  glBindTexture(GL_TEXTURE_2D, plate_tex_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (width != plate_w_ || height != plate_h_) {  // new storage only when the size changes
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    plate_w_ = width;
    plate_h_ = height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  }
  has_plate_ = true;
}

void ViewportRenderer::uploadFontAtlas() {
  ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
  const ImTextureID texture = atlas.TexID;
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  atlas.GetTexDataAsRGBA32(&pixels, &width, &height);
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(texture)));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
  atlas.SetTexID(texture);
}

void ViewportRenderer::draw(ImDrawList* list, ImVec2 image_min, ImVec2 image_max, const CompositeSettings& settings) {
  if (!program_ || !has_layers_) return;
  min_ = image_min;
  max_ = image_max;
  settings_ = settings;
  const ImGuiIO& io = ImGui::GetIO();
  display_pos_ = ImVec2(0, 0);
  display_size_ = io.DisplaySize;
  list->AddCallback(&ViewportRenderer::callback, this);
  list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

void ViewportRenderer::callback(const ImDrawList*, const ImDrawCmd* cmd) {
  static_cast<ViewportRenderer*>(cmd->UserCallbackData)->render();
}

void ViewportRenderer::render() {
  const float quad[16] = {min_.x, min_.y, 0.f, 0.f, max_.x, min_.y, 1.f, 0.f,
                          min_.x, max_.y, 0.f, 1.f, max_.x, max_.y, 1.f, 1.f};
  glUseProgram(program_);
  glUniform4f(glGetUniformLocation(program_, "u_display"), display_pos_.x, display_pos_.y, display_size_.x,
              display_size_.y);
  glUniform1i(glGetUniformLocation(program_, "u_layers"), 0);
  glUniform1i(glGetUniformLocation(program_, "u_plate"), 1);
  glUniform1i(glGetUniformLocation(program_, "u_has_plate"), has_plate_ ? 1 : 0);
  glUniform1f(glGetUniformLocation(program_, "u_plate_opacity"), settings_.plate_opacity);
  glUniform1f(glGetUniformLocation(program_, "u_mask_opacity"), settings_.mask_opacity);
  glUniform1i(glGetUniformLocation(program_, "u_qc"), settings_.qc ? 1 : 0);
  glUniform1i(glGetUniformLocation(program_, "u_mask_outline"), settings_.mask_outline ? 1 : 0);
  glUniform1f(glGetUniformLocation(program_, "u_qc_opacity"), settings_.qc_opacity);
  auto rgb = [&](const char* name, const ImVec4& c) {
    glUniform4f(glGetUniformLocation(program_, name), c.x, c.y, c.z, 1.f);
  };
  rgb("u_mask_color", settings_.mask_color);
  rgb("u_outline_color", settings_.outline_color);
  rgb("u_cleaned_color", settings_.cleaned_color);
  rgb("u_added_color", settings_.added_color);
  rgb("u_missed_color", settings_.missed_color);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, plate_tex_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, layers_tex_);
  glDisable(GL_BLEND);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof quad, quad);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
}

}  // namespace tutrace::app

#include "render/canvas.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdint>

#include "core/io/errors.hpp"
#include "render/assets.hpp"
#include "render/gl/gl_api.hpp"
#include "render/projection.hpp"

namespace aeos::render {

Canvas::Canvas(int width, int height) : width_(width), height_(height), scale_(frame_scale(width, height)) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ctx_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 30.0f;
  const float base[3] = {12.5f, 15.0f, 19.0f};
  const std::string_view ttf = font_ttf();
  for (int i = 0; i < 3; ++i) {
    ImFontConfig cfg;
    cfg.FontDataOwnedByAtlas = false;  // the bytes live in the binary
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    sizes_[i] = base[i] * scale_;
    fonts_[i] = io.Fonts->AddFontFromMemoryTTF(const_cast<char*>(ttf.data()), static_cast<int>(ttf.size()),
                                               sizes_[i], &cfg, io.Fonts->GetGlyphRangesDefault());
    if (fonts_[i] == nullptr) throw OutputError("the embedded font could not be loaded");
  }
  io.FontDefault = fonts_[1];
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) throw OutputError("ImGui's OpenGL 3 backend failed to start");
  if (previous != nullptr) ImGui::SetCurrentContext(previous);
}

Canvas::~Canvas() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(ctx_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(ctx_);
  if (previous != nullptr && previous != ctx_) ImGui::SetCurrentContext(previous);
}

ImFont* Canvas::font(FontSize s) const { return fonts_[static_cast<int>(s)]; }
float Canvas::font_px(FontSize s) const { return sizes_[static_cast<int>(s)]; }

ImDrawList* Canvas::begin_frame() {
  ImGui::SetCurrentContext(ctx_);
  ImGui::GetIO().DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  ImGui::GetIO().DeltaTime = 1.0f / 30.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  return ImGui::GetBackgroundDrawList();
}

void Canvas::end_frame(uint32_t clear_rgb) {
  ImGui::Render();
  glViewport(0, 0, width_, height_);
  glClearColor(static_cast<float>((clear_rgb >> 16) & 0xFF) / 255.0f, static_cast<float>((clear_rgb >> 8) & 0xFF) / 255.0f,
               static_cast<float>(clear_rgb & 0xFF) / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Canvas::end_frame_at(int x0, int y0, int target_w, int target_h, uint32_t clear_rgb) {
  ImGui::Render();
  ImDrawData* dd = ImGui::GetDrawData();
  // The backend maps [DisplayPos, DisplayPos + DisplaySize] onto the whole viewport and offsets
  // the clip rectangles by DisplayPos, so shifting DisplayPos places the frame at (x0, y0).
  dd->DisplayPos = ImVec2(static_cast<float>(-x0), static_cast<float>(-y0));
  dd->DisplaySize = ImVec2(static_cast<float>(target_w), static_cast<float>(target_h));
  glViewport(0, 0, target_w, target_h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, target_h - y0 - height_, width_, height_);
  glClearColor(static_cast<float>((clear_rgb >> 16) & 0xFF) / 255.0f, static_cast<float>((clear_rgb >> 8) & 0xFF) / 255.0f,
               static_cast<float>(clear_rgb & 0xFF) / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  ImGui_ImplOpenGL3_RenderDrawData(dd);
}

Texture::Texture(int width, int height, const uint8_t* rgba, bool linear) : width_(width), height_(height) {
  GLint last = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &last);
  glGenTextures(1, &tex_);
  glBindTexture(GL_TEXTURE_2D, tex_);
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(last));
}

Texture::~Texture() { glDeleteTextures(1, &tex_); }

void* Texture::id() const { return reinterpret_cast<void*>(static_cast<uintptr_t>(tex_)); }

}  // namespace aeos::render

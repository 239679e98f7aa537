// File > Open / Save / Export dialog: a folder browser inside ImGui. A folder holding
// images is shown as a sequence (frame count); selecting it describes the sequence
// (pattern, frame range, size, gaps) from the core's listing.
#include "editor/file_browser.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <stb_image.h>

#include "editor/editor.h"
#include "editor/exporters.h"
#include "editor/theme.h"
#include "tutrace/error.h"
#include "tutrace/mask_sequence.h"

namespace fs = std::filesystem;

namespace tutrace::app {

namespace {

bool isImage(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".bmp" || e == ".tga" || e == ".pgm" || e == ".ppm" ||
         e == ".exr" || e == ".tif" || e == ".tiff";
}

const char* title(FileBrowser::Mode mode) {
  switch (mode) {
    case FileBrowser::Mode::OpenSequence: return "Open Mask Sequence";
    case FileBrowser::Mode::OpenProject: return "Open Project";
    case FileBrowser::Mode::OpenPlate: return "Load Plate Sequence";
    case FileBrowser::Mode::SaveProject: return "Save Project";
    case FileBrowser::Mode::Export: return "Export Shape";
  }
  return "File";
}

}  // namespace

void FileBrowser::open(Mode m, const std::string& start_directory, const std::string& name) {
  mode = m;
  open_requested = true;
  std::error_code ec;
  directory = start_directory.empty() ? fs::current_path(ec).string() : start_directory;
  file_name = name;
  selected.clear();
  info.clear();
  error.clear();
  listed_directory.clear();
}

void FileBrowser::refresh() {
  entries.clear();
  listed_directory = directory;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(directory, fs::directory_options::skip_permission_denied, ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    Entry entry{name, e.is_directory(ec), 0};
    if (entry.is_dir) {
      // Count images one level down: a folder of frames is a sequence.
      int count = 0;
      for (const auto& f : fs::directory_iterator(e.path(), fs::directory_options::skip_permission_denied, ec)) {
        if (isImage(f.path())) ++count;
        if (count > 100000) break;
      }
      entry.images = count;
    } else if (!(isImage(e.path()) || e.path().extension() == ".tutrace" || e.path().extension() == ".json")) {
      continue;
    }
    entries.push_back(entry);
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.is_dir != b.is_dir ? a.is_dir : a.name < b.name;
  });
}

void FileBrowser::describe(const std::string& path) {
  info.clear();
  try {
    const SequenceListing listing = listSequence(path);
    int w = 0, h = 0, channels = 0;
    if (!listing.files.empty()) stbi_info(listing.files.front().path.c_str(), &w, &h, &channels);
    char text[512];
    std::snprintf(text, sizeof text, "%s\n%zu frames: %d - %d (files from %lld), %d x %d%s", listing.pattern.c_str(),
                  listing.files.size(), listing.files.empty() ? 0 : listing.files.front().frame,
                  listing.files.empty() ? 0 : listing.files.back().frame, listing.source_first_frame, w, h,
                  listing.missing_frames.empty() ? "" : ", with gaps");
    info = text;
  } catch (const Error& e) {
    info = e.what();
  }
}

void FileBrowser::draw(Editor& editor) {
  const char* name = title(mode);
  if (open_requested) {
    ImGui::OpenPopup(name);
    open_requested = false;
  }
  ImGui::SetNextWindowSize(ImVec2(640, 460), ImGuiCond_Appearing);
  shown = ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_NoSavedSettings);
  if (!shown) return;
  if (listed_directory != directory) refresh();
  if (ImGui::Button("Up")) {
    directory = fs::path(directory).parent_path().string();
    selected.clear();
    info.clear();
  }
  ImGui::SameLine();
  if (const char* home = std::getenv("HOME"); home && ImGui::Button("Home")) directory = home;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  char buffer[1024];
  std::snprintf(buffer, sizeof buffer, "%s", directory.c_str());
  if (ImGui::InputText("##dir", buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue)) directory = buffer;

  const bool saving = mode == Mode::SaveProject || mode == Mode::Export;
  const float footer = ImGui::GetFrameHeightWithSpacing() * (saving ? 3.2f : 2.2f) + 44;
  if (ImGui::BeginChild("entries", ImVec2(0, -footer), true)) {
    for (Entry& e : entries) {
      const fs::path full = fs::path(directory) / e.name;
      char label[600];
      if (e.is_dir && e.images > 0) std::snprintf(label, sizeof label, "[seq]  %s   (%d images)", e.name.c_str(), e.images);
      else if (e.is_dir) std::snprintf(label, sizeof label, "[dir]  %s", e.name.c_str());
      else std::snprintf(label, sizeof label, "       %s", e.name.c_str());
      const bool clicked = ImGui::Selectable(label, selected == full.string(), ImGuiSelectableFlags_AllowDoubleClick);
      e.center = ImVec2((ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x) * 0.5f,
                        (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y) * 0.5f);
      if (clicked) {
        selected = full.string();
        if (e.is_dir && e.images > 0) describe(selected);
        else info.clear();
        if (!e.is_dir && saving) file_name = e.name;
        if (ImGui::IsMouseDoubleClicked(0) && e.is_dir) {
          directory = selected;
          selected.clear();
          info.clear();
        }
      }
    }
  }
  ImGui::EndChild();
  ImGui::TextColored(theme::kTextDim, "%s", info.c_str());
  if (saving) {
    ImGui::SetNextItemWidth(-1);
    std::snprintf(buffer, sizeof buffer, "%s", file_name.c_str());
    if (ImGui::InputText("##name", buffer, sizeof buffer)) file_name = buffer;
    if (mode == Mode::Export) {
      const auto& list = exporters();
      ImGui::SetNextItemWidth(260);
      if (ImGui::BeginCombo("format", list[exporter].name.c_str())) {
        for (int i = 0; i < static_cast<int>(list.size()); ++i)
          if (ImGui::Selectable(list[i].name.c_str(), i == exporter)) exporter = i;
        ImGui::EndCombo();
      }
    }
  }
  if (!error.empty()) ImGui::TextColored(theme::kError, "%s", error.c_str());
  const char* action = saving ? "Save" : "Open";
  bool done = false;
  const bool act = ImGui::Button(action, ImVec2(110, 0));
  action_center = ImVec2((ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x) * 0.5f,
                         (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y) * 0.5f);
  if (act) {
    const std::string target = saving ? (fs::path(directory) / file_name).string() : (selected.empty() ? directory : selected);
    switch (mode) {
      case Mode::OpenSequence: editor.requestOpen(target); done = true; break;
      case Mode::OpenPlate: editor.setPlate(target); done = true; break;
      case Mode::OpenProject:  // stays open on a project it cannot read, unless the unsaved edits are asked about first
        if (editor.dirty()) editor.requestOpen(target), done = true;
        else done = editor.openProject(target);
        break;
      case Mode::SaveProject: done = editor.saveProject(target); break;
      case Mode::Export: {
        std::string path = target;
        const std::string& ext = exporters()[exporter].extension;
        if (fs::path(path).extension() != ext) path += ext;
        done = editor.exportShape(path, exporter);
        break;
      }
    }
    if (!done) error = "Could not complete: see the status bar";
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(110, 0))) done = true;
  if (done) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace tutrace::app

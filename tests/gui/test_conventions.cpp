// The conventions an artist brings from Nuke and Silhouette: unsaved edits are asked
// about before a quit or an open (Save / Discard / Cancel), the keyboard shortcuts are
// one table without clashes that Help lists whole, save and export dialogs propose the
// sequence's name, Delete deletes the selected points, and the side panel folds away.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <tuple>

#include "editor/keys.h"
#include "editor/shortcuts.h"
#include "editor/theme.h"
#include "gui_test_support.h"
#include "screenshot_support.h"

namespace fs = std::filesystem;

namespace tutrace::test {
namespace {

using app::PendingLeave;
using app::UnsavedAnswer;

// An edit that leaves the document unsaved.
void makeDirty(app::Editor& editor) {
  editor.liveDocument().project.params.temporal.theta_kf += 0.5;
  editor.commit();
  ASSERT_TRUE(editor.dirty());
}

class Unsaved : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error(); }
  EditorFixture fx;
};

TEST_F(Unsaved, QuitWithoutEditsGoesAtOnce) {
  fx.editor().requestQuit();
  EXPECT_TRUE(fx.editor().quitRequested());
}

TEST_F(Unsaved, QuitWithEditsAsksAndCancelStays) {
  app::Editor& editor = fx.editor();
  makeDirty(editor);
  fx.key(app::keys::letter('Q'), /*ctrl=*/true);
  EXPECT_FALSE(editor.quitRequested());
  EXPECT_EQ(editor.pendingLeave().kind, PendingLeave::Kind::Quit);
  fx.host().frame();
  const ImVec2 cancel = editor.modals().cancel_button;
  ASSERT_GE(cancel.x, 0) << "the question is on screen";
  EXPECT_GE(editor.modals().save_button.x, 0);
  EXPECT_GE(editor.modals().discard_edits_button.x, 0);
  fx.click(cancel);
  EXPECT_EQ(editor.pendingLeave().kind, PendingLeave::Kind::None);
  EXPECT_FALSE(editor.quitRequested());
  EXPECT_TRUE(editor.dirty());
}

TEST_F(Unsaved, DiscardQuits) {
  app::Editor& editor = fx.editor();
  makeDirty(editor);
  editor.requestQuit();
  editor.answerUnsaved(UnsavedAnswer::Discard);
  EXPECT_TRUE(editor.quitRequested());
}

TEST_F(Unsaved, SaveSavesFirstThenQuits) {
  app::Editor& editor = fx.editor();
  const std::string project = freshDirectory("unsaved_save") + "/shot.tutrace";
  ASSERT_TRUE(editor.saveProject(project));
  const auto saved = fs::last_write_time(project);
  makeDirty(editor);
  editor.requestQuit();
  EXPECT_FALSE(editor.quitRequested());
  editor.answerUnsaved(UnsavedAnswer::Save);
  EXPECT_FALSE(editor.dirty());
  EXPECT_TRUE(editor.quitRequested());
  EXPECT_GE(fs::last_write_time(project), saved);
}

// Never saved: Save asks where; closing that dialog without saving stays.
TEST_F(Unsaved, SaveOnANeverSavedProjectAsksWhereThenGoesOn) {
  app::Editor& editor = fx.editor();
  makeDirty(editor);
  editor.requestQuit();
  editor.answerUnsaved(UnsavedAnswer::Save);
  EXPECT_FALSE(editor.quitRequested());
  EXPECT_TRUE(editor.browser().isOpen());
  EXPECT_EQ(editor.browser().file_name, "sample.tutrace") << "the sequence's name is proposed";
  const std::string where = freshDirectory("unsaved_where") + "/sample.tutrace";
  ASSERT_TRUE(editor.saveProject(where));
  EXPECT_TRUE(editor.quitRequested());
}

TEST_F(Unsaved, OpeningAnotherSequenceAsksAndDiscardOpensIt) {
  app::Editor& editor = fx.editor();
  makeDirty(editor);
  const std::string other = sourcePath("assets/sample/");
  editor.requestOpen(other);
  EXPECT_EQ(editor.pendingLeave().kind, PendingLeave::Kind::Open);
  EXPECT_TRUE(editor.dirty()) << "nothing opened yet";
  editor.answerUnsaved(UnsavedAnswer::Discard);
  EXPECT_EQ(editor.pendingLeave().kind, PendingLeave::Kind::None);
  EXPECT_FALSE(editor.dirty()) << "the sequence is opened afresh";
  EXPECT_FALSE(editor.undoStack().canUndo());
}

TEST(Shortcuts, NoTwoBindingsShareAKeyAndEveryIdIsUnique) {
  std::set<std::tuple<int, int, bool>> bindings;
  std::set<std::string> ids;
  for (const app::Shortcut& s : app::shortcutTable()) {
    SCOPED_TRACE(s.id);
    EXPECT_TRUE(bindings.emplace(s.key, s.modifiers, s.on_release).second) << app::shortcutKeys(s) << " twice";
    EXPECT_TRUE(ids.insert(s.id).second);
    EXPECT_NE(std::string(s.what), "");
    ASSERT_NE(s.run, nullptr);
    // A plain letter is an edit or a view command an artist expects there, never a layer toggle.
    if (s.modifiers == 0 && s.key >= 'A' && s.key <= 'Z') {
      EXPECT_TRUE(std::string(s.group) != "View" || s.key == 'F') << app::shortcutKeys(s);
    }
  }
  EXPECT_EQ(app::shortcutKeys("quit"), "Ctrl+Q");
  EXPECT_EQ(app::shortcutKeys("qc"), "Alt+Q");
  EXPECT_EQ(app::shortcutKeys("delete_points"), "Delete");
  EXPECT_EQ(app::shortcutKeys("no such command"), "");
}

TEST(Shortcuts, HelpListsEveryBinding) {
  EditorFixture fx;
  fx.key(app::keys::kF1);
  fx.host().frame();
  std::set<std::string> listed(fx.editor().modals().listed_shortcuts.begin(),
                               fx.editor().modals().listed_shortcuts.end());
  EXPECT_EQ(listed.size(), fx.editor().modals().listed_shortcuts.size()) << "each once";
  for (const app::Shortcut& s : app::shortcutTable()) EXPECT_TRUE(listed.count(s.id)) << s.id << " not in Help";
}

TEST_F(Unsaved, DialogsProposeTheSequenceName) {
  app::Editor& editor = fx.editor();
  EXPECT_EQ(editor.defaultFileName(".tutrace"), "sample.tutrace");
  editor.askWhereToExport(0);
  EXPECT_TRUE(editor.browser().isOpen());
  EXPECT_EQ(fs::path(editor.browser().file_name).stem(), "sample");
  EXPECT_NE(fs::path(editor.browser().file_name).extension(), "");
}

TEST(DefaultFileName, IsShotBeforeASequenceIsOpen) {
  EditorFixture empty;
  EXPECT_EQ(empty.editor().defaultFileName(".json"), "shot.json");
}

TEST_F(Unsaved, SidePanelFoldsAwayAndTheViewerTakesItsRoom) {
  app::Editor& editor = fx.editor();
  fx.host().frame();
  const float with_panel = editor.viewport().canvas_max.x - editor.viewport().canvas_min.x;
  fx.key(app::keys::letter('P'), false, false, /*alt=*/true);
  fx.host().frame();
  EXPECT_FALSE(editor.sidePanelShown());
  EXPECT_GT(editor.viewport().canvas_max.x - editor.viewport().canvas_min.x, with_panel + 200);
}

// On a high-DPI screen (content scale 2) fonts and the fixed sizes double: the side
// panel is twice as wide, and text twice as tall.
TEST(HighDpi, ContentScaleGrowsFontsAndPanels) {
  app::EditorConfig config;
  config.screenshot_mode = true;  // no recent-file or autosave I/O
  config.ui_scale = 2.0f;
  EditorFixture fx(2560, 1600, config);
  ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
  fx.host().frame();
  const app::ViewportView& viewport = fx.editor().viewport();
  EXPECT_NEAR(2560.0f - (viewport.canvas_max.x - viewport.canvas_min.x), 2 * 340.0f, 1.0f);
  EXPECT_NEAR(ImGui::GetFontSize(), 28.0f, 0.5f);
  EXPECT_NEAR(ImGui::GetStyle().FramePadding.x, 14.0f, 0.5f);
}

// The window moved to a screen of content scale 2 and back (GLFW's content scale
// callback calls Editor::setUiScale): style, fonts and panels follow between frames,
// the window at 2 stays readable, and at 1 again it is the 1024x640 golden.
TEST(HighDpi, AContentScaleChangeRescalesStyleAndFontsLive) {
  EditorFixture fx(1024, 640);
  ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
  fx.editor().setFrame(10);
  fx.host().settle(3);
  EXPECT_NEAR(ImGui::GetFontSize(), 14.0f, 0.01f);
  fx.editor().setUiScale(2.0f);
  fx.host().settle(3);
  EXPECT_EQ(fx.editor().uiScale(), 2.0f);
  EXPECT_NEAR(ImGui::GetFontSize(), 28.0f, 0.01f);
  EXPECT_NEAR(app::theme::monoFont()->FontSize, 26.0f, 0.01f);
  EXPECT_NEAR(ImGui::GetStyle().FramePadding.x, 14.0f, 0.01f);
  EXPECT_NEAR(ImGui::GetStyle().ScrollbarSize, 22.0f, 0.01f);
  EXPECT_NEAR(ImGui::GetStyle().WindowMinSize.x, 64.0f, 0.01f) << "scaled once, from the default style";
  EXPECT_NE(ImGui::GetIO().Fonts->TexID, nullptr) << "the font texture was made anew";
  expectGolden(fx.capture(), "window_1024x640_scale_2");
  fx.editor().setUiScale(1.0f);
  fx.host().settle(3);
  EXPECT_NEAR(ImGui::GetFontSize(), 14.0f, 0.01f);
  EXPECT_NEAR(ImGui::GetStyle().FramePadding.x, 7.0f, 0.01f);
  expectGolden(fx.capture(), "window_1024x640");
}

TEST(HighDpi, Window1024x640AtContentScale2MatchesGolden) {
  EditorFixture fx(1024, 640);
  ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
  fx.editor().setFrame(10);
  fx.editor().setUiScale(2.0f);
  fx.host().settle(3);
  expectGolden(fx.capture(), "window_1024x640_scale_2");
}

}  // namespace
}  // namespace tutrace::test

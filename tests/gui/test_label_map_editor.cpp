// The editor on a label map: a palette PNG sequence of two objects opens as one shape per
// object, named by its id and coloured by its palette entry, the matte drawn being every
// object's pixels; as the command line reads it (matte_loading.h).
#include <gtest/gtest.h>

#include "../core/label_test_support.h"
#include "../core/mask_test_support.h"
#include "editor/document_files.h"
#include "gui_test_support.h"
#include "tutrace/project_file.h"

namespace tutrace::test {
namespace {

constexpr int kW = 160, kH = 120, kFrames = 8;

// Object 1 (red) moves right, object 2 (green) stays; they never touch.
void writeTwoObjectLabelMaps(const testing::TempDir& dir) {
  for (int f = 0; f < kFrames; ++f) {
    testing::IdFrame frame(kW, kH);
    frame.fillRect(10 + 2 * f, 20, 50 + 2 * f, 70, 1);
    frame.fillRect(100, 40, 140, 100, 2);
    char name[32];
    std::snprintf(name, sizeof name, "ids.%04d.png", f);
    testing::writeIdFrame(dir, name, frame);
  }
}

TEST(LabelMapEditor, EveryObjectOfALabelMapIsAShapeInItsPaletteColour) {
  testing::TempDir in;
  writeTwoObjectLabelMaps(in);
  EditorFixture fx;
  Project project = app::projectForSequence(in.str());
  project.params.shapes.mode = ShapesMode::All;
  const std::string project_path = artifactPath("label_map_editor.tutrace");
  saveProject(project_path, project);
  ASSERT_TRUE(fx.editor().openProject(project_path));
  fx.host().settle();
  ASSERT_TRUE(fx.editor().snapshot()) << (fx.editor().lastError() ? *fx.editor().lastError() : "no result");
  const ShapeSet& set = fx.editor().editedSet();
  ASSERT_EQ(set.shapes.size(), 2u);
  EXPECT_EQ(set.shapes[0].name, "object 1");
  EXPECT_EQ(set.shapes[0].label, 1);
  EXPECT_EQ(set.shapes[1].name, "object 2");
  EXPECT_EQ(set.shapes[1].label, 2);
  ASSERT_TRUE(set.shapes[0].colour.has_value());
  EXPECT_EQ(*set.shapes[0].colour, (Rgb{255, 0, 0}));
  ASSERT_TRUE(set.shapes[1].colour.has_value());
  EXPECT_EQ(*set.shapes[1].colour, (Rgb{0, 255, 0}));
  // The matte on screen holds both objects: 40 x 50 and 40 x 60 px.
  const MaskSequence& masks = *fx.editor().snapshot()->masks;
  ASSERT_EQ(masks.frameCount(), kFrames);
  EXPECT_EQ(masks.raw[3].countSet(), 40u * 50 + 40u * 60);
}

}  // namespace
}  // namespace tutrace::test

// Blender export run by the real program: the exported importer script is executed
// headless (blender -b --factory-startup --python), renders every frame through the
// compositor's Mask node, and each PNG is compared with the core rasterizer. The
// saved .blend is reopened to check the keys stayed LINEAR. Blender is required: a
// machine without it fails here (scripts/deps.sh installs Debian's blender).
// See docs/formats.md section 3.
#include <stb_image.h>

#include <filesystem>
#include <sstream>

#include "export/export_transform.h"

#include "export_test_support.h"
#include "tutrace/atomic_file.h"
#include "tutrace/export.h"

namespace tutrace {
namespace {

using testing::TempDir;
using testing::shellQuote;

void blenderRoundTrip(const std::string& script, const AnimatedShape& shape, long long first_number,
                      const TempDir& out) {
  ASSERT_TRUE(testing::haveProgram("blender")) << "blender is missing: run scripts/deps.sh";
  const std::string render_dir = out.file("blender_render"), blend = out.file("shape.blend");
  const testing::CommandResult run = testing::runCommand(
      "blender -b --factory-startup --python-exit-code 9 --python " + shellQuote(script) + " -- --render " +
      shellQuote(render_dir) + " --blend " + shellQuote(blend));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_NE(run.output.find("Tutrace: mask"), std::string::npos) << run.output;

  long long worst = 0, worst_bound = 0;
  std::vector<long long> fill_failures;
  for (int frame = shape.first_frame; frame <= shape.last_frame; ++frame) {
    char name[64];
    std::snprintf(name, sizeof name, "frame.%04lld.png", first_number + frame);
    int width = 0, height = 0, channels = 0;
    unsigned char* pixels = stbi_load((render_dir + "/" + name).c_str(), &width, &height, &channels, 1);
    ASSERT_NE(pixels, nullptr) << name << "\n" << run.output;
    ASSERT_EQ(width, shape.width);
    ASSERT_EQ(height, shape.height);
    const BitMask picture = testing::thresholdPicture(
        width, height, [&](int x, int y) { return static_cast<int>(pixels[static_cast<std::size_t>(y) * width + x]); });
    stbi_image_free(pixels);
    const testing::FrameDisagreement d = testing::compareWithRasterizer(picture, shape.evaluate(frame));
    // Blender's scanline filler can return no triangles for part of a near-degenerate
    // polygon, and then only the anti-aliased outline is drawn (seen once on an
    // in-between frame of blackswan before vertex re-placement; none since). Such
    // frames are counted and reported, never hidden, and none is allowed.
    const bool fill_failed = d.pixels > 10 * d.bound;
    if (fill_failed) {
      fill_failures.push_back(first_number + frame);
      const bool is_key = std::any_of(shape.keyframes.begin(), shape.keyframes.end(),
                                      [&](const Keyframe& k) { return k.frame == frame; });
      EXPECT_FALSE(is_key) << "Blender did not fill key " << name;
    } else {
      EXPECT_LE(d.pixels, d.bound) << name;
      if (d.pixels >= worst) worst = d.pixels, worst_bound = d.bound;
    }
  }
  std::string failed_frames;
  for (long long f : fill_failures) failed_frames += " " + std::to_string(f);
  std::printf("blender round trip %s: %d frames, N = %d, worst frame %lld px off the rasterizer (bound %lld); "
              "frames Blender did not fill:%s\n",
              script.c_str(), shape.last_frame - shape.first_frame + 1, shape.vertexCount(), worst, worst_bound,
              fill_failures.empty() ? " none" : failed_frames.c_str());
  EXPECT_TRUE(fill_failures.empty()) << "frames Blender did not fill:" << failed_frames;

  // The saved scene, reopened: 2 F-curves per point (co x, y), K LINEAR keys each, at the file numbers.
  const std::string check =
      "import bpy, sys\n"
      "mask = bpy.data.masks['Tutrace']\n"
      "curves = mask.animation_data.action.fcurves\n"
      "kinds = set(k.interpolation for c in curves for k in c.keyframe_points)\n"
      "frames = sorted(set(int(k.co[0]) for c in curves for k in c.keyframe_points))\n"
      "print('CHECK', len(curves), len(curves[0].keyframe_points), sorted(kinds), frames[0], frames[-1],\n"
      "      set(c.extrapolation for c in curves), bpy.context.scene.frame_start, bpy.context.scene.frame_end)\n";
  writeFileAtomically(out.file("check_blend.py"), check);
  const testing::CommandResult reopened = testing::runCommand("blender -b " + shellQuote(blend) +
                                                              " --python-exit-code 9 --python " +
                                                              shellQuote(out.file("check_blend.py")));
  ASSERT_EQ(reopened.exit_code, 0) << reopened.output;
  // Blender has no spline transform: the track is baked into the point keys.
  const AnimatedShape baked = export_transform::bakeTransform(shape);
  const std::string expected =
      "CHECK " + std::to_string(2 * baked.vertexCount()) + " " + std::to_string(baked.keyframeCount()) +
      " ['LINEAR'] " + std::to_string(first_number + baked.keyframes.front().frame) + " " +
      std::to_string(first_number + baked.keyframes.back().frame) + " {'CONSTANT'} " +
      std::to_string(first_number + shape.first_frame) + " " + std::to_string(first_number + shape.last_frame);
  EXPECT_NE(reopened.output.find(expected), std::string::npos) << expected << "\n" << reopened.output;
}

// The moving shot built by Blender, its transform baked into the point keys, and
// evaluated by Blender on every frame: each spline point's animated co, back in pixels.
void transformRoundTrip(TransformKind kind) {
  ASSERT_TRUE(testing::haveProgram("blender")) << "blender is missing: run scripts/deps.sh";
  TempDir out;
  const AnimatedShape shape = testing::movingShot(kind);
  const std::string script = exportBlenderScript(shape, defaultExportSettings(shape));
  writeFileAtomically(out.file("moving_blender.py"), script);
  writeFileAtomically(out.file("evaluate.py"), R"PY(import bpy
scene = bpy.context.scene
spline = bpy.data.masks["Tutrace"].layers[0].splines[0]
W, H = scene.render.resolution_x, scene.render.resolution_y
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    values = []
    for point in spline.points:
        u, v = point.co
        if W > H:
            v = (v - 0.5) * W / H + 0.5
        elif H > W:
            u = (u - 0.5) * H / W + 0.5
        values += [u * W, (1.0 - v) * H]
    print("TUTRACE_FRAME", " ".join(repr(x) for x in values))
)PY");
  const testing::CommandResult run = testing::runCommand(
      "blender -b --factory-startup --python-exit-code 9 --python " + shellQuote(out.file("moving_blender.py")) +
      " --python " + shellQuote(out.file("evaluate.py")));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const bool reversed = script.find("(order reversed)") != std::string::npos;
  std::vector<Polygon> frames;
  std::stringstream lines(run.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("TUTRACE_FRAME ", 0) != 0) continue;
    std::stringstream numbers(line.substr(14));
    Polygon points;
    for (double x = 0, y = 0; numbers >> x >> y;) points.push_back({x, y});
    if (reversed) std::reverse(points.begin(), points.end());
    frames.push_back(points);
  }
  const int keys = export_transform::bakeTransform(shape).keyframeCount();
  EXPECT_LT(keys, shape.last_frame - shape.first_frame + 1);
  EXPECT_NE(script.find("keyed at " + std::to_string(keys) + " frames"), std::string::npos);
  // The bake's bound, and Blender's float32 mask coordinates (a few 1e-5 px here).
  EXPECT_LE(testing::worstPointDistance(frames, shape, std::string("blender ") + transformKindName(kind)), 0.05 + 1e-3);
}

TEST(ExportBlender, SimilarityTrackIsBakedWithinTheBoundOnEveryFrame) { transformRoundTrip(TransformKind::Similarity); }

TEST(ExportBlender, AffineTrackIsBakedWithinTheBoundOnEveryFrame) { transformRoundTrip(TransformKind::Affine); }

TEST(ExportBlender, SampleRendersLikeTheRasterizerOnEveryFrame) {
  TempDir out;
  const AnimatedShape shape = testing::exportEveryFormat(testing::sampleInput(), out);
  blenderRoundTrip(out.file("shape_blender.py"), shape, 1001, out);
}

TEST(ExportBlender, RealSequenceRendersLikeTheRasterizerOnEveryFrame) {
  TempDir out;
  const AnimatedShape shape = testing::exportEveryFormat(testing::realInput(), out);
  blenderRoundTrip(out.file("shape_blender.py"), shape, 1001, out);
}

// Holds before the first and after the last key, a portrait frame (the other aspect
// branch of the mask mapping) and a shape given clockwise on screen.
TEST(ExportBlender, HoldsAndPortraitFrame) {
  TempDir out;
  AnimatedShape shape = testing::smallShot();
  std::swap(shape.width, shape.height);  // 180 x 320
  for (Keyframe& key : shape.keyframes)
    for (Vec2& p : key.points) p = {p.y, p.x};  // mirrored: now counter-clockwise in Tutrace's sense
  writeFileAtomically(out.file("small_blender.py"), exportBlenderScript(shape, defaultExportSettings(shape)));
  blenderRoundTrip(out.file("small_blender.py"), shape, 1001, out);
}

}  // namespace
}  // namespace tutrace

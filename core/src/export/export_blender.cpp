// Blender: a Python script that builds an animated Mask, one layer per shape of the
// set, each holding one cyclic spline (LINEAR F-curves with constant extrapolation;
// VECTOR handles for a polygon, a Bezier shape's handles keyed with its points), run
// from the Text Editor or
// `blender -b --factory-startup --python shape.py -- [--blend F] [--render DIR]`.
// Reference: Blender 3.4 Python API (bpy.types.Mask, MaskSplinePoint) and
// docs/formats.md section 3.
//
// A hole is a layer of its own blending SUBTRACT, which takes its area from the
// layers below it: the drawing order (export_order.h) puts it straight after its own
// fill. (A hole spline in its fill's layer would cut only that fill, but a spline
// cannot be hidden, and a hole lives shorter than its fill.) A layer is hidden, hide
// and hide_render keyed CONSTANT, on the plate's frames outside its shape's lifetime;
// the plate is the scene's frame range.
//
// Traps handled: new keys are Bezier-eased (set LINEAR); keys go through the Mask ID
// with the full data path (a point cannot key itself); the mask's anti-aliased edge
// follows the winding, and only counter-clockwise on screen lands on the edges, so
// the C++ side reverses a shape's vertex order once when its first key is clockwise;
// `render(animation=True)` draws frame f - 1 at f, so --render sets each frame and
// renders a still. Blender fills a mask through its scanline filler, which returns
// no triangles (only the anti-aliased outline is drawn) when consecutive points
// coincide (the paper preset's untangled vertices do; the product spreads them in
// tracking): such points are moved 0.05 px apart along the following edge, which
// keeps every key's outline. Mask space: 0..1, origin bottom-left, y up, the shorter
// side squeezed around 0.5 by the aspect ratio. A
// transform track is baked into the point keys (export_transform.h), at the frames
// that keep every point within 0.05 px.
#include <algorithm>
#include <utility>
#include <vector>

#include "export/export_order.h"
#include "export/export_text.h"
#include "export/export_transform.h"
#include "tutrace/export.h"

namespace tutrace {

namespace {

// Runs of coincident consecutive points spread along the edge that follows them,
// 0.05 px apart (at most half that edge): each key keeps its exact outline, the
// in-betweens move by at most 0.05 px per repeated point.
Polygon separateCoincidentPoints(Polygon points) {
  constexpr double kStepPx = 0.05;
  const std::size_t n = points.size();
  std::size_t start = 0;  // a point that differs from its predecessor, so no run wraps
  while (start < n && points[start] == points[(start + n - 1) % n]) ++start;
  if (start == n) return points;  // all points equal: nothing to separate along
  const Polygon original = points;
  for (std::size_t k = 0; k < n;) {
    const std::size_t i = (start + k) % n;
    std::size_t run = 1;
    while (run < n && original[(i + run) % n] == original[i]) ++run;
    const Vec2 from = original[i], to = original[(i + run) % n];
    const double length = distance(from, to);
    for (std::size_t r = 1; r < run; ++r)
      points[(i + r) % n] = lerp(from, to, std::min(kStepPx * r / length, 0.5 * r / run));
    k += run;
  }
  return points;
}

constexpr const char* kScript = R"PY(

def to_mask(x, y):
    u, v = x / WIDTH, 1.0 - y / HEIGHT
    if WIDTH > HEIGHT:
        v = (v - 0.5) * HEIGHT / WIDTH + 0.5
    elif HEIGHT > WIDTH:
        u = (u - 0.5) * WIDTH / HEIGHT + 0.5
    return (u, v)


def key_points(mask, spline, path, shape):
    handles = shape["handles"]
    for index, point in enumerate(spline.points):
        # VECTOR on both sides: straight edges (a polygon).
        point.handle_left_type, point.handle_right_type = handles[index] if handles else ("VECTOR", "VECTOR")
    for frame, points in shape["keys"]:
        for index, point in enumerate(spline.points):
            x, y = points[index][:2]
            point.co = to_mask(x, y)
            mask.keyframe_insert(path % index + "co", frame=frame)
            if not handles:
                continue
            # Handles are absolute positions on F-curves of their own, keyed with the point so
            # they interpolate linearly as Tutrace's anchor + tangent. A VECTOR handle is
            # Blender's (a third of the way to the neighbour: the segment is straight),
            # recomputed on every frame, so it is not keyed.
            left_x, left_y, right_x, right_y = points[index][2:]
            point.handle_left, point.handle_right = to_mask(left_x, left_y), to_mask(right_x, right_y)
            for side, kind in zip(("handle_left", "handle_right"), handles[index]):
                if kind != "VECTOR":
                    mask.keyframe_insert(path % index + side, frame=frame)


def key_lifetime(mask, layer, shape):
    """The layer hidden, in the viewport and the render, on the plate's frames outside the shape's life."""
    changes = [(FIRST_FRAME, shape["first"] > FIRST_FRAME)]  # the first key holds back to the plate's start
    if shape["first"] > FIRST_FRAME:
        changes.append((shape["first"], False))
    if shape["last"] < LAST_FRAME:
        changes.append((shape["last"] + 1, True))
    if len(changes) == 1:
        return  # alive on the whole plate
    path = 'layers["%s"].' % bpy.utils.escape_identifier(layer.name)
    for frame, hidden in changes:
        layer.hide = layer.hide_render = hidden
        for name in ("hide", "hide_render"):
            mask.keyframe_insert(path + name, frame=frame)


def add_layer(mask, shape):
    layer = mask.layers.new(name=shape["name"])  # Blender makes the name unique
    if shape["role"] == "hole":
        layer.blend = "SUBTRACT"  # from the layers below: its fill's, drawn just before it
    spline = layer.splines.new()  # holds one point already
    spline.use_cyclic = shape["closed"]
    spline.use_fill = True
    spline.points.add(len(shape["keys"][0][1]) - 1)
    key_points(mask, spline, 'layers["%s"].splines[0].points[%%d].' % bpy.utils.escape_identifier(layer.name), shape)
    key_lifetime(mask, layer, shape)


def build(scene):
    render = scene.render
    render.resolution_x, render.resolution_y, render.resolution_percentage = WIDTH, HEIGHT, 100
    render.pixel_aspect_x, render.pixel_aspect_y = max(PIXEL_ASPECT, 1.0), max(1.0 / PIXEL_ASPECT, 1.0)
    render.fps, render.fps_base = FPS, FPS_BASE
    scene.frame_start, scene.frame_end = FIRST_FRAME, LAST_FRAME
    mask = bpy.data.masks.new("Tutrace")
    for shape in SHAPES:
        add_layer(mask, shape)
    for curve in mask.animation_data.action.fcurves if mask.animation_data else []:
        curve.extrapolation = "CONSTANT"  # hold before the first key and after the last
        visibility = curve.data_path.endswith((".hide", ".hide_render"))
        for key in curve.keyframe_points:
            key.interpolation = "CONSTANT" if visibility else "LINEAR"
    return mask


def render_frames(scene, mask, folder):
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.use_nodes = True
    tree = scene.node_tree
    for node in list(tree.nodes):
        tree.nodes.remove(node)
    mask_node = tree.nodes.new("CompositorNodeMask")
    mask_node.mask, mask_node.use_feather, mask_node.size_source = mask, False, "SCENE"
    mask_node.use_motion_blur = False
    composite = tree.nodes.new("CompositorNodeComposite")
    tree.links.new(mask_node.outputs[0], composite.inputs[0])
    scene.view_settings.view_transform = "Raw"  # the default maps 1.0 to about 0.8
    settings = scene.render.image_settings
    settings.file_format, settings.color_mode, settings.color_depth = "PNG", "BW", "8"
    for frame in range(FIRST_FRAME, LAST_FRAME + 1):
        scene.frame_set(frame)
        scene.render.filepath = os.path.join(folder, "frame.%04d.png" % frame)
        bpy.ops.render.render(write_still=True)


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    scene = bpy.context.scene
    mask = build(scene)
    print("Tutrace: mask %s built, %d shapes, %d points keyed at %d frames in all" %
          (mask.name, len(SHAPES), sum(len(s["keys"][0][1]) for s in SHAPES), sum(len(s["keys"]) for s in SHAPES)))
    if "--render" in args:
        render_frames(scene, mask, os.path.abspath(args[args.index("--render") + 1]))
    if "--blend" in args:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args[args.index("--blend") + 1]))


main()
)PY";

// The keys as the spline holds them: counter-clockwise on screen (reversed when the
// first key is clockwise; reversed, an anchor's in and out trade places) and
// coincident anchors separated (a Bezier anchor keeps its tangents).
AnimatedShape splineKeys(AnimatedShape shape, bool reverse) {
  for (Keyframe& key : shape.keyframes) {
    if (reverse) {
      std::reverse(key.points.begin(), key.points.end());
      std::reverse(key.in.begin(), key.in.end());
      std::reverse(key.out.begin(), key.out.end());
      std::swap(key.in, key.out);
    }
    key.points = separateCoincidentPoints(std::move(key.points));
  }
  if (reverse) std::reverse(shape.corner.begin(), shape.corner.end());
  return shape;
}

// Whether anchor i can be ALIGNED in Blender without moving its curve. Blender
// re-aligns on every evaluation: it turns the left handle opposite the right one,
// keeping its length (the right one instead when the point is selected), and gives a
// zero-length handle length 1. Safe when both tangents are non-zero and the turn
// moves neither by more than the transform tolerance on any frame of the keys.
bool staysAligned(const std::vector<CurveFrame>& frames, std::size_t i) {
  for (const CurveFrame& curve : frames) {
    const double in = norm(curve.in[i]), out = norm(curve.out[i]);
    if (in == 0.0 || out == 0.0) return false;
    const double turn = std::max(in, out) * norm(curve.in[i] * (1.0 / in) + curve.out[i] * (1.0 / out));
    if (turn > export_transform::kTolerancePx) return false;
  }
  return true;
}

// Each anchor's (left, right) handle types: VECTOR on a side whose segment is straight
// on every key (Blender's vector handles draw it straight), ALIGNED for a smooth
// anchor that stays aligned, FREE otherwise (corners, keyed as they are).
std::vector<std::pair<const char*, const char*>> handleTypes(const AnimatedShape& shape) {
  const std::size_t n = static_cast<std::size_t>(shape.vertexCount());
  if (n == 0) return {};
  std::vector<CurveFrame> frames;
  for (int f = shape.keyframes.front().frame; f <= shape.keyframes.back().frame; ++f)
    frames.push_back(shape.evaluateCurve(f));
  const auto straight = [&](std::size_t from) {  // the segment from anchor `from` to the next
    if (!shape.closed && from + 1 >= n) return false;
    return std::all_of(shape.keyframes.begin(), shape.keyframes.end(), [&](const Keyframe& key) {
      return key.out[from] == Vec2{} && key.in[(from + 1) % n] == Vec2{};
    });
  };
  std::vector<std::pair<const char*, const char*>> types;
  for (std::size_t i = 0; i < n; ++i) {
    const bool smooth = i < shape.corner.size() && !shape.corner[i];
    if (smooth && staysAligned(frames, i)) {
      types.push_back({"ALIGNED", "ALIGNED"});
      continue;
    }
    const bool straight_left = (shape.closed || i > 0) && straight((i + n - 1) % n);
    types.push_back({straight_left ? "VECTOR" : "FREE", straight(i) ? "VECTOR" : "FREE"});
  }
  return types;
}

// One entry of SHAPES: a mask spline has no transform of its own, so a track goes
// into the point keys.
std::string shapeEntry(const AnimatedShape& original, export_order::FrameSpan life, const ExportSettings& settings) {
  if (!original.transform.isIdentity())
    return shapeEntry(export_transform::bakeTransform(original), life, settings);
  using export_text::number;
  const AnimatedShape& shape = original;
  const bool bezier = shape.isBezier();
  const Keyframe& first_key = shape.keyframes.front();
  const bool clockwise_on_screen =
      signedArea(bezier ? flattenBezier(first_key.points, first_key.in, first_key.out) : first_key.points) > 0.0;
  const AnimatedShape spline = splineKeys(shape, clockwise_on_screen);
  std::string s = "    # " + std::to_string(shape.vertexCount()) + " points keyed at " +
                  std::to_string(shape.keyframeCount()) + " frames" + (clockwise_on_screen ? " (order reversed)" : "") +
                  "\n    {\"name\": " + export_text::pythonString(shape.name) + ", \"role\": \"" +
                  shapeRoleName(shape.role) + "\", \"first\": " + std::to_string(settings.targetFrame(life.first)) +
                  ", \"last\": " + std::to_string(settings.targetFrame(life.last)) +
                  ", \"closed\": " + (shape.closed ? "True" : "False") + ",\n     \"handles\": ";
  if (bezier) {
    const auto types = handleTypes(spline);
    s += "[";
    for (std::size_t i = 0; i < types.size(); ++i)
      s += std::string(i ? ", " : "") + "(\"" + types[i].first + "\", \"" + types[i].second + "\")";
    s += "],\n";
  } else {
    s += "None,\n";
  }
  s += "     \"keys\": [\n";
  const auto text = [&](Vec2 p) { return number(p.x) + ", " + number(p.y); };
  for (const Keyframe& key : spline.keyframes) {
    s += "        (" + std::to_string(settings.targetFrame(key.frame)) + ", [";
    for (std::size_t i = 0; i < key.points.size(); ++i) {
      const Vec2& p = key.points[i];
      const std::string handles = bezier ? ", " + text(p + key.in[i]) + ", " + text(p + key.out[i]) : "";
      s += (i ? ", (" : "(") + text(p) + handles + ")";
    }
    s += "]),\n";
  }
  return s + "    ]},\n";
}

}  // namespace

std::string exportBlenderScript(const ShapeSet& set, const ExportSettings& settings) {
  using export_text::number;
  // Blender keeps an integer rate and a divisor: 24000/1001 is fps 24, base 1.001.
  const long long blender_fps = std::max(1LL, static_cast<long long>(settings.fps.value() + 0.5));
  const double fps_base = static_cast<double>(blender_fps) / settings.fps.value();
  const std::vector<std::size_t> order = export_order::drawingOrder(set);
  std::string s =
      "# Tutrace -> Blender: builds an animated Mask, one layer per shape (" + std::to_string(order.size()) +
      " shapes), each one cyclic spline keyed linear in between;\n"
      "# a hole's layer subtracts, and a layer is hidden outside its shape's lifetime.\n"
      "# Text Editor: Open this file, Run Script (the mask appears in the Mask editor); headless:\n"
      "#   blender -b --factory-startup --python this.py -- [--blend out.blend] [--render FOLDER]\n"
      "# Reference: Blender 3.4 Python API, bpy.types.Mask. Generated by tutrace; the data is below.\n"
      "import os\nimport sys\n\nimport bpy\n\n";
  s += "WIDTH = " + std::to_string(set.width) + "\nHEIGHT = " + std::to_string(set.height) +
       "\nPIXEL_ASPECT = " + number(set.pixel_aspect) + "\nFPS = " + std::to_string(blender_fps) +
       "\nFPS_BASE = " + number(fps_base) + "  # " + std::to_string(settings.fps.numerator) + "/" +
       std::to_string(settings.fps.denominator) + " fps" +
       "\n# The plate, the scene's frame range.\nFIRST_FRAME = " + std::to_string(settings.targetFrame(set.first_frame)) +
       "\nLAST_FRAME = " + std::to_string(settings.targetFrame(set.last_frame)) +
       "\n# Every shape, bottom layer first: its name, role (a hole subtracts), lifetime (first..last), whether\n"
       "# closed, a Bezier's (left, right) handle types per point (VECTOR a straight segment, ALIGNED smooth, else\n"
       "# FREE) and its keys (frame, [(x, y[, left_x, left_y, right_x, right_y]), ...]): points and a Bezier's\n"
       "# handles in Tutrace pixels, origin top-left, y down, counter-clockwise on screen; coincident\n"
       "# consecutive points spread 0.05 px along the next edge (Blender cannot fill them).\nSHAPES = [\n";
  for (const std::size_t index : order) s += shapeEntry(set.shapes[index], export_order::lifeOnPlate(set, index), settings);
  return s + "]\n" + kScript;
}

std::string exportBlenderScript(const AnimatedShape& shape, const ExportSettings& settings) {
  return exportBlenderScript(singleShapeSet(shape), settings);
}

}  // namespace tutrace

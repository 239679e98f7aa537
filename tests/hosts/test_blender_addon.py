"""The Blender add-on in Blender 3.4, headless: the zip the build writes installed and
enabled, its operator run synchronously on the bundled sample, and the mask checked
against the shape the command line traces with the same options: layers, points,
keys, and one frame rendered through the compositor against the traced polygon.
Run by ctest as `blender -b --factory-startup --python-exit-code 9 --python THIS`, with
TUTRACE_ADDON_ZIP, TUTRACE_CLI and TUTRACE_SAMPLE set (BLENDER_USER_SCRIPTS in the build
tree, so the install stays out of the home folder)."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import bpy

ZIP, CLI, SAMPLE = os.environ["TUTRACE_ADDON_ZIP"], os.environ["TUTRACE_CLI"], os.environ["TUTRACE_SAMPLE"]


def check(condition, what):
    if not condition:
        print("FAILED: " + what)
        sys.exit(1)
    print("ok: " + what)


def trace():
    """The operator's result, or the error it reported (a script sees it raised)."""
    try:
        return bpy.ops.tutrace.trace_mask()
    except RuntimeError as e:
        return str(e)


def traced_shapes(folder, options):
    path = os.path.join(folder, "shape.json")
    subprocess.run([CLI, "run", SAMPLE, "-q", "-o", path] + options, check=True)
    with open(path) as f:
        return json.load(f)


def inside(polygon, x, y):
    """Even-odd rule at (x, y)."""
    result = False
    for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            result = not result
    return result


def rendered_coverage(scene, mask, frame, folder):
    """The mask as the compositor renders it at `frame`, saved and read back: rows of
    booleans, top first."""
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.view_settings.view_transform = "Raw"  # 1.0 stays 1.0
    scene.use_nodes = True
    nodes, links = scene.node_tree.nodes, scene.node_tree.links
    nodes.clear()
    source = nodes.new("CompositorNodeMask")
    source.mask, source.use_feather, source.size_source = mask, False, "SCENE"
    links.new(source.outputs["Mask"], nodes.new("CompositorNodeComposite").inputs["Image"])
    scene.frame_set(frame)
    bpy.ops.render.render()
    path = os.path.join(folder, "render.png")
    bpy.data.images["Render Result"].save_render(path, scene=scene)
    picture = bpy.data.images.load(path)
    width, height = picture.size
    red = list(picture.pixels)[::picture.channels]
    return [[red[y * width + x] > 0.5 for x in range(width)] for y in reversed(range(height))]


folder = tempfile.mkdtemp(prefix="tutrace_blender_test_")
try:
    check(os.path.isfile(ZIP), "the build wrote " + os.path.basename(ZIP))
    bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
    bpy.ops.preferences.addon_enable(module="tutrace_blender")
    check(hasattr(bpy.ops.tutrace, "trace_mask"), "bpy.ops.tutrace.trace_mask is registered")
    panel = bpy.types.TUTRACE_PT_trace
    check((panel.bl_space_type, panel.bl_region_type, panel.bl_label) == ("CLIP_EDITOR", "UI", "Tutrace"),
          "the Tutrace panel sits in the Movie Clip editor's sidebar")
    bpy.context.preferences.addons["tutrace_blender"].preferences.cli_path = CLI

    # No matte chosen: refused, nothing made.
    refused = trace()
    check("choose the matte" in refused and len(bpy.data.masks) == 0, "no matte: refused")

    settings = bpy.context.scene.tutrace
    settings.input = SAMPLE
    settings.curve, settings.transform = "polygon", "none"
    settings.use_theta_kf, settings.theta_kf = True, 1.0
    check(trace() == {"FINISHED"}, "the synchronous trace finished")
    shape_set = traced_shapes(folder, ["--curve", "polygon", "--transform", "none", "--theta-kf", "1"])
    [mask] = bpy.data.masks
    check(len(mask.layers) == len(shape_set["shapes"]), "a layer per traced shape (%d)" % len(mask.layers))
    scene = bpy.context.scene
    for layer, shape in zip(reversed(mask.layers), shape_set["shapes"]):
        check(len(layer.splines) == 1 and len(layer.splines[0].points) == shape["vertex_count"],
              "%s: %d points" % (layer.name, shape["vertex_count"]))
    first = shape_set["shapes"][0]
    path = 'layers["%s"].splines[0].points[0].co' % mask.layers[0].name
    curves = [c for c in mask.animation_data.action.fcurves if c.data_path == path]
    frames = sorted(int(k.co[0]) for k in curves[0].keyframe_points)
    expected = [shape_set["source_first_frame"] + k["frame"] for k in first["keyframes"]]
    check(frames == expected, "keys at the traced shape's keyframes %s" % expected)
    check(scene.frame_start == shape_set["source_first_frame"] + shape_set["first_frame"], "the scene spans the plate")

    # One keyframe rendered: Blender's fill against the traced polygon at the pixel centres.
    key = first["keyframes"][len(first["keyframes"]) // 2]
    polygon = [tuple(p) for p in key["points"]]
    rows = rendered_coverage(scene, mask, shape_set["source_first_frame"] + key["frame"], folder)
    width, height = shape_set["width"], shape_set["height"]
    check((len(rows[0]), len(rows)) == (width, height), "rendered at the plate's size")
    traced = sum(inside(polygon, x + 0.5, y + 0.5) for y in range(height) for x in range(width))
    differing = sum(rows[y][x] != inside(polygon, x + 0.5, y + 0.5) for y in range(height) for x in range(width))
    perimeter = sum(((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5
                    for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1]))
    check(traced > 500 and differing <= perimeter,
          "render of frame %d: %d of %d pixels differ (outline %.0f px)" % (key["frame"], differing, traced, perimeter))

    # The panel's defaults (Bezier, transform baked) build a mask of the same layers.
    settings.curve, settings.transform, settings.use_theta_kf = "bezier", "similarity", False
    check(trace() == {"FINISHED"} and len(bpy.data.masks) == 2, "a second mask beside the first")
    bezier = traced_shapes(folder, [])
    check(len(bpy.data.masks[1].layers) == len(bezier["shapes"]) and
          len(bpy.data.masks[1].layers[0].splines[0].points) == bezier["shapes"][-1]["vertex_count"],
          "the Bezier mask holds the traced anchors")

    # A bad matte is reported, nothing built.
    settings.input = os.path.join(folder, "no_such_matte")
    refused = trace()
    check("no_such_matte" in refused and len(bpy.data.masks) == 2, "a bad matte: reported (%s)" % refused.strip())
finally:
    shutil.rmtree(folder, ignore_errors=True)
print("Tutrace add-on: all checks passed")

"""Tutrace for Blender: traces a binary matte sequence into an animated Mask.

The Movie Clip editor's sidebar, in Mask mode, has a Tutrace tab: the matte sequence (a
folder or a printf pattern such as matte.%04d.png), the main parameters and Trace Mask.
The tutrace command line (the add-on's preferences; `tutrace` on PATH by default) runs a
one-shot `tutrace batch` manifest in the background while a modal timer moves Blender's
progress indicator; the mask is then built in the open file by running the command
line's Blender export, and shown in the editor. bpy.ops.tutrace.trace_mask() called
from a script runs the same trace synchronously."""
import json
import os
import re
import shutil
import subprocess
import tempfile
import threading

import bpy

bl_info = {
    "name": "Tutrace",
    "author": "Tutrace",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Movie Clip Editor > Mask mode > Sidebar > Tutrace",
    "description": "Trace a binary matte sequence into an animated mask",
    "category": "Video Tools",
}

PROGRESS_LINE = re.compile(r": (\d+)% (.*) \(all \d+%\)$")

# The parameters the panel offers: (manifest field, label, kind, value when first ticked).
# Unticked, a parameter takes the preset's default, which grows with the frame size.
PARAMETERS = [
    ("d_max", "Longest Edge (d_max)", "FLOAT", 20.0),
    ("l_max", "Edges per Shortcut (l_max)", "INT", 5),
    ("theta_kf", "Key Tolerance (theta_kf)", "FLOAT", 1.5),
    ("curve_tolerance", "Curve Tolerance", "FLOAT", 1.0),
]


class TutracePreferences(bpy.types.AddonPreferences):
    bl_idname = __name__
    cli_path: bpy.props.StringProperty(name="tutrace Command", subtype="FILE_PATH", default="tutrace",
                                       description="The tutrace command line: a path, or a name on PATH")

    def draw(self, context):
        self.layout.prop(self, "cli_path")


def _settings_annotations():
    annotations = {
        "input": bpy.props.StringProperty(name="Matte", subtype="FILE_PATH",
                                          description="Mask sequence: a folder of images or a printf pattern "
                                                      "(matte.%04d.png)"),
        "preset": bpy.props.EnumProperty(name="Preset", default="product", items=[
            ("product", "Product", "Tuned at 480p, lengths scaled with the frame"),
            ("paper", "Paper", "As published")]),
        "shapes": bpy.props.EnumProperty(name="Shapes", default="all", items=[
            ("all", "All", "A layer per part of the matte and per hole"),
            ("largest", "Largest", "One layer: the largest part, its holes filled")]),
        "curve": bpy.props.EnumProperty(name="Curve", default="bezier", items=[
            ("bezier", "Bezier", "The fewest anchors, with handles"),
            ("polygon", "Polygon", "Straight edges between every kept vertex")]),
        "transform": bpy.props.EnumProperty(name="Transform", default="similarity", items=[
            ("similarity", "Similarity", "Translate, rotate and scale fitted, baked into the point keys"),
            ("affine", "Affine", "Any 2x3 affine map, baked into the point keys"),
            ("none", "None", "The points carry all the motion")]),
    }
    for key, label, kind, value in PARAMETERS:
        annotations["use_" + key] = bpy.props.BoolProperty(name=label, description="Set %s (else the preset's)" % key)
        make = bpy.props.FloatProperty if kind == "FLOAT" else bpy.props.IntProperty
        annotations[key] = make(name=label, default=value, min=0 if kind == "FLOAT" else 1)
    return annotations


TutraceSettings = type("TutraceSettings", (bpy.types.PropertyGroup,), {"__annotations__": _settings_annotations()})


def cli_path(context):
    addon = context.preferences.addons.get(__name__)
    return (addon.preferences.cli_path if addon else "") or "tutrace"


class Trace(object):
    """One run of the command line: a manifest and its outputs in a temporary folder."""

    def __init__(self, settings, command):
        self.folder = tempfile.mkdtemp(prefix="tutrace_blender_")
        self.script = os.path.join(self.folder, "mask.py")
        shot = {"name": os.path.basename(settings.input.rstrip("/")) or "matte",
                "input": bpy.path.abspath(settings.input), "output": self.script, "format": "blender",
                "preset": settings.preset, "shapes": settings.shapes, "curve": settings.curve,
                "transform": settings.transform}
        for key, _, _, _ in PARAMETERS:
            if getattr(settings, "use_" + key):
                shot[key] = getattr(settings, key)
        self.manifest = os.path.join(self.folder, "shot.json")
        with open(self.manifest, "w") as out:
            json.dump([shot], out)
        self.arguments = [bpy.path.abspath(command), "batch", self.manifest, "--progress", "lines"]
        self.percent = 0
        self.output = []
        self.process = None

    def read(self, stream):
        for line in stream:
            match = PROGRESS_LINE.search(line.rstrip())
            if match:
                self.percent = int(match.group(1))
            else:
                self.output.append(line.rstrip())

    def start(self):
        self.process = subprocess.Popen(self.arguments, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                        universal_newlines=True)
        self.reader = threading.Thread(target=self.read, args=(self.process.stdout,), daemon=True)
        self.reader.start()

    def error(self):
        failed = [line.split(": failed: ", 1)[1] for line in self.output if ": failed: " in line]
        return failed[0] if failed else "\n".join(self.output) or "exit %s" % self.process.returncode

    def build(self, context):
        """The mask, made in the open file by the command line's Blender export."""
        before = set(bpy.data.masks)
        with open(self.script) as source:
            code = compile(source.read(), self.script, "exec")
        exec(code, {"__name__": "tutrace_mask"})
        made = [m for m in bpy.data.masks if m not in before]
        mask = made[-1] if made else None
        space = getattr(context, "space_data", None)
        if mask is not None and space is not None and space.type == "CLIP_EDITOR":
            space.mask = mask
        return mask

    def clean(self):
        shutil.rmtree(self.folder, ignore_errors=True)


class TUTRACE_OT_trace_mask(bpy.types.Operator):
    """Trace the matte sequence into an animated mask"""
    bl_idname = "tutrace.trace_mask"
    bl_label = "Trace Mask"
    bl_options = {"REGISTER", "UNDO"}

    def start(self, context):
        settings = context.scene.tutrace
        if not settings.input:
            self.report({"ERROR"}, "Tutrace: choose the matte sequence first")
            return None
        trace = Trace(settings, cli_path(context))
        try:
            trace.start()
        except OSError as e:
            trace.clean()
            self.report({"ERROR"}, "Tutrace: cannot run %s: %s" % (trace.arguments[0], e))
            return None
        return trace

    def finish(self, context, trace):
        trace.reader.join()
        try:
            if trace.process.returncode != 0:
                self.report({"ERROR"}, "Tutrace: " + trace.error())
                return {"CANCELLED"}
            mask = trace.build(context)
            self.report({"INFO"}, "Tutrace: mask %s, %d layers" % (mask.name, len(mask.layers)))
            return {"FINISHED"}
        finally:
            trace.clean()

    def execute(self, context):
        """From a script: the whole trace, blocking."""
        trace = self.start(context)
        if trace is None:
            return {"CANCELLED"}
        trace.process.wait()
        return self.finish(context, trace)

    def invoke(self, context, event):
        """From the panel: in the background, the progress shown while it runs."""
        self.trace = self.start(context)
        if self.trace is None:
            return {"CANCELLED"}
        wm = context.window_manager
        wm.progress_begin(0, 100)
        self.timer = wm.event_timer_add(0.2, window=context.window)
        wm.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        wm = context.window_manager
        if event.type == "ESC":
            self.trace.process.terminate()
        if event.type not in {"TIMER", "ESC"}:
            return {"PASS_THROUGH"}
        wm.progress_update(self.trace.percent)
        if self.trace.process.poll() is None:
            return {"RUNNING_MODAL"}
        wm.event_timer_remove(self.timer)
        wm.progress_end()
        return self.finish(context, self.trace)


class TUTRACE_PT_trace(bpy.types.Panel):
    bl_label = "Tutrace"
    bl_space_type = "CLIP_EDITOR"
    bl_region_type = "UI"
    bl_category = "Tutrace"

    @classmethod
    def poll(cls, context):
        return context.space_data is not None and context.space_data.mode == "MASK"

    def draw(self, context):
        settings = context.scene.tutrace
        layout = self.layout
        layout.prop(settings, "input")
        layout.prop(settings, "preset")
        layout.prop(settings, "shapes")
        layout.prop(settings, "curve")
        layout.prop(settings, "transform")
        for key, _, _, _ in PARAMETERS:
            row = layout.row(align=True)
            row.prop(settings, "use_" + key, text="")
            value = row.row()
            value.active = getattr(settings, "use_" + key)
            value.prop(settings, key)
        layout.operator(TUTRACE_OT_trace_mask.bl_idname, icon="MOD_MASK")


CLASSES = (TutracePreferences, TutraceSettings, TUTRACE_OT_trace_mask, TUTRACE_PT_trace)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.tutrace = bpy.props.PointerProperty(type=TutraceSettings)


def unregister():
    del bpy.types.Scene.tutrace
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)

"""Minimal stand-in for Nuke's `nuke` module, enough to run Tutrace's exported Roto
script outside Nuke: it catches script errors, a wrong y flip and missing keys, not
Nuke's behaviour. scriptSaveAs(path) writes the built state as JSON for the test.
For the Tutrace plug-in (hosts/nuke) it also has Read nodes, the selection, menus,
ProgressTask and executeInMainThread, each recording what it was given."""
import json

GUI = False
_formats = []
_nodes = []


class Format(object):
    def __init__(self, spec):
        parts = spec.split()
        self.width, self.height, self.pixel_aspect, self.name = int(parts[0]), int(parts[1]), float(parts[2]), parts[3]


class Knob(object):
    def __init__(self, value=None):
        self.value_ = value

    def setValue(self, value):
        self.value_ = value

    def value(self):
        return self.value_


class MenuKnob(Knob):
    """An enumeration knob whose values() are "name<TAB>id" entries, as Roto's blending_mode."""
    def __init__(self, entries):
        Knob.__init__(self)
        self.entries = entries

    def values(self):
        return list(self.entries)


class Node(object):
    def __init__(self, cls, name):
        self.cls, self.name_ = cls, name
        self.knobs = {"format": Knob(), "fps": Knob(), "first_frame": Knob(), "last_frame": Knob()}
        self.inputs = {}
        self.position = (0, 0)

    def __getitem__(self, key):
        return self.knobs[key]

    def name(self):
        return self.name_

    def Class(self):
        return self.cls

    def setInput(self, index, node):
        self.inputs[index] = node

    def input(self, index):
        return self.inputs.get(index)

    def xpos(self):
        return self.position[0]

    def ypos(self):
        return self.position[1]

    def setXYpos(self, x, y):
        self.position = (x, y)


_root = Node("Root", "root")


def root():
    return _root


def addFormat(spec):
    fmt = Format(spec)
    _formats.append(fmt)
    return fmt


class _Nodes(object):
    def Roto(self, name="Roto1"):
        from . import rotopaint
        node = Node("Roto", name)
        node.knobs["curves"] = rotopaint.CurvesKnob()
        # The ids Nuke 17.1 lists, deliberately not in menu order.
        node.knobs["blending_mode"] = MenuKnob(["over\t0", "max\t1", "multiply\t2", "plus\t7", "from\t11",
                                                "minus\t12", "difference\t13"])
        _nodes.append(node)
        return node


    def Read(self, file="", first=1, last=1, name="Read1"):
        node = Node("Read", name)
        node.knobs.update({"file": Knob(file), "first": Knob(first), "last": Knob(last)})
        _nodes.append(node)
        return node


nodes = _Nodes()
_selected = []


def selectedNode():
    if not _selected:
        raise ValueError("no node selected")
    return _selected[-1]


def select(node):
    """Stand-in only: what the artist's click would select."""
    del _selected[:]
    if node is not None:
        _selected.append(node)


def allNodes(filter=None):
    return [n for n in _nodes if filter is None or n.cls == filter]


messages = []


def message(text):
    messages.append(text)


main_thread_calls = []


def executeInMainThread(call, args=(), kwargs=None):
    """Runs the call at once (there is no event loop here), recording it."""
    main_thread_calls.append(call)
    call(*args, **(kwargs or {}))


progress_tasks = []


class ProgressTask(object):
    """Records every setProgress and setMessage; isCancelled() is what the test set."""
    cancel_after = None  # the task reports cancelled once its progress reaches this

    def __init__(self, title):
        self.title, self.progress, self.messages = title, [], []
        progress_tasks.append(self)

    def setProgress(self, percent):
        self.progress.append(percent)

    def setMessage(self, text):
        self.messages.append(text)

    def isCancelled(self):
        limit = ProgressTask.cancel_after
        return limit is not None and bool(self.progress) and self.progress[-1] >= limit


class Menu(object):
    def __init__(self, name):
        self.name, self.commands = name, {}

    def addCommand(self, path, command, shortcut=""):
        self.commands[path] = command


_menus = {}


def menu(name):
    return _menus.setdefault(name, Menu(name))


def scriptSaveAs(path, overwrite=0):
    def fmt(f):
        return None if f is None else {"width": f.width, "height": f.height, "pixel_aspect": f.pixel_aspect}
    state = {"root": {"format": fmt(_root["format"].value()), "fps": _root["fps"].value(),
                      "first_frame": _root["first_frame"].value(), "last_frame": _root["last_frame"].value()},
             "nodes": []}

    def keys(member):
        return [[[k.time, k.value, k.interpolationType] for k in member.curves[d].keys] for d in (0, 1)]

    for node in _nodes:
        if node.cls != "Roto":
            continue
        shapes = []
        for shape in node["curves"].rootLayer.children:
            points = [keys(point.center) for point in shape]
            tangents = [[keys(point.leftTangent), keys(point.rightTangent)] for point in shape]
            transform = {name: [[[k.time, k.value, k.interpolationType] for k in curve.keys] for curve in curves]
                         for name, curves in shape.transform.curves.items()}
            shapes.append({"name": shape.name, "open": shape.open, "points": points, "tangents": tangents,
                           "transform": transform, "attributes": shape.attributes.keys})
        entry = {"class": node.cls, "name": node.name(), "format": fmt(node["format"].value()),
                 "changed": node["curves"].changed_count, "shapes": shapes}
        if node.inputs:
            entry["input"] = node.inputs[0].name() if 0 in node.inputs else None
        state["nodes"].append(entry)
    with open(path, "w") as out:
        json.dump(state, out)

#!/usr/bin/env python3
"""Independent check of a tutrace-shape JSON, version 1 or 2 (no Tutrace code involved).

Checks the schema (version 2: the plate fields at the top and a `shapes` list; version 1:
one polygon at the top level), that every keyframe has vertex_count points, that
keyframes (points and transform) are sorted and the point keys inside the shape's
lifetime, and that each shape evaluated at every integer frame of its lifetime (linear
between keys, held outside, then its transform applied) has no proper crossing of
non-adjacent edges (for a bezier shape, of the polygon of its anchors). Exit 0 when
valid, 1 otherwise. Usage: check_shape.py SHAPE.json...
"""
import json
import math
import sys

PLATE_FIELDS = ("format", "version", "width", "height", "pixel_aspect", "fps", "source_first_frame",
                "first_frame", "last_frame", "params")
SHAPE_FIELDS = ("closed", "vertex_count", "keyframes")


def orient(a, b, c):
    v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (v > 0) - (v < 0)


def crosses(a, b, c, d):
    return orient(a, b, c) * orient(a, b, d) < 0 and orient(c, d, a) * orient(c, d, b) < 0


def crossings(poly):
    n = len(poly)
    edges = [(poly[i], poly[(i + 1) % n], i) for i in range(n)]
    # Sweep by min x so only overlapping boxes are compared.
    edges.sort(key=lambda e: min(e[0][0], e[1][0]))
    active, count = [], 0
    for a, b, i in edges:
        lo = min(a[0], b[0])
        active = [e for e in active if max(e[0][0], e[1][0]) >= lo]
        for c, d, j in active:
            if abs(i - j) in (1, n - 1):
                continue
            if min(a[1], b[1]) > max(c[1], d[1]) or min(c[1], d[1]) > max(a[1], b[1]):
                continue
            if crosses(a, b, c, d):
                count += 1
        active.append((a, b, i))
    return count


def bracket(keys, frame):
    """The keys around `frame` and the weight of the second: held outside the keys."""
    if frame <= keys[0]["frame"]:
        return keys[0], keys[0], 0.0
    if frame >= keys[-1]["frame"]:
        return keys[-1], keys[-1], 0.0
    for k0, k1 in zip(keys, keys[1:]):
        if k0["frame"] <= frame <= k1["frame"]:
            return k0, k1, (frame - k0["frame"]) / (k1["frame"] - k0["frame"])
    raise AssertionError("unreachable")


def mix(a, b, t):
    return [x + t * (y - x) for x, y in zip(a, b)]


def transform_at(transform, frame):
    """(a, b, c, d, tx, ty) of the transform at `frame`: similarity keys interpolate translate,
    rotate (degrees, clockwise on screen) and scale; affine keys the entries of `matrix`."""
    k0, k1, t = bracket(transform["keyframes"], frame)
    if transform["kind"] == "affine":
        return mix(k0["matrix"], k1["matrix"], t)
    tx, ty = mix(k0["translate"], k1["translate"], t)
    rotate, scale = mix([k0["rotate"], k0["scale"]], [k1["rotate"], k1["scale"]], t)
    r = math.radians(rotate)
    return [scale * math.cos(r), scale * math.sin(r), -scale * math.sin(r), scale * math.cos(r), tx, ty]


def evaluate(shape, frame):
    k0, k1, t = bracket(shape["keyframes"], frame)
    points = [mix(p, q, t) for p, q in zip(k0["points"], k1["points"])]
    transform = shape.get("transform")
    if not transform or transform["kind"] == "none" or not transform["keyframes"]:
        return points
    a, b, c, d, tx, ty = transform_at(transform, frame)
    cx, cy = transform["center"]
    return [[a * (x - cx) + c * (y - cy) + cx + tx, b * (x - cx) + d * (y - cy) + cy + ty] for x, y in points]


def check_transform(transform):
    problems = []
    if transform.get("kind") not in ("none", "similarity", "affine"):
        return ["transform kind %r is not none, similarity or affine" % transform.get("kind")]
    if len(transform.get("center", [])) != 2:
        problems.append("transform centre is not [x, y]")
    keys = transform.get("keyframes", [])
    frames = [k["frame"] for k in keys]
    if frames != sorted(set(frames)):
        problems.append("transform keyframes not strictly sorted")
    needed = ("matrix",) if transform["kind"] == "affine" else ("translate", "rotate", "scale")
    for k in keys:
        for field in needed:
            if field not in k:
                problems.append("transform key %d lacks %s" % (k["frame"], field))
        if transform["kind"] == "affine" and len(k.get("matrix", [])) != 6:
            problems.append("transform key %d matrix is not [a, b, c, d, tx, ty]" % k["frame"])
    return problems


def check_shape(shape, where):
    problems = ["%s: missing field %s" % (where, f) for f in SHAPE_FIELDS if f not in shape]
    if problems:
        return problems
    n, keys = shape["vertex_count"], shape["keyframes"]
    if not keys:
        return ["%s: no keyframe" % where]
    for k in keys:
        if len(k["points"]) != n:
            problems.append("%s: keyframe %d has %d points, vertex_count %d" % (where, k["frame"], len(k["points"]), n))
        if shape.get("curve") == "bezier" and (len(k.get("in", [])) != n or len(k.get("out", [])) != n):
            problems.append("%s: keyframe %d lacks vertex_count in/out tangents" % (where, k["frame"]))
    frames = [k["frame"] for k in keys]
    if frames != sorted(set(frames)):
        problems.append("%s: keyframes not strictly sorted" % where)
    if frames[0] < shape["first_frame"] or frames[-1] > shape["last_frame"]:
        problems.append("%s: keyframes outside the lifetime" % where)
    if shape.get("transform"):
        problems += ["%s: %s" % (where, p) for p in check_transform(shape["transform"])]
    if problems:
        return problems
    bad = [f for f in range(shape["first_frame"], shape["last_frame"] + 1) if crossings(evaluate(shape, f))]
    if bad:
        problems.append("%s: proper crossings on frames %s" % (where, bad))
    return problems


def check(path):
    with open(path) as f:
        s = json.load(f)
    problems = ["missing field " + field for field in PLATE_FIELDS if field not in s]
    if not problems and (s["format"] != "tutrace-shape" or s["version"] not in (1, 2)):
        problems.append("not a tutrace-shape of version 1 or 2")
    if not problems:
        problems += ["params lacks " + name for name in ("d_max", "err_max", "n_iter", "l_max", "w_base", "theta_kf")
                     if name not in s["params"]]
        # Version 1 is one shape at the top level, its lifetime the plate's range.
        shapes = [s] if s["version"] == 1 else s.get("shapes") or []
        if not shapes:
            problems.append("no shape in \"shapes\"")
    if problems:
        print("%s: %s" % (path, "; ".join(problems)))
        return problems
    for index, shape in enumerate(shapes):
        where = shape.get("name", "shape %d" % index)
        shape_problems = (["%s: missing its lifetime" % where] if "first_frame" not in shape or "last_frame" not in shape
                          else check_shape(shape, where))
        problems += shape_problems
        if "keyframes" in shape and "first_frame" in shape:
            kind = (shape.get("transform") or {}).get("kind", "none")
            print("%s: %s: N=%d K=%d transform %s frames %d..%d: %s" % (
                path, where, shape.get("vertex_count", 0), len(shape["keyframes"]), kind, shape["first_frame"],
                shape["last_frame"], "ok" if not shape_problems else "; ".join(shape_problems)))
    return problems


if __name__ == "__main__":
    failed = [p for p in sys.argv[1:] if check(p)]
    sys.exit(1 if failed or len(sys.argv) < 2 else 0)

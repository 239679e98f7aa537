#!/usr/bin/env python3
"""Independent check of a tutrace-shape JSON (no Tutrace code involved).

Checks the schema, that every keyframe has vertex_count points, that keyframes are
sorted inside [first_frame, last_frame], and that the shape evaluated at every integer
frame of its lifetime (linear between keys, held outside) has no proper crossing of
non-adjacent edges. Exit 0 when valid, 1 otherwise. Usage: check_shape.py SHAPE.json...
"""
import json
import sys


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


def evaluate(keys, frame):
    if frame <= keys[0]["frame"]:
        return keys[0]["points"]
    if frame >= keys[-1]["frame"]:
        return keys[-1]["points"]
    for k0, k1 in zip(keys, keys[1:]):
        if k0["frame"] <= frame <= k1["frame"]:
            t = (frame - k0["frame"]) / (k1["frame"] - k0["frame"])
            return [[p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])] for p, q in zip(k0["points"], k1["points"])]
    raise AssertionError("unreachable")


def check(path):
    with open(path) as f:
        s = json.load(f)
    problems = []
    for field in ("format", "version", "width", "height", "pixel_aspect", "fps", "source_first_frame",
                  "first_frame", "last_frame", "closed", "vertex_count", "keyframes", "params"):
        if field not in s:
            problems.append("missing field " + field)
    if problems:
        return problems
    if s["format"] != "tutrace-shape" or s["version"] != 1:
        problems.append("not a tutrace-shape version 1")
    n, keys = s["vertex_count"], s["keyframes"]
    if not keys:
        problems.append("no keyframe")
        return problems
    for k in keys:
        if len(k["points"]) != n:
            problems.append("keyframe %d has %d points, vertex_count %d" % (k["frame"], len(k["points"]), n))
    frames = [k["frame"] for k in keys]
    if frames != sorted(set(frames)):
        problems.append("keyframes not strictly sorted")
    if frames[0] < s["first_frame"] or frames[-1] > s["last_frame"]:
        problems.append("keyframes outside the lifetime")
    for name in ("d_max", "err_max", "n_iter", "l_max", "w_base", "theta_kf"):
        if name not in s["params"]:
            problems.append("params lacks " + name)
    bad = [f for f in range(s["first_frame"], s["last_frame"] + 1) if crossings(evaluate(keys, f))]
    if bad:
        problems.append("proper crossings on frames %s" % bad)
    print("%s: N=%d K=%d frames %d..%d: %s" % (path, n, len(keys), s["first_frame"], s["last_frame"],
                                              "ok" if not problems else "; ".join(problems)))
    return problems


if __name__ == "__main__":
    failed = [p for p in sys.argv[1:] if check(p)]
    sys.exit(1 if failed or len(sys.argv) < 2 else 0)

"""Trace a generated sequence (a disc gliding right) and write a Nuke Roto node.

    PYTHONPATH=build/python python3 python/examples/trace_disc.py disc.nk
"""

import sys

import numpy as np

import tutrace

frames, height, width = 48, 480, 854
y, x = np.mgrid[0:height, 0:width]
masks = np.stack([(x - 200 - 8 * f) ** 2 + (y - 240) ** 2 < 90 ** 2 for f in range(frames)])

result = tutrace.trace(masks, theta_kf=0.5, first_frame=1001, progress=lambda stage, done: print(f"\r{done:4.0%} {stage:<20}", end=""))
shape = result.shapes[0]
print(f"\n{shape.name}: N = {shape.vertex_count} points keyed at K = {len(shape.key_frames)} frames")
result.write(sys.argv[1] if len(sys.argv) > 1 else "disc.nk")

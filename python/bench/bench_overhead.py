"""What the Python call adds to the pipeline: trace() from NumPy arrays against the
command line's stage seconds on the same sequence (tutrace eval --json).

    PYTHONPATH=build/python python3 python/bench/bench_overhead.py [SEQUENCE_FOLDER] [--runs 3]

Without a folder it takes the first real sequence of 100 frames or more under
TUTRACE_REAL_DATA. Both sides trace the same 100 frames as one shape (shapes
"largest", so the stages' seconds cover the whole pipeline); the figure is the median
over the runs of the pipeline's time: the stages' seconds for the command line, the
wall time of trace() less its masks' conversion and cleaning (Result.load_seconds,
the command line's loading) for Python. Evaluation is left out of both.
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import tutrace

FRAMES = 100


def pick_sequence():
    root = os.environ.get("TUTRACE_REAL_DATA")
    if not root:
        sys.exit("give a sequence folder or set TUTRACE_REAL_DATA")
    for folder in sorted(pathlib.Path(root).iterdir()):
        if folder.is_dir() and len(list(folder.glob("*.png"))) >= FRAMES:
            return folder
    sys.exit("no sequence of %d frames under %s" % (FRAMES, root))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", nargs="?")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--cli", default=str(pathlib.Path(__file__).resolve().parents[2] / "build" / "core" / "tutrace"))
    args = parser.parse_args()
    folder = pathlib.Path(args.folder) if args.folder else pick_sequence()
    last = FRAMES - 1
    masks = tutrace.load_masks(folder, frames=(0, last))
    cli_seconds, python_seconds, python_stages = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        report = pathlib.Path(tmp) / "report.json"
        for _ in range(args.runs):
            subprocess.run([args.cli, "eval", str(folder), "-q", "--frames", "0:%d" % last, "--shapes", "largest", "--json", str(report)],
                           check=True, stdout=subprocess.DEVNULL)
            cli_seconds.append(sum(json.loads(report.read_text())["stage_seconds"].values()))
            start = time.perf_counter()
            result = tutrace.trace(masks, shapes="largest")
            python_seconds.append(time.perf_counter() - start - result.load_seconds)
            python_stages.append(sum(result.stage_seconds.values()))
    cli, python = statistics.median(cli_seconds), statistics.median(python_seconds)
    print("%s: %d frames of %dx%d, %d shapes, median of %d runs" %
          (folder.name, masks.shape[0], masks.shape[2], masks.shape[1], len(result.shapes), args.runs))
    print("cli pipeline (stage seconds)  %.3f s" % cli)
    print("python trace() from arrays    %.3f s (its stage seconds %.3f s)" % (python, statistics.median(python_stages)))
    print("ratio                         %.3f (%+.1f %%)" % (python / cli, 100.0 * (python / cli - 1.0)))


if __name__ == "__main__":
    main()

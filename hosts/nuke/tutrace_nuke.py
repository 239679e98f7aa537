"""Tutrace in Nuke: traces the matte sequence of the selected Read node with the tutrace
command line, in the background, and builds the shapes as a Roto node.

The command line runs a one-shot `tutrace batch` manifest on a worker thread; its
progress lines ("[1/1] Read1: 40% matching (all 40%)") drive a nuke.ProgressTask, which
also cancels it. The Roto node is built on the main thread (nuke.executeInMainThread)
by running the command line's Nuke Python export, then wired below the Read.

Tested against the stand-in `nuke` module of the exporter tests (tests/export/nuke_stub),
not in a real Nuke."""
import json
import os
import re
import shutil
import subprocess
import tempfile
import threading

import nuke

PROGRESS_LINE = re.compile(r": (\d+)% (.*) \(all \d+%\)$")


def tutrace_command():
    return os.environ.get("TUTRACE_CLI") or "tutrace"


def printf_pattern(path):
    """Nuke's #### (a digit per #) as the %04d the command line reads."""
    return re.sub(r"#+", lambda m: "%%0%dd" % len(m.group(0)), path)


def frame_range_option(pattern, first, last):
    """The Read's first..last as tutrace's --frames, which counts from the sequence's
    first file; None when the Read takes the whole sequence (or it cannot be listed)."""
    folder, name = os.path.split(pattern)
    field = re.search(r"%0?\d*d", name)
    if field is None or not os.path.isdir(folder or "."):
        return None
    file_name = re.compile("^" + re.escape(name[:field.start()]) + r"(-?\d+)" + re.escape(name[field.end():]) + "$")
    numbers = [int(m.group(1)) for m in (file_name.match(f) for f in os.listdir(folder or ".")) if m]
    if not numbers or (first <= min(numbers) and last >= max(numbers)):
        return None
    start = min(numbers)
    return "%d:%d" % (max(first, start) - start, max(last, start) - start)


class TraceJob(object):
    """One trace of a Read node: the manifest and outputs live in a temporary folder."""

    def __init__(self, read, parameters=None, command=None):
        self.read = read
        self.command = command or tutrace_command()
        self.folder = tempfile.mkdtemp(prefix="tutrace_nuke_")
        self.script = os.path.join(self.folder, "roto.py")
        pattern = printf_pattern(read["file"].value())
        first, last = int(read["first"].value()), int(read["last"].value())
        shot = {"name": read.name(), "input": pattern, "output": self.script, "format": "nuke",
                "exports": ["json=" + os.path.join(self.folder, "shape.json")]}
        frames = frame_range_option(pattern, first, last)
        if frames is not None:
            shot["frames"] = frames
        shot.update(parameters or {})
        self.manifest = os.path.join(self.folder, "shot.json")
        with open(self.manifest, "w") as out:
            json.dump([shot], out)
        self.node = None
        self.error = None
        self.thread = None

    def run(self):
        """Runs the command line (blocking), reporting to a ProgressTask; True when traced."""
        task = nuke.ProgressTask("Tutrace: tracing %s" % self.read.name())
        output = []
        try:
            process = subprocess.Popen([self.command, "batch", self.manifest, "--progress", "lines"],
                                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        except OSError as e:
            self.error = "cannot run %s: %s (set TUTRACE_CLI)" % (self.command, e)
            return False
        for line in process.stdout:
            if task.isCancelled():
                process.terminate()
                break
            match = PROGRESS_LINE.search(line.rstrip())
            if match:
                task.setProgress(int(match.group(1)))
                task.setMessage(match.group(2))
            else:
                output.append(line.rstrip())
        process.stdout.close()
        code = process.wait()
        if task.isCancelled():
            self.error = "cancelled"
        elif code != 0:
            failed = [line for line in output if ": failed: " in line]
            self.error = (failed[0].split(": failed: ", 1)[1] if failed else "\n".join(output)) or "exit %d" % code
        return self.error is None

    def build(self):
        """On the main thread: runs the exported script, which makes the Roto node."""
        before = set(id(n) for n in nuke.allNodes("Roto"))
        with open(self.script) as source:
            code = compile(source.read(), self.script, "exec")
        exec(code, {"__name__": "tutrace_roto"})
        made = [n for n in nuke.allNodes("Roto") if id(n) not in before]
        self.node = made[-1] if made else None
        if self.node is not None:
            self.node.setInput(0, self.read)
            self.node.setXYpos(self.read.xpos(), self.read.ypos() + 100)
        shutil.rmtree(self.folder, ignore_errors=True)
        return self.node

    def report(self):
        shutil.rmtree(self.folder, ignore_errors=True)
        nuke.message("Tutrace could not trace %s:\n%s" % (self.read.name(), self.error))

    def start(self):
        """In the background: the Roto node appears when the trace is done."""
        def work():
            if self.run():
                nuke.executeInMainThread(self.build)
            else:
                nuke.executeInMainThread(self.report)
        self.thread = threading.Thread(target=work, name="tutrace")
        self.thread.daemon = True
        self.thread.start()
        return self


def trace_read(read, parameters=None, blocking=False):
    """Traces `read` (a Read node). `parameters`: manifest fields, e.g. {"theta_kf": 2,
    "shapes": "largest"}. Blocking returns the Roto node (None and a message on failure);
    else the started TraceJob."""
    job = TraceJob(read, parameters)
    if not blocking:
        return job.start()
    if job.run():
        return job.build()
    job.report()
    return None


def trace_selected_read():
    """The menu command: the selected node must be a Read of the matte."""
    try:
        read = nuke.selectedNode()
    except ValueError:
        read = None
    if read is None or read.Class() != "Read":
        nuke.message("Tutrace: select the Read node of a matte sequence first.")
        return None
    return trace_read(read)

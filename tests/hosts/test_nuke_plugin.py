"""The Nuke plug-in (hosts/nuke) against the stand-in `nuke` module of the exporter
tests (tests/export/nuke_stub), not a real Nuke: the menu entry, the Read's pattern and
range handed to the command line, progress, the Roto node built and wired, failures.
Run by ctest with TUTRACE_CLI (the built command line) and TUTRACE_SAMPLE (assets/sample)."""
import importlib
import json
import os
import shutil
import tempfile
import unittest

import nuke
import tutrace_nuke

SAMPLE = os.environ["TUTRACE_SAMPLE"]


def saved_state():
    folder = tempfile.mkdtemp()
    try:
        path = os.path.join(folder, "state.nk")
        nuke.scriptSaveAs(path)
        with open(path) as f:
            return json.load(f)
    finally:
        shutil.rmtree(folder)


def key_frames(shape):
    """The frames of every key of a shape's first point (x dimension)."""
    return sorted(key[0] for key in shape["points"][0][0])


class NukePlugin(unittest.TestCase):
    def setUp(self):
        del nuke._nodes[:]
        del nuke.messages[:]
        del nuke.progress_tasks[:]
        nuke.ProgressTask.cancel_after = None
        nuke.select(None)

    def test_menu_entry(self):
        import menu
        importlib.reload(menu)
        command = nuke.menu("Nodes").commands["Tutrace/Trace Roto from Read"]
        self.assertIs(command, tutrace_nuke.trace_selected_read)

    def test_printf_pattern_and_range(self):
        self.assertEqual(tutrace_nuke.printf_pattern("/a/matte.####.png"), "/a/matte.%04d.png")
        self.assertEqual(tutrace_nuke.printf_pattern("/a/matte.%04d.png"), "/a/matte.%04d.png")
        pattern = os.path.join(SAMPLE, "%04d.png")
        self.assertIsNone(tutrace_nuke.frame_range_option(pattern, 0, 23))
        self.assertEqual(tutrace_nuke.frame_range_option(pattern, 2, 7), "2:7")

    def test_traces_the_selected_read_in_the_background(self):
        read = nuke.nodes.Read(file=os.path.join(SAMPLE, "####.png"), first=0, last=23, name="Matte")
        read.setXYpos(10, 20)
        nuke.select(read)
        job = tutrace_nuke.trace_selected_read()
        job.thread.join(120)
        self.assertFalse(job.thread.is_alive())
        self.assertEqual(nuke.messages, [])
        self.assertIsNotNone(job.node)
        self.assertEqual(job.node.input(0), read)
        self.assertEqual(job.node.ypos(), 120)
        self.assertFalse(os.path.exists(job.folder))
        # Progress from the command line's lines, in steps, up to 100 %.
        progress = nuke.progress_tasks[-1].progress
        self.assertGreaterEqual(len(progress), 5)
        self.assertEqual(progress, sorted(progress))
        self.assertEqual(progress[-1], 100)
        self.assertIn("matching", nuke.progress_tasks[-1].messages)

        state = saved_state()
        [roto] = state["nodes"]
        self.assertEqual(roto["input"], "Matte")
        self.assertEqual(roto["format"], {"width": 160, "height": 120, "pixel_aspect": 1.0})
        self.assertGreaterEqual(len(roto["shapes"]), 1)
        frames = key_frames(roto["shapes"][0])
        self.assertEqual(frames[0], 0)
        self.assertLessEqual(frames[-1], 23)
        self.assertGreater(len(roto["shapes"][0]["points"]), 3)

    def test_the_reads_range_and_parameters_reach_the_command_line(self):
        read = nuke.nodes.Read(file=os.path.join(SAMPLE, "%04d.png"), first=3, last=7, name="Part")
        node = tutrace_nuke.trace_read(read, {"theta_kf": 0.5, "shapes": "largest"}, blocking=True)
        self.assertIsNotNone(node, nuke.messages)
        [roto] = saved_state()["nodes"]
        self.assertEqual(len(roto["shapes"]), 1)
        frames = key_frames(roto["shapes"][0])
        self.assertEqual(frames[0], 3)
        self.assertEqual(frames[-1], 7)

    def test_a_bad_read_or_selection_is_reported(self):
        read = nuke.nodes.Read(file="/no/such/matte.####.png", first=1, last=5, name="Gone")
        self.assertIsNone(tutrace_nuke.trace_read(read, blocking=True))
        self.assertEqual(len(nuke.messages), 1)
        self.assertIn("Gone", nuke.messages[0])
        self.assertIn("/no/such", nuke.messages[0])
        self.assertEqual(nuke.allNodes("Roto"), [])

        nuke.select(None)
        self.assertIsNone(tutrace_nuke.trace_selected_read())
        nuke.select(nuke.nodes.Roto(name="NotARead"))
        self.assertIsNone(tutrace_nuke.trace_selected_read())
        self.assertEqual(len(nuke.messages), 3)
        self.assertIn("select the Read node", nuke.messages[-1])

    def test_cancelling_stops_the_command_line(self):
        nuke.ProgressTask.cancel_after = 20
        read = nuke.nodes.Read(file=os.path.join(SAMPLE, "####.png"), first=0, last=9, name="Stop")
        self.assertIsNone(tutrace_nuke.trace_read(read, blocking=True))
        self.assertIn("cancelled", nuke.messages[-1])
        self.assertEqual(nuke.allNodes("Roto"), [])


if __name__ == "__main__":
    unittest.main()

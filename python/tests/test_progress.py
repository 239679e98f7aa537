"""Progress, cancellation and the GIL."""

import threading
import time

import numpy as np
import pytest

import tutrace
from conftest import disc_frames


def test_progress_reports_stages_and_fractions(disc):
    seen = []
    tutrace.trace(disc, progress=lambda stage, fraction: seen.append((stage, fraction)))
    assert seen
    fractions = [f for _, f in seen]
    assert all(0.0 <= f <= 1.0 for f in fractions)
    assert max(fractions) > 0.99
    assert seen[0][0] == "loading" and len(seen) >= 2


def test_returning_false_cancels():
    big = disc_frames(frames=60, width=854, height=480, radius=120.0)
    calls = []

    def stop(stage, fraction):
        calls.append(fraction)
        return fraction < 0.3

    with pytest.raises(tutrace.Cancelled):
        tutrace.trace(big, progress=stop)
    # the call that said stop was the last one (reports come at most every 20 ms, so
    # how far the trace got by then depends on the machine)
    assert sum(fraction >= 0.3 for fraction in calls) == 1


def test_raising_cancels_and_comes_out(disc):
    def interrupt(stage, fraction):
        if fraction > 0.25:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        tutrace.trace(disc, progress=interrupt)

    def cancel(stage, fraction):
        raise tutrace.Cancelled("enough")

    with pytest.raises(tutrace.Cancelled, match="enough"):
        tutrace.trace(disc, progress=cancel)


def test_gil_is_released_while_tracing():
    masks = disc_frames(frames=60, width=854, height=480, radius=120.0)
    count = 0
    running = True

    def spin():
        nonlocal count
        while running:
            count += 1

    thread = threading.Thread(target=spin)
    thread.start()
    try:
        time.sleep(0.05)
        start = time.perf_counter()
        before = count
        tutrace.trace(masks)
        seconds = time.perf_counter() - start
        during = count - before
    finally:
        running = False
        thread.join()
    # a thread held off by the GIL would only run at the start; here it ran throughout
    assert seconds > 0.05
    assert during > 10000, (during, seconds)

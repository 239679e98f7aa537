"""Shared fixtures: generated mask sequences and where the build tree's CLI is."""

import os
import pathlib

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("TUTRACE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def disc_frames(frames=24, width=320, height=240, radius=40.0, step=3.0):
    """A disc moving right by `step` px a frame, as a (frames, height, width) bool array."""
    y, x = np.mgrid[0:height, 0:width]
    return np.stack([(x - 90.0 - step * f) ** 2 + (y - 120.0) ** 2 < radius ** 2 for f in range(frames)])


def ring_frames(frames=20, width=320, height=240):
    """A ring (a fill and its hole) moving down and right."""
    y, x = np.mgrid[0:height, 0:width]
    out = []
    for f in range(frames):
        d2 = (x - 120.0 - 2.0 * f) ** 2 + (y - 110.0 - 1.0 * f) ** 2
        out.append((d2 < 70.0 ** 2) & (d2 >= 30.0 ** 2))
    return np.stack(out)


@pytest.fixture(scope="session")
def disc():
    return disc_frames()


@pytest.fixture(scope="session")
def ring():
    return ring_frames()


@pytest.fixture(scope="session")
def sample_dir():
    return SOURCE_DIR / "assets" / "sample"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("TUTRACE_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("TUTRACE_CLI (the build tree's tutrace) is not set")
    return path


@pytest.fixture(scope="session")
def real_data():
    """The folder of the real sequences: TUTRACE_REAL_DATA, else the build's default."""
    folder = os.environ.get("TUTRACE_REAL_DATA") or os.environ.get("TUTRACE_REAL_DATA_DIR")
    if not folder or not os.path.isdir(folder):
        pytest.skip("no real sequences (set TUTRACE_REAL_DATA)")
    return pathlib.Path(folder)

"""trace() on generated masks and on the bundled sample."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import tutrace
from conftest import disc_frames


def test_moving_disc_is_one_fill_close_to_the_disc(disc):
    result = tutrace.trace(disc)
    assert len(result.shapes) == 1
    shape = result.shapes[0]
    assert (shape.name, shape.role, shape.parent, shape.label) == ("object 1", "fill", None, None)
    assert (shape.first_frame, shape.last_frame) == (0, len(disc) - 1)
    assert (result.first_frame, result.last_frame, result.width, result.height) == (0, 23, 320, 240)
    k, n = len(shape.key_frames), shape.vertex_count
    assert shape.key_frames.dtype.kind == "i" and shape.key_frames[0] == 0 and shape.key_frames[-1] == 23
    assert shape.keys.shape == (k, n, 2) and shape.keys.dtype == np.float64
    for frame in (0, 11, 23):
        outline = shape.outline(frame)
        radius = np.hypot(outline[:, 0] - (90.0 + 3.0 * frame), outline[:, 1] - 120.0)
        assert np.all(np.abs(radius - 40.0) < 1.5), frame
    assert shape.points(5).shape == (n, 2)


def test_bezier_shape_has_tangents_and_a_polygon_has_none(disc):
    bezier = tutrace.trace(disc, curve="bezier").shapes[0]
    assert bezier.curve == "bezier"
    tangent_in, tangent_out = bezier.tangents
    assert tangent_in.shape == tangent_out.shape == bezier.keys.shape
    assert bezier.corners.shape == (bezier.vertex_count,)
    polygon = tutrace.trace(disc, curve="polygon").shapes[0]
    assert polygon.curve == "polygon" and polygon.tangents is None and polygon.corners is None


def test_transform_track_is_a_dict_of_arrays(disc):
    shape = tutrace.trace(disc, transform="similarity").shapes[0]
    track = shape.transform
    assert track["kind"] == "similarity"
    t = len(track["key_frames"])
    assert track["translate"].shape == (t, 2) and track["matrix"].shape == (t, 2, 3)
    assert track["rotate"].shape == track["scale"].shape == (t,)
    # the disc moves 3 px a frame: the track carries it
    last = track["translate"][-1] - track["translate"][0]
    assert abs(last[0] - 3.0 * (track["key_frames"][-1] - track["key_frames"][0])) < 1.0
    assert tutrace.trace(disc, transform="none", points="untangled").shapes[0].transform is None


def test_ring_is_a_fill_and_its_hole(ring):
    result = tutrace.trace(ring, shapes="all")
    roles = [(s.role, s.parent) for s in result.shapes]
    assert roles == [("fill", None), ("hole", 0)]
    assert result.metrics["shapes"][1]["role"] == "hole"


def test_array_forms_give_the_same_shapes(disc):
    reference = tutrace.trace(disc).to_json()
    assert tutrace.trace(list(disc)).to_json() == reference
    assert tutrace.trace(disc.astype(np.uint8) * 255).to_json() == reference
    assert tutrace.trace([frame.astype(np.float32) for frame in disc]).to_json() == reference
    assert tutrace.trace(np.asfortranarray(disc)).to_json() == reference


def test_every_nonzero_byte_is_inside_at_any_width():
    discs = disc_frames(frames=6, width=203, height=97, radius=30.0)
    values = (np.arange(discs[0].size, dtype=np.int64) % 255 + 1).astype(np.uint8).reshape(discs[0].shape)
    reference = tutrace.trace(discs).to_json()
    assert tutrace.trace(np.where(discs, values, 0).astype(np.uint8)).to_json() == reference
    assert tutrace.trace(np.where(discs, 0, values).astype(np.uint8)).to_json() != reference


def test_plate_options(disc):
    result = tutrace.trace(disc, first_frame=1001, fps="24000/1001")
    assert result.source_first_frame == 1001 and abs(result.fps - 23.976) < 1e-3
    with pytest.raises(ValueError):
        tutrace.trace(disc, fps="fast")


def test_sample_folder_loads_as_the_command_line_reads_it(sample_dir, cli, tmp_path):
    result = tutrace.trace(sample_dir)
    assert tutrace.trace(str(sample_dir)).to_json() == result.to_json()
    out = tmp_path / "cli.json"
    subprocess.run([cli, "run", str(sample_dir), "-q", "-o", str(out)], check=True)
    assert out.read_text() == result.to_json()


def test_loader_options_reach_the_loader(sample_dir, cli, tmp_path):
    result = tutrace.trace(sample_dir, frames=(2, 15), threshold=0.4, preset="paper")
    assert (result.first_frame, result.last_frame) == (2, 15)
    out = tmp_path / "cli.json"
    subprocess.run([cli, "run", str(sample_dir), "-q", "--frames", "2:15", "--threshold", "0.4", "--preset", "paper",
                    "-o", str(out)], check=True)
    assert out.read_text() == result.to_json()


def test_empty_or_mismatched_masks_raise_input_error(disc):
    with pytest.raises(tutrace.InputError, match="every frame is empty"):
        tutrace.trace(np.zeros((3, 20, 20), bool))
    with pytest.raises(tutrace.InputError, match="size differs"):
        tutrace.trace([disc[0], disc[1][:100]])
    with pytest.raises(ValueError):
        tutrace.trace(np.zeros((20, 20, 3, 2), bool))
    with pytest.raises(tutrace.InputError):
        tutrace.trace(pathlib.Path("/nonexistent-tutrace-folder"))


def test_example_writes_a_nuke_file(tmp_path):
    example = pathlib.Path(__file__).resolve().parents[1] / "examples" / "trace_disc.py"
    env = dict(os.environ)
    subprocess.run([os.sys.executable, str(example), str(tmp_path / "disc.nk")], check=True, env=env)
    assert (tmp_path / "disc.nk").read_text().count("Roto {") == 1


def test_loaded_masks_trace_as_the_folder_does(sample_dir):
    masks = tutrace.load_masks(sample_dir)
    assert masks.dtype == np.bool_ and masks.ndim == 3
    from_arrays = tutrace.trace(masks).shapes[0]
    from_folder = tutrace.trace(sample_dir).shapes[0]
    assert np.array_equal(from_arrays.keys, from_folder.keys)
    with pytest.raises(TypeError):
        tutrace.load_masks(sample_dir, d_max=1.0)

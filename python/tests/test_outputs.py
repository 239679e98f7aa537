"""Result.write for every format, Result.to_json, and metrics equal to `tutrace eval --json`."""

import json
import subprocess
import xml.etree.ElementTree as ElementTree

import pytest

import tutrace

TIMES = ("input", "load_seconds", "total_seconds", "peak_memory_mib", "stage_seconds")


def path_for(folder, fmt):
    if fmt["writes_folder"]:
        return folder / fmt["name"]
    return folder / (fmt["name"] + fmt["extension"])


def check_parses(path, name):
    if name == "svg-frames":
        files = sorted(path.iterdir())
        assert files and all(ElementTree.parse(f).getroot().tag.endswith("svg") for f in files)
        return
    text = path.read_text()
    if name == "json":
        assert json.loads(text)["format"] == "tutrace-shape"
    elif name == "lottie":
        assert json.loads(text)["layers"]
    elif name in ("svg", "fxs"):
        ElementTree.fromstring(text.encode())
    elif name in ("nuke", "blender"):
        compile(text, str(path), "exec")
    elif name == "nk":
        assert text.startswith("# Tutrace -> Nuke") and "\nRoto {" in text
    elif name == "jsx":
        assert text.startswith("// Tutrace -> After Effects")
    elif name == "fusion":
        assert text.startswith("{") and "PolylineMask" in text
    else:
        pytest.fail("no check for the format " + name)


def test_every_format_writes_a_file_that_parses(ring, tmp_path):
    result = tutrace.trace(ring, shapes="all")
    formats = tutrace.formats()
    assert len(formats) >= 10
    for fmt in formats:
        path = path_for(tmp_path, fmt)
        result.write(path, fmt["name"])
        check_parses(path, fmt["name"])


def test_format_follows_the_extension(disc, tmp_path):
    result = tutrace.trace(disc)
    for fmt in tutrace.formats():
        if fmt["writes_folder"] or fmt["extension"] == ".py":
            continue
        path = tmp_path / ("by-extension" + fmt["extension"])
        result.write(str(path))
        check_parses(path, fmt["name"])
    with pytest.raises(ValueError, match="nuke"):
        result.write(tmp_path / "script.py")
    with pytest.raises(ValueError, match="format must be one of"):
        result.write(tmp_path / "x.json", "word")
    with pytest.raises(tutrace.OutputError):
        result.write(tmp_path / "no-such-folder" / "x.json")


def test_to_json_is_the_shape_json_v2(disc, tmp_path):
    result = tutrace.trace(disc, first_frame=1001)
    data = json.loads(result.to_json())
    assert data["version"] == 2 and data["source_first_frame"] == 1001
    assert len(data["shapes"]) == 1
    result.write(tmp_path / "shape.json")
    assert (tmp_path / "shape.json").read_text() == result.to_json()


def test_write_takes_the_nuke_project_option(disc, tmp_path):
    result = tutrace.trace(disc)
    result.write(tmp_path / "plain.py", "nuke")
    result.write(tmp_path / "project.py", "nuke", nuke_set_project=True)
    assert (tmp_path / "plain.py").read_text() != (tmp_path / "project.py").read_text()


def cli_report(cli, folder, tmp_path, *args):
    out = tmp_path / "report.json"
    subprocess.run([cli, "eval", str(folder), "-q", "--json", str(out), *args], check=True, stdout=subprocess.DEVNULL)
    report = json.loads(out.read_text())
    for key in TIMES:
        report.pop(key, None)
    return report


@pytest.mark.parametrize("preset", ["product", "paper"])
def test_metrics_equal_the_command_line_eval(sample_dir, cli, tmp_path, preset):
    metrics = tutrace.trace(sample_dir, preset=preset).metrics
    assert set(metrics["stage_seconds"]) >= {"dense contour", "temporal pruning"}
    for key in TIMES:
        metrics.pop(key, None)
    assert metrics == cli_report(cli, sample_dir, tmp_path, "--preset", preset)


def test_metrics_equal_the_command_line_eval_on_a_real_sequence(real_data, cli, tmp_path):
    folder = sorted(p for p in real_data.iterdir() if p.is_dir())[0]
    metrics = tutrace.trace(folder).metrics
    for key in TIMES:
        metrics.pop(key, None)
    assert metrics == cli_report(cli, folder, tmp_path)

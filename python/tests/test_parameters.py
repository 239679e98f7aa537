"""Keyword arguments: the parameter table's names, checked with its messages."""

import numpy as np
import pytest

import tutrace


def test_unknown_name_lists_the_valid_ones(disc):
    with pytest.raises(TypeError) as raised:
        tutrace.trace(disc, theta=1.0)
    message = str(raised.value)
    assert "'theta'" in message
    for name in ("d_max", "l_max", "theta_kf", "preset", "shapes", "min_area", "first_frame", "fps"):
        assert name in message


def test_every_table_parameter_is_a_keyword():
    names = tutrace.keyword_names()
    for row in tutrace.parameters():
        assert row["name"] in names


def test_values_out_of_range_raise_value_error_with_the_table_message(disc):
    with pytest.raises(ValueError, match=r"^d_max must be a number from .* px \(got -1\)$"):
        tutrace.trace(disc, d_max=-1)
    with pytest.raises(ValueError, match="l_max must be an integer"):
        tutrace.trace(disc, l_max=2.5)
    with pytest.raises(ValueError, match="theta_kf must be"):
        tutrace.trace(disc, theta_kf=float("nan"))
    with pytest.raises(ValueError, match="shapes must be one of"):
        tutrace.trace(disc, shapes="every")
    with pytest.raises(ValueError, match="preset must be one of product, paper"):
        tutrace.trace(disc, preset="fast")


def test_wrong_types_raise_type_error(disc):
    with pytest.raises(TypeError):
        tutrace.trace(disc, d_max=[1])
    with pytest.raises(TypeError):
        tutrace.trace(disc, shapes=1)
    with pytest.raises(TypeError):
        tutrace.trace(disc, similarity=1)
    with pytest.raises(TypeError, match="folder or a pattern"):
        tutrace.trace(disc, threshold=0.5)


def test_values_as_the_command_line_types_them(disc):
    a = tutrace.trace(disc, theta_kf="0.8", similarity="on", shapes="largest")
    b = tutrace.trace(disc, theta_kf=0.8, similarity=True, shapes="largest")
    assert a.to_json() == b.to_json()
    assert a.params["theta_kf"] == 0.8


def test_parameters_change_the_result(disc):
    loose = tutrace.trace(disc, curve="polygon", d_max=3.0).shapes[0]
    tight = tutrace.trace(disc, curve="polygon", d_max=0.5).shapes[0]
    assert tight.vertex_count > loose.vertex_count


def test_parameters_describe_the_table():
    rows = {row["name"]: row for row in tutrace.parameters()}
    assert rows["d_max"]["unit"] == "px" and rows["d_max"]["min"] < rows["d_max"]["max"]
    assert "all" in rows["shapes"]["choices"]

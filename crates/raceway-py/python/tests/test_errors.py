"""Case errors and failed solves map to Python exceptions carrying what the CLI reports."""

from __future__ import annotations

import json
import pickle

import pytest

import raceway
from conftest import CASES, cli_json, run_cli


def line_of(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if line.startswith(needle))


def test_value_out_of_range_names_key_line_and_range(cli, tmp_path):
    text = (CASES / "4pcbb-13.toml").read_text()
    bad = text.replace("inner_groove_curvature = 0.52", "inner_groove_curvature = 0.45", 1)
    assert bad != text
    with pytest.raises(raceway.CaseError) as info:
        raceway.Case.from_toml(bad)
    e = info.value
    assert e.kind == "invalid"
    assert e.key == "geometry.inner_groove_curvature"
    assert e.line == line_of(bad, "inner_groove_curvature")
    assert e.allowed == "(0.5, 1]"
    assert isinstance(e, ValueError)
    # The CLI reports the same message for the same file (exit code 2).
    path = tmp_path / "bad.toml"
    path.write_text(bad)
    p = run_cli(cli, "check", str(path), ok=(2,))
    assert e.reason in p.stderr
    with pytest.raises(raceway.CaseError) as from_file:
        raceway.Case.from_toml(path)
    assert str(from_file.value) in p.stderr


def test_range_with_unit_and_half_open_interval():
    case = raceway.paper_case("4pcbb-1234")
    with pytest.raises(raceway.CaseError) as info:
        case.with_values({"geometry.inner_shim_angle_deg": 75.0})
    assert info.value.key == "geometry.inner_shim_angle_deg"
    assert info.value.allowed is not None and info.value.allowed.startswith("[0, 60)")


def test_unknown_key_and_wrong_type_are_syntax_errors():
    text = (CASES / "4pcbb-13.toml").read_text()
    with pytest.raises(raceway.CaseError) as info:
        raceway.Case.from_toml(text.replace("ball_count =", "ball_cont =", 1))
    assert info.value.kind == "syntax"
    assert info.value.key == "geometry.ball_cont"
    assert info.value.line == line_of(text, "ball_count")
    assert info.value.allowed is None
    with pytest.raises(raceway.CaseError) as info:
        raceway.Case.from_dict({**raceway.paper_case("4pcbb-13").to_dict(), "extra": {"a": 1}})
    assert info.value.kind == "syntax"
    with pytest.raises(raceway.CaseError) as info:
        raceway.paper_case("4pcbb-13").with_values({"geometry.ball_count": "many"})
    assert info.value.key == "geometry.ball_count"
    assert info.value.kind == "syntax"


def test_integer_keys_take_integral_values():
    case = raceway.paper_case("4pcbb-13")
    assert case.with_values({"geometry.ball_count": 12.0}).to_dict()["geometry"]["ball_count"] == 12
    with pytest.raises(raceway.CaseError) as info:
        case.with_values({"geometry.ball_count": 12.5})
    assert info.value.key == "geometry.ball_count"
    with pytest.raises(TypeError):
        case.with_values({"loads.axial_n": [1.0, 2.0]})


def test_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(OSError):
        raceway.Case.from_toml(tmp_path / "absent.toml")


def test_case_errors_pickle():
    with pytest.raises(raceway.CaseError) as info:
        raceway.paper_case("4pcbb-13").with_values({"material.poisson_ratio": 0.7})
    again = pickle.loads(pickle.dumps(info.value))
    assert (again.key, again.line, again.allowed, str(again)) == (
        info.value.key,
        info.value.line,
        info.value.allowed,
        str(info.value),
    )


def test_not_converged_carries_the_partial_result(cli, tmp_path):
    # Ten times the axial load the 4PCBB-13 can take: the CLI exits 1 with converged = false.
    case = raceway.paper_case("4pcbb-13", analysis="quasi-static").with_values(
        {"loads.axial_n": 3.0e5}
    )
    path = tmp_path / "overload.toml"
    path.write_text(case.toml)
    expected = json.loads(cli_json(cli, path, ok=(1,)))
    assert expected["converged"] is False
    with pytest.raises(raceway.NotConverged) as info:
        case.solve()
    result = info.value.result
    assert isinstance(result, raceway.Result) and not result.converged
    assert result.to_dict() == expected
    assert result.termination == expected["termination"] != "converged"
    assert expected["message"] in str(info.value)
    # strict=False gives the same result without raising.
    assert case.solve(strict=False).to_dict() == expected
    assert pickle.loads(pickle.dumps(info.value)).result.to_dict() == expected


def test_failed_kinematics_report_their_coupling_not_the_quasi_static_newton(cli):
    # cases/regression/dgbb-random-inner-land-floating.toml: the quasi-static state converges,
    # power minimisation finds no cage balance (every ball floats). The message counts the
    # coupling iterations (none completed), as the CLI's does, not the quasi-static Newton's.
    path = CASES / "regression" / "dgbb-random-inner-land-floating.toml"
    p = run_cli(cli, "run", str(path), "--json", ok=(1,))
    expected = json.loads(p.stdout)
    assert expected["kinematics"]["termination"] == "cage-not-converged"
    with pytest.raises(raceway.NotConverged) as info:
        raceway.Case.from_toml(path).solve()
    message = str(info.value)
    assert "after 0 completed coupling iterations" in message
    assert "residual" not in message.split(":")[1]
    assert "after 0 completed coupling iterations" in p.stderr
    assert expected["message"] in message

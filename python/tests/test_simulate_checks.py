"""ehagp.simulate(t, u) checks its input as `ehagp simulate` checks U.csv (issue 24 item 9):
a non-finite t or u is refused before anything runs, with the CLI's words; a voltage that
makes the plant cross a [divergence] bound raises DivergedError with the CLI's message,
and the rows computed up to there are kept. The CLI, run on the same values, is the oracle."""

import math
import re

import numpy as np
import pytest

import ehagp

T = [0.0, 0.01, 0.02, 0.03]


def cli_simulate(cli, tmp_path, u):
    (tmp_path / "u.csv").write_text("t,u\n" + "".join(f"{t!r},{v!r}\n" for t, v in zip(T, u)))
    return cli("simulate", "--input", tmp_path / "u.csv", "--out", tmp_path / "x.csv")


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_non_finite_voltage_is_refused_with_the_cli_words(cli, tmp_path, bad):
    u = [1.0, bad, 1.0, 1.0]
    p = cli_simulate(cli, tmp_path, u)
    assert p.returncode == 2
    cli_reason = p.stderr.strip().split(": ", 2)[-1]  # "u = nan is not allowed...", after "ehagp: FILE:LINE: "
    assert cli_reason.startswith("u = ")
    with pytest.raises(ValueError) as e:
        ehagp.simulate(T, u)
    assert str(e.value) == "simulate: u[1]" + cli_reason[1:]


def test_a_non_finite_time_is_refused():
    with pytest.raises(ValueError, match=re.escape("simulate: t[2] = nan is not allowed: it must be finite")):
        ehagp.simulate([0.0, 0.01, math.nan], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=r"simulate: t\[2\] = 0.01 s does not increase"):
        ehagp.simulate([0.0, 0.01, 0.01], [1.0, 1.0, 1.0])


def test_a_diverging_voltage_raises_with_the_cli_message_and_keeps_the_rows(cli, tmp_path):
    u = [1.0, 1e308, 1.0, 1.0]
    p = cli_simulate(cli, tmp_path, u)
    assert p.returncode == 3
    cli_line = next(line for line in p.stderr.splitlines() if "diverged at" in line)
    with pytest.raises(ehagp.DivergedError) as e:
        ehagp.simulate(T, u)
    assert str(e.value) == cli_line.replace("(the last row written is that step)", "(the last row is that step)")
    rows = np.loadtxt(tmp_path / "x.csv", delimiter=",", skiprows=1, ndmin=2)
    x = e.value.columns
    assert len(x.t) == len(rows)
    np.testing.assert_array_equal(x.x, rows[:, 1])
    assert x.u[-1] == 1e308


def test_a_clean_replay_still_returns_its_columns():
    x = ehagp.simulate(T, [1.0, 1.0, 1.0, 1.0])
    assert np.isfinite(x.x).all() and x.t[-1] == pytest.approx(0.03)

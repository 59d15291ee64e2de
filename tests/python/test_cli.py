"""The `walker reproduce` main job: its numbers against the paper's printed values and the
closed forms they come from (hexapod.md §5.1, §5.5, §12)."""
import math

import numpy as np
import pytest

from walker import cli, hexapod


@pytest.fixture
def leg():
    return hexapod.IsotropicLeg(
        m=cli.DEFAULT_LEG_MASS, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5
    )


def test_section4_slow_frequency_rounds_to_printed_1_2_hz_at_k160(leg):
    (row,) = cli.section4_rows(leg, 10.0, [160.0])
    assert round(row.slow.freq_hz, 1) == 1.2
    # and it is close to the paper's estimate [gamma/(m0 + kM)]^(1/2) / 2pi
    assert row.slow.freq_hz == pytest.approx(math.sqrt(1.5e5 / (1e3 + 1600)) / (2 * math.pi), rel=0.01)


def test_section4_fast_redistribution_pair_matches_closed_form_and_printed_14_hz(leg):
    (row,) = cli.section4_rows(leg, 10.0, [160.0])
    # exact pair of §5.1: (m+m0) z^2 + (beta+beta0) z + (1+k)c + gamma; |z| = sqrt(a0/a2)
    omega = math.sqrt((161 * 5e4 + 1.5e5) / (cli.DEFAULT_LEG_MASS + 1e3))
    assert row.fast_redistribution.freq_hz == pytest.approx(omega / (2 * math.pi), rel=1e-13)
    assert round(row.fast_redistribution.freq_hz) == 14


def test_section4_quartic_roots_are_stable_and_delta_is_minus_max_real_part(leg):
    rows = cli.section4_rows(leg, 10.0, cli.SECTION4_GAINS)
    for row in rows:
        assert row.hurwitz
        assert row.delta == pytest.approx(-max(row.roots.real), rel=1e-15)
        # numpy on the same coefficients as an independent computation
        coeffs = hexapod.isotropic_quartic(leg, 10.0, row.k).coeffs
        assert -max(np.roots(coeffs).real) == pytest.approx(row.delta, rel=1e-10)


def test_reproduce_rejects_negative_sensor_damping_with_a_clear_error(capsys):
    assert cli.main(["reproduce", "--sensor-damping", "-1"]) == 2  # bad input
    assert "beta" in capsys.readouterr().err


def test_section4_full_48_root_model_has_the_isotropic_multiplicities_6_12_6(leg):
    # A = M L gives six equal mode masses: the full QEP (n = 24) must show exactly three
    # distinct frequencies with 6 slow, 12 redistribution and 6 fast pairs (hexapod.md §5.1-5.2)
    text = cli.section4_full_model_report(leg, 10.0, cli.SECTION4_GAINS)
    rows = [line for line in text.splitlines() if line.startswith("| ") and "yes" in line]
    assert len(rows) == 3
    for row in rows:
        cells = [c.strip() for c in row.strip("|").split("|")]
        assert cells[8] == "6/12/6"
        assert float(cells[4]) < 1e-10  # full roots vs quartics ∪ pairs, relative
        assert float(cells[2]) == pytest.approx(float(cells[3]), rel=1e-9)  # δ full vs quartics


def test_plot_transient_writes_the_figure_and_the_tikhonov_slope_is_about_minus_one(capsys, tmp_path):
    """`walker plot transient`: the PNG exists and the plotted 1/lambda convergence of the
    stiff family (2.1) to the forced slow model has a fitted slope near -1 (Tikhonov)."""
    from walker import plot

    out = tmp_path / "tr.png"
    assert cli.main(["plot", "transient", "--plot", str(out), "--t-end", "2"]) == 0
    assert out.exists() and out.stat().st_size > 10_000
    assert "Tikhonov error slope" in capsys.readouterr().out
    iso = hexapod.IsotropicModel(np.diag([10.0, 10.0, 10.0, 1.0, 1.5, 2.0]),
                                 cli.section4_feet(), hexapod.IsotropicLeg(
                                     m=16 / 6, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5))
    fig, res = plot.transient(iso, 160.0, (0.0, 0.0, -500.0), t_end=2.0, lambdas=(3, 10, 30, 100))
    assert plot.save(fig, tmp_path / "b.png").stat().st_size > 10_000
    assert -1.3 < res["slope"] < -0.7
    # the heave of the full model settles on the slow model's
    assert abs(res["q_full"][-1, 2] - res["q_slow"][-1, 2]) < 1e-3 * abs(res["q_slow"][-1, 2])


def test_cli_missing_dependency_exits_2_naming_what_to_install(monkeypatch, capsys):
    # an ImportError inside a command (a dependency missing from the environment) is bad
    # input with the install hint, never "internal error"
    from walker.cli import report  # `walker reproduce` runs report.cmd_reproduce

    def needs_pinocchio(args):
        raise ImportError("walker.urdf needs Pinocchio: pip install walker-dynamics[urdf]")

    def needs_scipy(args):
        raise ModuleNotFoundError("No module named 'scipy'")

    for fake, hint in ((needs_pinocchio, "pip install walker-dynamics[urdf]"),
                       (needs_scipy, "reinstall walker")):
        monkeypatch.setattr(report, "cmd_reproduce", fake)
        code = cli.main(["reproduce"])
        err = capsys.readouterr().err
        assert code == 2, err
        assert "missing dependency" in err and hint in err, err
        assert "internal error" not in err

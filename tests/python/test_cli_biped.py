"""`walker biped {gait,periodic,torques}` through walker.cli.main: JSON/CSV outputs against the
Python API called directly and closed forms of biped.md (§8 hip torque, (4.4)), PNG output,
and exit code 2 with the option or file key named for bad input."""
import csv
import io
import json
from pathlib import Path

import numpy as np
import pytest

from walker import biped, models
from walker.cli import main

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "models"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def run(capsys, *argv):
    code = main(["biped", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def run_json(capsys, *argv):
    code, out, err = run(capsys, *argv, "--json")
    assert code == 0, err
    return json.loads(out)


def decodable_png(path: Path) -> None:
    from matplotlib.image import imread

    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC
    img = imread(str(path))
    assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100


# ------------------------------------------------------------------ gait

def test_gait_json_equals_the_python_api_and_the_papers_parameters(capsys):
    doc = run_json(capsys, "gait", "--periods", "1", "--samples", "24")
    meta = doc["meta"]
    m = models.load("beletsky")
    p = m.parameters()
    assert (meta["n0"], meta["n1"], meta["K0"]) == (p.n0, p.n1, p.K0)
    assert (meta["n0"], meta["n1"], meta["K0"]) == pytest.approx((1.0, 1.0, 2.0), rel=1e-12)   # biped.md §14
    g = biped.find_periodic_gait(p.n0, p.n1, p.K0)
    assert abs(meta["ly0"] - g.ly0) <= 1e-12
    assert abs(meta["delta_phi_rad"] - g.delta_phi) <= 1e-12
    # (4.4): Δ0 = −VT/4 = −0.36 m
    assert meta["condition_4_4"] is True and meta["Delta0_m"] == pytest.approx(-1.2 * 1.2 / 4, rel=1e-15)
    # the 3-D feasibility, recomputed directly
    motion, track, _ = m.simulate(1.0, 24, g)
    f = m.feasibility(motion, track)
    assert meta["feasible"] is f["feasible"] is True
    rows = {r[0]: r for r in doc["rows"]}
    assert len(rows) == 4 and all(r[1] is True for r in doc["rows"])
    # rho = 0 and a uniform line: R = (0, 0, P) exactly (biped.md §5), so the friction margin is K·P
    fr = next(r for k, r in rows.items() if k.startswith("friction"))
    assert fr[3] == pytest.approx(0.5 * 70 * 9.81, rel=1e-12)
    assert fr[2] is None                                        # never violated (NaN -> null)


def test_gait_text_and_csv_outputs(capsys):
    code, out, _ = run(capsys, "gait", "--periods", "0.5")
    assert code == 0 and "friction cone (2.1)" in out and "n0: 1" in out
    code, out, _ = run(capsys, "gait", "--periods", "0.5", "--csv")
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == ["condition", "satisfied", "first_violation_s", "worst_margin", "worst_time_s"]
    assert len(rows) == 5


def test_gait_from_a_model_file_with_an_infeasible_offset_violates_reach(capsys, tmp_path):
    # Δ0 ≠ −VT/4: (4.4) fails and the body drifts; with short legs the reach condition fails
    t = (EXAMPLES / "beletsky_biped.toml").read_text()
    t = t.replace("# Delta0 = -0.3 ", "Delta0 = -0.1 ").replace("lengths = [0.6, 0.55]", "lengths = [0.5, 0.5]")
    f = tmp_path / "short.toml"
    f.write_text(t)
    doc = run_json(capsys, "gait", "--model", str(f), "--periods", "1")
    assert doc["meta"]["condition_4_4"] is False and doc["meta"]["Delta0_m"] == -0.1
    reach = next(r for r in doc["rows"] if r[0].startswith("reach"))
    assert reach[1] is False and reach[2] is not None and reach[3] < 0
    assert doc["meta"]["feasible"] is False


def test_gait_plot_writes_a_decodable_png(capsys, tmp_path):
    out = tmp_path / "gait.png"
    code, _, err = run(capsys, "gait", "--periods", "0.5", "--plot", str(out))
    assert code == 0 and "figure written" in err
    decodable_png(out)


# ------------------------------------------------------------------ periodic

def test_periodic_json_equals_find_periodic_gait_and_unit_floquet_multipliers(capsys):
    doc = run_json(capsys, "periodic")
    assert len(doc["rows"]) == 1
    r = dict(zip(doc["columns"], doc["rows"][0]))
    g = biped.find_periodic_gait(r["n0"], r["n1"], r["K0"], r["theta0"])
    assert abs(r["ly0"] - g.ly0) <= 1e-12 and abs(r["psi0"] - g.psi0) <= 1e-12
    assert abs(r["delta_phi"] - g.delta_phi) <= 1e-12
    assert r["iterations"] == g.iterations and r["residual"] < 1e-13
    # Φ(4) = E at the natural l_y⁰ (biped.md §10): every multiplier is 1
    for k in (1, 2, 3):
        assert abs(complex(r[f"mu{k}_re"], r[f"mu{k}_im"]) - 1) < 1e-10
    # the printed first approximation l_y⁰ ≈ −(2/315) n1² (§14) is close at n1 = 1
    assert doc["meta"]["ly0_first"] == pytest.approx(-2 / 315, rel=1e-15)
    assert abs(r["ly0"] - (-2 / 315)) < 0.05 * 2 / 315


def test_periodic_sweep_rows_per_value(capsys):
    doc = run_json(capsys, "periodic", "--n1", "0.5:2:4", "--n0", "1", "--K0", "2", "--theta0", "0")
    n1 = [row[doc["columns"].index("n1")] for row in doc["rows"]]
    np.testing.assert_allclose(n1, np.linspace(0.5, 2, 4), rtol=0, atol=0)
    for row in doc["rows"]:
        r = dict(zip(doc["columns"], row))
        assert abs(r["ly0"] - biped.find_periodic_gait(1.0, r["n1"], 2.0).ly0) <= 1e-12
    # |l_y⁰| grows with n1 (≈ (2/315) n1², §11)
    ly = [row[doc["columns"].index("ly0")] for row in doc["rows"]]
    assert all(a > b for a, b in zip(ly, ly[1:]))


def test_periodic_fixed_point_method_agrees_with_newton(capsys):
    a = run_json(capsys, "periodic", "--n1", "0.8", "--method", "fixed_point")
    b = run_json(capsys, "periodic", "--n1", "0.8")
    ia = a["columns"].index("ly0")
    assert abs(a["rows"][0][ia] - b["rows"][0][ia]) < 1e-10


def test_periodic_csv_and_plots(capsys, tmp_path):
    code, out, _ = run(capsys, "periodic", "--n1", "0.5,1", "--csv")
    rows = list(csv.reader(io.StringIO(out)))
    assert code == 0 and rows[0][:5] == ["n0", "n1", "K0", "theta0", "ly0"] and len(rows) == 3
    assert float(rows[2][1]) == 1.0
    for args, name in ((("--n1", "0.5:1:3"), "sweep.png"), ((), "single.png")):
        out = tmp_path / name
        code, _, err = run(capsys, "periodic", *args, "--plot", str(out))
        assert code == 0, err
        decodable_png(out)


# ------------------------------------------------------------------ torques

def test_torques_json_equals_leg_motion_and_the_hip_torque_closed_form(capsys):
    doc = run_json(capsys, "torques", "--samples", "24")
    m = models.load("beletsky")
    motion, track, times = m.simulate(1.0, 24, m.periodic_gait())
    cols = doc["columns"]
    data = np.array(doc["rows"], dtype=float)
    np.testing.assert_array_equal(data[:, 0], times)
    for j in range(2):
        lm = m.leg_motion(motion, track, j)
        got = data[:, [cols.index(f"leg{j}_hip_{c}") for c in "xyz"]]
        np.testing.assert_array_equal(got, lm["hip_torque"])
        knee = data[:, [cols.index(f"leg{j}_knee_{c}") for c in "xyz"]]
        np.testing.assert_array_equal(knee, lm["knee_torque"])
        assert doc["meta"]["max_abs_torque_Nm"][f"leg{j}_hip"] == np.linalg.norm(lm["hip_torque"], axis=1).max()
    # biped.md §8: u^0 = (r0 − r_ν) × (0, 0, P) on the support leg; the swing leg carries none
    P = 70 * 9.81
    loaded = data[:, cols.index("leg0_loaded")] == 1
    r0 = motion.r0[loaded]
    foot = track.footholds[motion.foothold[loaded, 0]]
    hip = np.cross(r0 - foot, [0, 0, P])
    np.testing.assert_allclose(data[loaded][:, [cols.index(f"leg0_hip_{c}") for c in "xyz"]], hip,
                               rtol=0, atol=1e-9 * P)
    assert np.all(data[~loaded][:, cols.index("leg0_hip_x")] == 0)
    # the largest hip torque: |(±VT/4, ±y0, .) × (0, 0, P)| = P·sqrt((VT/4)² + y0²) at touch-down
    assert doc["meta"]["max_abs_torque_Nm"]["leg0_hip"] == pytest.approx(P * np.hypot(0.36, 0.36), rel=1e-9)


def test_torques_text_summary_csv_and_plot(capsys, tmp_path):
    code, out, _ = run(capsys, "torques")
    assert code == 0 and "max_abs_torque_Nm" in out and "knee" in out
    code, out, _ = run(capsys, "torques", "--csv", "--samples", "8")
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0][:3] == ["t", "leg0_loaded", "leg0_hip_x"] and len(rows) == 1 + 9
    png = tmp_path / "torques.png"
    assert run(capsys, "torques", "--plot", str(png))[0] == 0
    decodable_png(png)


def test_three_link_legs_add_the_ankle_torque(capsys, tmp_path):
    t = (EXAMPLES / "beletsky_biped.toml").read_text().replace("lengths = [0.6, 0.55]", "lengths = [0.5, 0.45, 0.1]")
    f = tmp_path / "three.toml"
    f.write_text(t)
    doc = run_json(capsys, "torques", "--model", str(f), "--samples", "8")
    assert "leg1_ankle_z" in doc["columns"] and "leg1_ankle" in doc["meta"]["max_abs_torque_Nm"]


# ------------------------------------------------------------------ bad input (exit 2)

@pytest.mark.parametrize("argv, fragment", [
    (["gait", "--periods", "abc"], "--periods"),
    (["gait", "--periods", "-1"], "--periods"),
    (["gait", "--samples", "1"], "--samples"),
    (["periodic", "--n1", "1:2"], "--n1"),
    (["periodic", "--K0", "0"], "--K0"),
    (["periodic", "--n0", "-1"], "--n0"),
    (["periodic", "--theta0", "2"], "--theta0"),
    (["torques", "--plot", "x.gif"], "--plot"),
    (["gait", "--model", "nosuchmodel"], "nosuchmodel"),
    (["gait", "--model", "msu"], "--model"),
])
def test_bad_options_exit_2_naming_the_option(capsys, argv, fragment):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert fragment in err and "bad input" in err


def test_argparse_usage_errors_exit_2(capsys):
    code, _, err = run(capsys, "periodic", "--method", "bisection")
    assert code == 2 and "--method" in err


@pytest.mark.parametrize("edit, key", [
    (("mass = 70.0", ""), "body.mass"),                                  # missing key
    (("V = 1.2", 'V = "fast"'), "trajectory.V"),                         # wrong type
    (("inertia = [22.24908, 22.24908, 11.12454]", "inertia = [1.0, -1.0, 1.0]"), "body.inertia"),  # non-SPD
    (("friction = 0.5", "friction = 0.5\nfrction = 0.4"), "contact.frction"),   # unknown key
    (("[legs]", "[legs"), "(syntax)"),                                   # bad TOML
])
def test_bad_toml_exits_2_naming_the_key(capsys, tmp_path, edit, key):
    f = tmp_path / "bad.toml"
    f.write_text((EXAMPLES / "beletsky_biped.toml").read_text().replace(*edit))
    code, _, err = run(capsys, "gait", "--model", str(f))
    assert code == 2
    assert f"{f}: {key}:" in err


def test_asymmetric_body_is_bad_input_for_the_reduced_model(capsys, tmp_path):
    f = tmp_path / "asym.toml"
    f.write_text((EXAMPLES / "beletsky_biped.toml").read_text().replace(
        "inertia = [22.24908, 22.24908, 11.12454]", "inertia = [22.0, 20.0, 11.0]"))
    code, _, err = run(capsys, "periodic", "--model", str(f))
    assert code == 2 and "body.inertia" in err


def test_periodic_ly0_does_not_depend_on_theta0_invariant_spec_10(capsys):
    doc = run_json(capsys, "periodic", "--theta0=-0.2:0.2:3")
    ly = [r[doc["columns"].index("ly0")] for r in doc["rows"]]
    psi0 = [r[doc["columns"].index("psi0")] for r in doc["rows"]]
    assert max(ly) - min(ly) < 1e-10
    # sin ψ0 = (n_x/n_y) tan θ0 is odd in θ0, and θ0 = 0 gives ψ0 = 0
    assert abs(psi0[0] + psi0[2]) < 1e-10 and abs(psi0[1]) < 1e-12 and abs(psi0[0]) > 1e-4


def test_periodic_sweep_keeps_failed_points_as_rows_and_a_single_failure_exits_1(capsys):
    # at n0 = 1, n1 = 20.5 the axis passes the Euler-angle pole θ = ±π/2 (NumericalError)
    code, out, err = run(capsys, "periodic", "--n0", "1", "--n1", "1,20.5", "--json")
    assert code == 0 and "1 of 2 points failed" in err
    doc = json.loads(out)
    status = [r[-1] for r in doc["rows"]]
    assert status[0] == "ok" and status[1].startswith("failed: ") and "π/2" in status[1]
    assert doc["rows"][1][doc["columns"].index("ly0")] is None
    assert doc["meta"]["failed"] == 1
    code, _, err = run(capsys, "periodic", "--n0", "1", "--n1", "20.5")
    assert code == 1 and "computation failed" in err

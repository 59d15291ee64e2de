"""walker.models: TOML model files. The example files against independent constructions
(walker.hexapod.msu_hexapod() from C++, IsotropicModel (3.1), the paper's n0 = n1 = 1, K0 = 2),
dumps/loads round trips, the §10 link of the biped's initial state, and every class of bad
input naming its key."""
from pathlib import Path

import numpy as np
import pytest

import walker
from walker import biped, hexapod, models

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "models"
FILES = {"msu_hexapod.toml": models.HexapodFile, "msu_tripod.toml": models.HexapodFile,
         "beletsky_biped.toml": models.BipedFile, "matrix_example.toml": models.MatrixFile}


def text(name):
    return (EXAMPLES / name).read_text()


def assert_same_model(a, b, tol=0.0):
    """Equal (M, D, K) of two small-motion models at several gains, and equal leg data."""
    assert a.num_legs == b.num_legs
    for k in (0.0, 40.0, 240.0):
        for x, y in zip(a.matrices(k), b.matrices(k)):
            np.testing.assert_allclose(x, y, rtol=tol, atol=tol * max(1.0, np.abs(y).max()))
    for la, lb in zip(a.legs, b.legs):
        for name in ("A", "A0", "A_star", "B", "B0", "C", "G"):
            np.testing.assert_allclose(getattr(la, name), getattr(lb, name), rtol=tol, atol=0)


def bad(text_, key, fragment=""):
    with pytest.raises(models.ModelFileError) as e:
        models.loads(text_, "bad.toml")
    assert e.value.key == key, str(e.value)
    assert e.value.file == "bad.toml"
    assert str(e.value).startswith(f"bad.toml: {key}: ")
    assert fragment in e.value.reason, str(e.value)
    return e.value


# ------------------------------------------------------------------ the examples

@pytest.mark.parametrize("name", sorted(FILES))
def test_every_example_file_loads_as_its_kind(name):
    m = models.load(EXAMPLES / name)
    assert isinstance(m, FILES[name])
    assert m.source == str(EXAMPLES / name)
    if isinstance(m, models.BipedFile):
        assert m.parameters().n0 > 0
    else:
        assert m.small_motion_model().num_legs == (3 if "tripod" in name or "matrix" in name else 6)


def test_builtin_msu_equals_the_file_and_cxx_msu_hexapod_exactly():
    f = models.load(EXAMPLES / "msu_hexapod.toml")
    b = models.load("msu")
    assert f.stance_legs is None and b.stance_legs is None
    assert (f.reach, f.depth) == (b.reach, b.depth) == models.MSU_STANCE
    # the §7 table written in TOML against the C++ msu_hexapod(): identical plain data ...
    assert f.machine.__getstate__()[4:] == hexapod.msu_hexapod().__getstate__()[4:]
    for x, y in zip(f.machine.__getstate__()[:3], hexapod.msu_hexapod().__getstate__()[:3]):
        np.testing.assert_array_equal(x, y)
    # ... and identical small-motion matrices
    assert_same_model(f.small_motion_model(), b.small_motion_model())
    direct = hexapod.build_model(hexapod.msu_hexapod(), 0.162, 0.15)["model"]
    assert_same_model(f.small_motion_model(), direct)


def test_builtin_msu_tripod_equals_the_file_and_build_model_on_legs_0_3_4():
    f = models.load(EXAMPLES / "msu_tripod.toml")
    b = models.load("msu-tripod")
    assert f.stance_legs == b.stance_legs == [0, 3, 4]
    assert_same_model(f.small_motion_model(), b.small_motion_model())
    direct = hexapod.build_model(hexapod.msu_hexapod(), 0.162, 0.15, [0, 3, 4])["model"]
    assert_same_model(f.small_motion_model(), direct)
    assert f.small_motion_model().num_legs == 3


def test_builtin_beletsky_equals_the_file_and_has_the_papers_n0_n1_K0():
    f, b = models.load(EXAMPLES / "beletsky_biped.toml"), models.load("beletsky")
    for name in ("V", "T", "z0", "x0", "y0", "double_support", "leg_lengths", "friction", "theta0"):
        assert getattr(f, name) == pytest.approx(getattr(b, name), rel=1e-12), name
    for name in ("Delta0", "knee", "require_push", "transfer", "normal", "reference"):
        assert getattr(f, name) == getattr(b, name), name
    np.testing.assert_allclose(f.body.inertia, b.body.inertia, rtol=1e-12)
    assert f.body.mass == b.body.mass and f.body.g == b.body.g
    # the paper's Figs. 4, 5 (biped.md §14): n0 = n1 = 1, K0 = 2
    for m in (f, b):
        p = m.parameters()
        assert (p.n0, p.n1, p.K0) == pytest.approx((1.0, 1.0, 2.0), rel=1e-12)
        assert m.offset == pytest.approx(-m.V * m.T / 4, rel=1e-15)   # (4.4)


def test_matrix_example_equals_isotropic_model_3_1_independent_construction():
    m = models.load(EXAMPLES / "matrix_example.toml").small_motion_model()
    leg = hexapod.IsotropicLeg(m=0.5, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
    feet = [[0.4, 0.0, -0.2], [-0.2, 0.3464, -0.2], [-0.2, -0.3464, -0.2]]
    iso = hexapod.IsotropicModel(np.diag([10.0, 10, 10, 0.5, 0.8, 1.0]), feet, leg).to_small_motion_model()
    assert_same_model(m, iso, tol=1e-15)
    np.testing.assert_array_equal(m.A, np.diag([10.0, 10, 10, 0.5, 0.8, 1.0]))


def test_hexapod_file_small_motion_model_is_build_model_of_its_fields():
    f = models.load("msu")
    assert_same_model(f.small_motion_model(),
                      hexapod.build_model(f.machine, f.reach, f.depth, f.stance_legs)["model"])


@pytest.mark.parametrize("name", sorted(FILES))
def test_dumps_loads_round_trip_gives_the_same_model(name):
    a = models.load(EXAMPLES / name)
    b = models.loads(models.dumps(a), "round-trip")
    assert type(a) is type(b) and a.name == b.name
    if isinstance(a, models.BipedFile):
        np.testing.assert_array_equal(a.body.inertia, b.body.inertia)
        for k in ("V", "T", "z0", "x0", "y0", "Delta0", "leg_lengths", "friction", "normal", "theta0"):
            assert getattr(a, k) == getattr(b, k)
    else:
        assert_same_model(a.small_motion_model(), b.small_motion_model())
        if isinstance(a, models.HexapodFile):
            assert (a.reach, a.depth, a.stance_legs) == (b.reach, b.depth, b.stance_legs)
            assert a.machine.tripod == b.machine.tripod and a.machine.knee == b.machine.knee
            assert a.machine.length_unit == b.machine.length_unit


def test_file_values_round_trip_into_the_machine():
    t = text("msu_hexapod.toml").replace("tau = 0.6 ", "tau = 0.25 ").replace('knee = "up"', 'knee = "down"')
    t = t.replace("[[legs]]\nsuspension = [0.0, 0.105, 0.0]",
                  "[[legs]]\nsuspension = [0.0, 0.105, 0.0]\nl1 = 0.11\ngamma0 = 0.9")
    m = models.loads(t).machine
    assert m.sensor_tau == 0.25 and m.knee == "down"
    assert m.legs[2].l1 == 0.11 and m.legs[2].gamma0 == 0.9          # per-leg overrides
    assert m.legs[3].l1 == 0.1 and m.legs[3].gamma0 == 0.82          # the shared values
    assert [l.side for l in m.legs] == [1, -1, 1, -1, 1, -1]          # sign of y (§6.1)
    assert m.length_unit == pytest.approx(0.075 + 0.1 + 0.7 / 2, rel=1e-15)  # l_d (§6.4)
    assert list(m.legs[1].gear) == [1000.0, 2000.0, 1500.0]


def test_biped_initial_state_follows_the_reduced_solution_link_spec_10():
    m = models.load("beletsky")
    gait = m.periodic_gait()
    motion, track, times = m.simulate(1.0, 24, gait, rtol=1e-12, atol=1e-14)
    r = biped.integrate_reduced(gait.params, gait.theta0, gait.psi0, gait.phi0, times / (m.T / 4))
    assert np.max(np.abs(motion.theta - r.theta)) < 1e-8
    assert np.max(np.abs(motion.psi - r.psi)) < 1e-8
    # the natural solution is 4-periodic in tau: back at the start after one period T
    assert abs(motion.theta[-1] - motion.theta[0]) < 1e-8 and abs(motion.psi[-1] - motion.psi[0]) < 1e-8


# ------------------------------------------------------------------ bad input

def test_model_file_error_is_an_invalid_argument_and_value_error():
    e = bad(text("msu_hexapod.toml").replace("mass = 4.0 ", ""), "body.mass", "missing key")
    assert isinstance(e, walker.InvalidArgumentError) and isinstance(e, ValueError)


def test_missing_keys_are_named():
    bad(text("msu_hexapod.toml").replace("tau = 0.6 ", "# "), "sensors.tau", "missing key")
    bad(text("msu_hexapod.toml").replace("l2 = 0.174", ""), "legs[0].l2", "leg_defaults.l2")
    bad(text("beletsky_biped.toml").replace("friction = 0.5", ""), "contact.friction", "missing key")
    bad(text("matrix_example.toml").replace("G = [1.5e5, 1.5e5, 1.5e5]", ""), "legs[0].G", "missing")
    bad("name = 'x'\n", "kind", "missing key")
    bad(text("msu_hexapod.toml").replace("[stance]", "[stanse]"), "stanse", "unknown key")


def test_unknown_keys_are_errors_with_a_suggestion():
    e = bad(text("msu_hexapod.toml").replace("mass = 4.0 ", "mas = 4.0 "), "body.mas", "unknown key")
    assert "did you mean 'mass'" in e.reason
    bad(text("msu_hexapod.toml").replace("l1 = 0.1\n", "l1 = 0.1\nl3 = 0.2\n"), "leg_defaults.l3", "unknown key")
    bad(text("beletsky_biped.toml").replace("V = 1.2", "V = 1.2\nspeed = 1.0"), "trajectory.speed", "unknown key")
    # a section of another kind is unknown too (not silently ignored)
    bad(text("matrix_example.toml") + "\n[sensors]\ntau = 1.0\n", "sensors", "unknown key")
    bad(text("msu_hexapod.toml").replace("[drives]", "[drives]\nstiffness = 3"), "drives.stiffness", "unknown")
    bad(text("msu_hexapod.toml").replace("M3 = 0.7", "M3 = 0.7\ngamma0 = 1.0"), "leg_defaults.gamma0", "[drives]")


def test_wrong_types_are_named():
    bad(text("msu_hexapod.toml").replace("mass = 4.0 ", 'mass = "4" '), "body.mass", "must be a number")
    bad(text("msu_hexapod.toml").replace("mass = 4.0 ", "mass = true "), "body.mass", "boolean")
    bad(text("msu_hexapod.toml").replace('model = "shank"', 'model = "spring"'), "sensors.model", "'shank'")
    bad(text("msu_hexapod.toml").replace("tripod = [0, 3, 4]", "tripod = [0, 3.0, 4]"), "stance.tripod[1]",
        "integer")
    bad(text("beletsky_biped.toml").replace("require_push = true", "require_push = 1"), "contact.require_push",
        "true or false")
    bad('kind = "biped"\nbody = 3\n', "body", "must be a table")
    bad('kind = "matrix"\n[body]\nA = [10.0, 10.0, 10.0, 0.5, 0.8, 1.0]\n[legs]\nr = 1\n', "legs",
        "array of tables")
    bad("kind = 'tripod'\n", "kind", "'physical_hexapod'")


def test_non_finite_and_out_of_range_numbers_are_named():
    bad(text("msu_hexapod.toml").replace("tau = 0.6 ", "tau = nan "), "sensors.tau", "finite")
    bad(text("msu_hexapod.toml").replace("tau = 0.6 ", "tau = -0.6 "), "sensors.tau", "> 0")
    bad(text("msu_hexapod.toml").replace("com = [0.0, 0.0, 0.05]", "com = [0.0, inf, 0.05]"), "body.com[1]",
        "finite")
    bad(text("msu_hexapod.toml").replace("[[legs]]\nsuspension = [0.0, 0.105, 0.0]",
                                         "[[legs]]\nsuspension = [0.0, 0.105, 0.0]\nl1 = -0.1"), "legs[2].l1", "> 0")
    bad(text("msu_hexapod.toml").replace("gear = [1000.0, 2000.0, 1500.0]", "gear = [1000.0, 0.0, 1500.0]"),
        "drives.gear[1]", "> 0")
    bad(text("msu_hexapod.toml").replace("legs = [0, 1, 2, 3, 4, 5]", "x").replace(
        "# x", "legs = [0, 1, 9]"), "stance.legs[2]", "out of range")


def test_wrong_shapes_are_named():
    bad(text("msu_hexapod.toml").replace("inertia = [0.02, 0.16, 0.18]", "inertia = [0.02, 0.16]"),
        "body.inertia", "must have 3 entries")
    bad(text("matrix_example.toml").replace("A = [10.0, 10.0, 10.0, 0.5, 0.8, 1.0]",
                                            "A = [[1.0, 0.0], [0.0, 1.0]]"), "body.A", "6x6")
    bad(text("matrix_example.toml").replace("[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]", "[0.0, 0.0, 0.0, 0.0, 0.0]]"),
        "leg_defaults.A_star", "3x6")
    bad(text("beletsky_biped.toml").replace("lengths = [0.6, 0.55]", "lengths = [0.6]"), "legs.lengths", "2")


def test_non_spd_matrices_are_rejected_where_spd_is_required():
    bad(text("msu_hexapod.toml").replace("inertia = [0.02, 0.16, 0.18]", "inertia = [0.02, -0.16, 0.18]"),
        "body.inertia", "positive definite")
    bad(text("msu_hexapod.toml").replace("inertia = [0.02, 0.16, 0.18]",
                                         "inertia = [[0.02, 0.1, 0], [0, 0.16, 0], [0, 0, 0.18]]"),
        "body.inertia", "symmetric")
    bad(text("matrix_example.toml").replace("A = [10.0, 10.0, 10.0, 0.5, 0.8, 1.0]",
                                            "A = [10.0, 10.0, 10.0, 0.5, 0.0, 1.0]"), "body.A", "positive definite")
    bad(text("beletsky_biped.toml").replace("inertia = [22.24908, 22.24908, 11.12454]",
                                            "inertia = [22.24908, 22.24908, -1.0]"), "body.inertia", "definite")
    bad(text("matrix_example.toml").replace("C = [5e4, 5e4, 5e4]", "C = [5e4, 0.0, 5e4]"), "leg_defaults.C",
        "positive definite")
    bad(text("matrix_example.toml").replace("r = [0.4, 0.0, -0.2]", "r = [0.4, 0.0, -0.2]\nA = [0.5, -0.5, 0.5]"),
        "legs[0].A", "semidefinite")


def test_unreachable_and_singular_stances_are_named():
    e = bad(text("msu_hexapod.toml").replace("reach = 0.162", "reach = 0.5"), "stance.reach", "unreachable")
    assert "d_out" in e.reason
    bad(text("msu_hexapod.toml").replace("reach = 0.162", "reach = 0.0"), "stance.reach", "> 0")
    # collinear feet: the library's rank check, re-raised naming the legs
    t = text("matrix_example.toml").replace("[-0.2, 0.3464, -0.2]", "[0.2, 0.0, -0.2]").replace(
        "[-0.2, -0.3464, -0.2]", "[0.0, 0.0, -0.2]")
    bad(t, "legs", "collinear")


def test_library_errors_are_reraised_naming_the_key():
    bad(text("beletsky_biped.toml").replace("double_support = 0.0", "double_support = 0.7"),
        "track.double_support", "step")
    bad(text("matrix_example.toml").replace("r = [0.4, 0.0, -0.2]", "r = [0.4, 0.0, -0.2]\nL = [[0.0]]"),
        "legs[0].r", "exactly one")


def test_bad_toml_syntax_reports_line_and_column():
    t = text("msu_hexapod.toml")
    line = t[:t.index("mass = 4.0 ")].count("\n") + 1
    e = bad(t.replace("mass = 4.0 ", "mass = = 4.0 "), "(syntax)", f"line {line}")
    assert "column" in e.reason


def test_unknown_builtin_or_missing_file():
    with pytest.raises(models.ModelFileError, match="no such file.*msu, msu-tripod, beletsky"):
        models.load("msuu")
    assert set(models.BUILTIN) == {"msu", "msu-tripod", "beletsky"}


def test_biped_reduced_model_needs_a_symmetric_body():
    t = text("beletsky_biped.toml").replace("inertia = [22.24908, 22.24908, 11.12454]", "inertia = [22.0, 20.0, 11.0]")
    m = models.loads(t, "asym.toml")     # a valid 3-D body ...
    with pytest.raises(models.ModelFileError) as e:
        m.parameters()                   # ... but (4.7) needs I = diag(A, A, C)
    assert e.value.key == "body.inertia" and "diag(A, A, C)" in e.value.reason

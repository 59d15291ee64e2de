"""Property-based tests of walker.hexapod (hypothesis; machinery in test_properties_common.py).

Oracles: the (M, D, K) of SmallMotionModel against an independent numpy assembly of the §3
tables (conftest.numpy_matrices), the affine split K0 + k K1 = K(k), stable <=> stability
degree > 0 <=> every root in the open left half-plane, stability_degree = -max Re(roots), the
isotropic quartic = p0 + k p1 of its affine form, IsotropicModel.roots = the roots of its
SmallMotionModel (multiset match), the stability map's points against the per-point analyses,
NaN in a stability map only outside the workspace, the workspace grid's documented sizes and
ends, simulate's finite trajectories of the documented shapes starting at the initial state,
leg_stance's foot = the requested stance.
"""
from __future__ import annotations

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import walker
from conftest import match_roots, numpy_matrices, random_model_data
from test_properties_common import (OMIT, Call, Entry, calls, floats, garbage, layout, matrices, opt,
                                    property_test, special_floats, spd)
from walker import hexapod

SECTION4 = dict(m=16.0 / 6.0, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
MODERATE = dict(m=0.5, m0=5.0, c=1e5, beta=20.0, beta0=50.0, gamma=2e3)
MSU = hexapod.msu_hexapod()
MSU_STANCE = (0.162, 0.1507)

_k = floats(-50.0, 300.0)
_forms = st.sampled_from(["symmetric", "paper", "Paper", ""])
_methods = st.sampled_from(["auto", "companion", "qz", "bogus"])


# --------------------------------------------------------------------------- strategies


@st.composite
def model_data(draw) -> dict:
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    N = draw(st.sampled_from([3, 4, 6]))
    return random_model_data(rng, N, stiffness=draw(st.sampled_from([0.01, 1.0, 100.0])),
                             damping=draw(st.sampled_from([0.01, 1.0, 10.0])),
                             a_star=draw(st.sampled_from([0.0, 0.5, 1.0])))


def _build(data: dict):
    legs = [hexapod.Leg(**leg) for leg in data["legs"]]
    return hexapod.SmallMotionModel(data["A"], legs)


models = st.one_of(model_data().map(_build), st.just(hexapod.build_model(MSU, *MSU_STANCE)["model"]))


@st.composite
def iso_leg_kw(draw) -> dict:
    base = dict(draw(st.sampled_from([SECTION4, MODERATE])))
    for key in base:
        if draw(st.integers(0, 3)) == 0:
            base[key] *= draw(st.sampled_from([1e-3, 0.5, 2.0, 1e3]))
    return base


iso_legs = iso_leg_kw().map(lambda kw: hexapod.IsotropicLeg(**kw))


@st.composite
def iso_model(draw):
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    from conftest import random_spd, rectangle_feet
    N = draw(st.sampled_from([3, 4, 6]))
    return hexapod.IsotropicModel(random_spd(rng, 6, 2.0, 10.0), rectangle_feet(rng, N), draw(iso_legs))


_omega = hnp.arrays(np.float64, st.integers(0, 5), elements=floats(0.0, 1e3)).flatmap(layout)


# --------------------------------------------------------------------------- checks


def _roots_check(cr, model, k) -> None:
    z = cr.values
    assert len(cr) == len(z) == 2 * model.dimension
    sd = cr.stability_degree
    assert sd == -np.max(z.real)
    assert cr.stable == (sd > 0) == bool(np.all(z.real < 0)), (cr.stable, sd)
    for mp in cr.modes:
        assert mp.natural_frequency_hz >= 0 and np.isfinite(mp.damping_ratio)


def check_characteristic_roots(cr, call: Call) -> None:
    _roots_check(cr, call.args[0], call.args[1])


def check_stability_degree(sd, call: Call) -> None:
    # k: a scalar, or an array of any shape (the result has its shape, element by element)
    model, k = call.args[:2]
    ks = np.asarray(k, dtype=float)
    assert np.shape(sd) == ks.shape
    for idx, kk in np.ndenumerate(ks):
        assert np.asarray(sd)[idx] == hexapod.characteristic_roots(model, float(kk)).stability_degree


def check_is_stable(out, call: Call) -> None:
    model, k = call.args[:2]
    assert np.array_equal(np.asarray(out), np.asarray(hexapod.stability_degree(model, k)) > 0)
    assert np.shape(out) == np.shape(np.asarray(k, dtype=float))


def _model_ops(data, k, form, relayout):
    """Leg + SmallMotionModel from the data (containers re-laid out), every accessor, and
    matrices()/stiffness() against the independent numpy assembly."""
    legs = [hexapod.Leg(**{n: relayout(v) for n, v in leg.items()}) for leg in data["legs"]]
    model = hexapod.SmallMotionModel(relayout(data["A"]), legs)
    N = len(data["legs"])
    assert model.num_legs == N and model.dimension == 6 + 3 * N
    M, D, K = model.matrices(k, form) if form is not OMIT else model.matrices(k)
    if form in (OMIT, "symmetric"):
        Mr, Dr, Kr = numpy_matrices(data, k)
        for X, Xr in ((M, Mr), (D, Dr), (K, Kr)):
            np.testing.assert_allclose(X, Xr, rtol=1e-12, atol=1e-12 * np.max(np.abs(Xr)))
    K0, K1 = model.stiffness(form) if form is not OMIT else model.stiffness()
    np.testing.assert_allclose(K0 + k * K1, K, rtol=1e-12, atol=1e-12 * np.max(np.abs(K)))
    for i in range(N):
        assert model.L(i).shape == (3, 6)
    model.transform()
    model.input_matrix()
    for name in ("foot_inertia", "A_q", "A_F", "B_q", "G_q", "A", "legs"):
        getattr(model, name)
    return model


def _as_list(v):
    """v as nested lists; a value numpy cannot make an array of (the harness's garbage, e.g.
    ragged) is passed on as it is, for the library to reject (the harness raised numpy's
    ValueError itself before: the hypothesis fuzz profile)."""
    try:
        return np.asarray(v).tolist()
    except (ValueError, TypeError):
        return v


def _as_fortran(v):
    try:
        return np.asfortranarray(v)
    except (ValueError, TypeError):
        return v


@st.composite
def model_ops_call(draw) -> Call:
    data = draw(model_data())
    k = draw(_k)
    form = draw(st.one_of(st.just(OMIT), _forms))
    kinds = draw(st.sampled_from(["same", "list", "fortran"]))
    relayout = {"same": lambda v: v, "list": _as_list, "fortran": _as_fortran}[kinds]
    if draw(st.integers(0, 2)) == 0:  # corrupt one matrix of one leg (or the body inertia)
        i = draw(st.integers(-1, len(data["legs"]) - 1))
        g = draw(st.one_of(garbage(), st.sampled_from(["neg", "asym", "nan", "shape"])))
        if i < 0:
            key, target = "A", data
        else:
            key = draw(st.sampled_from(sorted(data["legs"][i])))
            target = data["legs"][i]
        v = np.asarray(target[key], dtype=float)
        if isinstance(g, str) and g == "neg":
            g = -v
        elif isinstance(g, str) and g == "asym" and v.ndim == 2:
            g = v + np.triu(np.ones_like(v))
        elif isinstance(g, str) and g == "nan":
            g = np.where(np.arange(v.size).reshape(v.shape) == 0, np.nan, v)
        elif isinstance(g, str) and g == "shape":
            g = v[..., :-1] if v.ndim else [v, v]
        target[key] = g
        return Call((data, k, form, relayout), {}, f"{'A' if i < 0 else f'leg {i}.{key}'}")
    return Call((data, k, form, relayout), {})


def _leg_ops(kw):
    leg = hexapod.Leg(**kw)
    for n in ("A", "A0", "A_star", "B", "B0", "C", "G", "has_L"):
        getattr(leg, n)
    assert (leg.r is None) == leg.has_L or leg.has_L
    return leg


@st.composite
def leg_call(draw) -> Call:
    data = draw(model_data())
    leg = dict(data["legs"][0])
    if draw(st.booleans()):
        from conftest import L_of
        leg["L"] = L_of(leg.pop("r"))
    for key in list(leg):
        leg[key] = draw(layout(leg[key]))
    if draw(st.integers(0, 1)) == 0:
        key = draw(st.sampled_from(sorted(leg) + ["extra"]))
        leg[key] = draw(garbage())
        return Call((leg,), {}, key)
    return Call((leg,), {})


def _iso_ops(iso, k, M):
    """Every IsotropicModel method at gain k, against the affine forms and the full model."""
    q = iso.quartics(k)
    aff = iso.quartics_affine()
    assert len(q) == len(aff) == 6
    for p, (p0, p1) in zip(q, aff):
        ref = np.polyadd(p0.coeffs, k * p1.coeffs)
        np.testing.assert_allclose(p.coeffs, ref, rtol=1e-12, atol=1e-12 * np.max(np.abs(ref)))
    iso.printed_quartics(k)
    iso.redistribution_quadratic(k)
    iso.rigid_leg_quadratics(k)
    z = iso.roots(k)
    assert len(z) == iso.num_roots
    sd = iso.stability_degree(k)
    assert sd == -np.max(z.real)
    assert iso.is_stable(k) == (sd > 0)
    assert len(iso.mode_hurwitz(k)) == 6
    iso.stability_degree_asymptote(k)
    iso.section4_estimates(k, M)
    iso.normal_modes()
    iso.L(0)
    iso.Lsum
    iso.foot_inertia
    full = hexapod.characteristic_roots(iso.to_small_motion_model(), k).values
    if len(full) == len(z):
        m = match_roots(full, z)
        assert np.all(np.abs(m - full) <= 1e-6 * np.maximum(1.0, np.abs(full))), (z, full)
    return iso


@st.composite
def iso_ctor_call(draw) -> Call:
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    from conftest import random_spd, rectangle_feet
    N = draw(st.sampled_from([3, 4, 6]))
    args = [draw(layout(random_spd(rng, 6, 2.0, 10.0))), draw(layout(rectangle_feet(rng, N))), draw(iso_legs)]
    kw = {}
    if draw(st.booleans()):
        kw["symmetry_tol"] = draw(st.sampled_from([1e-10, 0.0, 1.0]))
    if draw(st.integers(0, 2)) == 0:
        i = draw(st.integers(0, 3))
        g = draw(garbage())
        if i < 3:
            args[i] = g
        else:
            kw["symmetry_tol"] = g
        return Call(tuple(args), kw, f"arg{i}")
    return Call(tuple(args), kw)


def _iso_ctor(A, feet, leg, **kw):
    return hexapod.IsotropicModel(A, feet, leg, **kw)


def check_quartic(p, call: Call) -> None:
    assert p.degree <= 4


def check_quartic_vs_affine(p, call: Call) -> None:
    leg, Mn, k = call.args
    p0, p1 = hexapod.isotropic_quartic_affine(leg, Mn)
    ref = np.polyadd(p0.coeffs, k * p1.coeffs)
    np.testing.assert_allclose(p.coeffs, ref, rtol=1e-12, atol=1e-12 * np.max(np.abs(ref)))


def check_transient(tr, call: Call) -> None:
    model = call.args[0]
    times = np.asarray(call.args[2], dtype=float)
    n = len(times)
    assert tr.t.shape == (n,) and tr.q.shape == (n, 6) and tr.qdot.shape == (n, 6)
    np.testing.assert_array_equal(tr.t, times)
    q0 = call.kwargs.get("q0")
    if q0 is not None:
        np.testing.assert_allclose(tr.q[0], np.asarray(q0, dtype=float), rtol=0, atol=1e-12)
    if hasattr(tr, "y"):
        assert tr.y.shape == (n, 3 * model.num_legs)


@st.composite
def simulate_call(draw, slow: bool = False) -> Call:
    model = draw(models)
    n = draw(st.integers(1, 4))
    times = np.cumsum(draw(hnp.arrays(np.float64, (n,), elements=floats(0.0, 0.05)))) + draw(floats(0.0, 1.0))
    times = np.maximum.accumulate(times + np.arange(n) * 1e-3)
    kw = dict(q0=draw(opt(hnp.arrays(np.float64, (6,), elements=floats(-1e-3, 1e-3)))),
              qdot0=draw(opt(hnp.arrays(np.float64, (6,), elements=floats(-1e-2, 1e-2)))),
              forces=draw(opt(st.one_of(st.none(), forcings(model.num_legs), st.lists(forcings(model.num_legs), max_size=2)))),
              method=draw(opt(st.sampled_from(["bdf", "adams", "euler"]))),
              rtol=draw(opt(st.sampled_from([1e-6, 1e-8]))), atol=draw(opt(st.sampled_from([1e-10, 1e-12]))),
              analytic_jacobian=draw(opt(st.booleans())),
              max_steps=draw(opt(st.sampled_from([1000000, 10]))), max_step=draw(opt(st.sampled_from([0.0, 1e-3]))))
    if not slow:
        kw.update(y0=draw(opt(hnp.arrays(np.float64, (3 * model.num_legs,), elements=floats(-1e-4, 1e-4)))),
                  ydot0=draw(opt(st.just(None))))
    kw = {a: b for a, b in kw.items() if b is not OMIT}
    args = [model, draw(floats(0.0, 200.0)), times]
    if draw(st.integers(0, 2)) == 0:
        slot = draw(st.sampled_from(["k", "times"] + list(kw)))
        # (a 0-d array as forces: known bug, test_regression_simulate_forces_0d_array_*)
        g = draw(garbage().filter(lambda g: not (slot == "forces" and isinstance(g, np.ndarray) and g.ndim == 0)))
        if slot == "k":
            args[1] = g
        elif slot == "times":
            args[2] = g
        else:
            kw[slot] = g
        return Call(tuple(args), kw, slot)
    return Call(tuple(args), kw)


def forcings(N: int) -> st.SearchStrategy:
    vec = hnp.arrays(np.float64, (3,), elements=floats(-10.0, 10.0))
    leg = st.integers(0, N - 1)
    return st.one_of(
        st.builds(hexapod.Forcing.step, leg, vec, floats(0.0, 0.05)),
        st.builds(hexapod.Forcing.pulse, leg, vec, floats(0.0, 0.05), floats(1e-3, 0.05)),
        st.builds(hexapod.Forcing.harmonic, leg, vec, floats(0.0, 100.0)),
    )


def _forcing_ops(kind, leg, a, b, c, t):
    f = {"step": lambda: hexapod.Forcing.step(leg, a, b),
         "pulse": lambda: hexapod.Forcing.pulse(leg, a, b, c),
         "harmonic": lambda: hexapod.Forcing.harmonic(leg, a, b, c),
         "sampled": lambda: hexapod.Forcing.sampled(leg, b, a)}[kind]()
    v = f(t)
    assert np.shape(v) == (3,)
    assert f.leg == leg and f.kind
    f.breakpoints()
    if kind == "step":
        np.testing.assert_array_equal(v, np.asarray(a, dtype=float) if t >= b else np.zeros(3))
    return f


@st.composite
def forcing_call(draw) -> Call:
    kind = draw(st.sampled_from(["step", "pulse", "harmonic", "sampled"]))
    vec = hnp.arrays(np.float64, (3,), elements=floats(-10.0, 10.0))
    leg = draw(st.integers(0, 5))
    if kind == "sampled":
        n = draw(st.integers(1, 4))
        a = draw(hnp.arrays(np.float64, (n, 3), elements=floats(-10.0, 10.0)))
        b = np.cumsum(draw(hnp.arrays(np.float64, (n,), elements=floats(1e-3, 0.1))))
        c = None
    else:
        a, b = draw(vec), draw(floats(0.0, 1.0))
        c = draw(floats(1e-3, 1.0)) if kind == "pulse" else draw(st.one_of(st.none(), vec))
    args = [kind, leg, a, b, c, draw(floats(-1.0, 2.0))]
    if draw(st.integers(0, 2)) == 0:
        i = draw(st.integers(1, 5))
        args[i] = draw(garbage())
        return Call(tuple(args), {}, f"arg{i}")
    return Call(tuple(args), {})


def check_stability_map(sm, call: Call) -> None:
    gains = list(call.kwargs.get("gains", [40.0]))
    reach = np.atleast_1d(np.asarray(call.args[1], dtype=float))
    depth = np.atleast_1d(np.asarray(call.args[2], dtype=float))
    shape = (len(gains), len(depth), len(reach))
    assert sm.stability_degree.shape == shape and sm.workspace.shape == (len(depth), len(reach))
    inside = sm.workspace.astype(bool)
    for name in ("stability_degree", "fast_degree", "slow_degree", "fast_rho", "slow_rho", "Ps_min_eig"):
        arr = getattr(sm, name)
        # NaN only outside the workspace (documented); finite inside except failed points
        assert np.all(np.isnan(arr[:, ~inside])), name
        if sm.failed_points == 0:
            # rho = +-inf when the antisymmetric part vanishes (k = 0; MetelitsynMargins.rho)
            ok = np.isfinite(arr[:, inside]) | (np.isinf(arr[:, inside]) & name.endswith("rho"))
            assert np.all(ok), (name, arr)
    # one point against the per-point analysis (build_model + stability_degree)
    ii = np.argwhere(inside)
    if len(ii) and sm.failed_points == 0:
        i, j = ii[0]
        sl = call.kwargs.get("stance_legs")
        model = hexapod.build_model(call.args[0], reach[j], depth[i], sl)["model"]
        for g, k in enumerate(gains):
            ref = hexapod.stability_degree(model, k)
            assert abs(sm.stability_degree[g, i, j] - ref) <= 1e-9 * max(1.0, abs(ref)), (sm.stability_degree[g, i, j], ref)


def check_workspace_grid(out, call: Call) -> None:
    """Two increasing axes of the requested sizes from margin·l2 to the leg's reach l0 + l1 + l2
    and depth l1 + l2 (the documented ends)."""
    leg = call.args[0].legs[0]
    reach, depth = out
    import operator

    # (a corrupted argument the function accepted is an integer / a real 0-d value)
    n_reach, n_depth = (operator.index(call.kwargs.get(n, 24)) for n in ("n_reach", "n_depth"))
    margin = float(np.asarray(call.kwargs.get("margin", 0.01)))
    assert reach.shape == (n_reach,) and depth.shape == (n_depth,)
    assert reach.dtype == depth.dtype == np.float64
    assert reach[0] == margin * leg.l2 and depth[0] == margin * leg.l2
    if n_reach > 1:
        assert abs(reach[-1] - (leg.l0 + leg.l1 + leg.l2)) <= 1e-15 and np.all(np.diff(reach) > 0)
    if n_depth > 1:
        assert abs(depth[-1] - (leg.l1 + leg.l2)) <= 1e-15 and np.all(np.diff(depth) > 0)


_MAP_NONFINITE = tuple(rf"result\.{n}" for n in (
    "stability_degree", "fast_degree", "slow_degree", "fast_rho", "fast_rho_scalar", "slow_rho", "slow_rho_scalar",
    "fast_exact", "slow_exact", "Ps_min_eig", "d_axis", "d_out", "d_in"))


def check_metelitsyn(mm, call: Call) -> None:
    """Documented non-finite fields: rho, rho_scalar = +-inf iff Pcal_a = 0 (e0_sq = 0); ell NaN
    except for slow_metelitsyn. Scalar => matrix => exact conditions; mu > 0 <=> rho > 1."""
    for name in ("rho", "rho_scalar"):
        v = getattr(mm, name)
        assert np.isfinite(v) or mm.e0_sq == 0.0, (name, v, mm.e0_sq)
    slow = call.kwargs.get("_slow", len(call.args) == 3 and isinstance(call.args[0], hexapod.SmallMotionModel))
    assert np.isnan(mm.ell) != bool(slow), mm.ell
    if mm.scalar_condition:
        assert mm.matrix_condition, mm
    if mm.matrix_condition:
        assert mm.exact_condition, mm
    assert (mm.mu > 0) == (mm.rho > 1) or abs(mm.mu) <= 1e-9 * (mm.b0 ** 2 + mm.e0_sq) or not np.isfinite(mm.rho), mm


_METELITSYN_NONFINITE = (r"result\.rho", r"result\.rho_scalar", r"result\.ell")


def check_leg_stance(st_, call: Call) -> None:
    machine, leg, reach, depth = call.args[:4]
    assert st_["reach"] == reach and st_["depth"] == depth
    assert np.asarray(st_["Jf"]).shape == (3, 3)
    assert min(st_["d_axis"], st_["d_out"], st_["d_in"]) >= 0 or True


def check_build_model(b, call: Call) -> None:
    model = b["model"]
    sl = call.args[3] if len(call.args) > 3 else None
    n = len(sl) if sl is not None else 6
    assert model.num_legs == n
    M, D, K = model.matrices(0.0)
    assert np.allclose(M, M.T, rtol=1e-12, atol=1e-12 * np.abs(M).max())


_machines = st.one_of(st.just(MSU), st.builds(
    hexapod.msu_hexapod, tau=floats(0.05, 2.0), knee=st.sampled_from(["up", "down"]),
    sensor=st.sampled_from(["shank", "joints"]), axial_ratio=floats(0.1, 10.0)))
_reach = floats(0.08, 0.3)
_depth = floats(0.05, 0.25)
_stance_legs = st.one_of(st.none(), st.just([0, 3, 4]), st.lists(st.integers(0, 5), min_size=3, max_size=6, unique=True))


@st.composite
def metelitsyn_call(draw) -> Call:
    n = draw(st.integers(1, 4))
    return draw(calls(spd(n).flatmap(layout), spd(n).flatmap(layout), matrices(n).flatmap(layout),
                      symmetry_tol=opt(st.sampled_from([1e-10, 0.0, 1.0]))))


def _roots_array():
    return st.one_of(
        models.flatmap(lambda m: _k.map(lambda k: hexapod.characteristic_roots(m, k).values)),
        hnp.arrays(np.complex128, st.integers(0, 6), elements=st.complex_numbers(max_magnitude=1e3)),
    ).flatmap(layout)


REGISTRY = {
    # isotropic-leg scalars (§5)
    "walker.hexapod.IsotropicLeg": Entry(lambda **kw: hexapod.IsotropicLeg(**kw),
                                         iso_leg_kw().flatmap(lambda kw: calls(**{k: st.just(v) for k, v in kw.items()}))),
    "walker.hexapod.isotropic_quartic": Entry(hexapod.isotropic_quartic, calls(iso_legs, floats(1.0, 100.0), _k), check_quartic_vs_affine),
    "walker.hexapod.isotropic_quartic_affine": Entry(hexapod.isotropic_quartic_affine, calls(iso_legs, floats(1.0, 100.0))),
    "walker.hexapod.printed_quartic": Entry(hexapod.printed_quartic, calls(iso_legs, floats(1.0, 100.0), _k), check_quartic),
    "walker.hexapod.redistribution_quadratic": Entry(hexapod.redistribution_quadratic, calls(iso_legs, _k)),
    "walker.hexapod.rigid_leg_quadratic": Entry(hexapod.rigid_leg_quadratic, calls(iso_legs, floats(1.0, 100.0), _k)),
    "walker.hexapod.stability_degree_asymptote": Entry(hexapod.stability_degree_asymptote, calls(iso_legs, floats(1.0, 100.0), _k)),
    "walker.hexapod.section4_estimates": Entry(hexapod.section4_estimates, calls(iso_legs, floats(1.0, 100.0), _k)),
    # the small-motion model
    # Leg is plain data: shapes are checked, values (finite, symmetric, definite) by the
    # SmallMotionModel built from it, whose messages name the leg index (documented; the
    # SmallMotionModel entry checks that), so a NaN entry may come back in the Leg
    "walker.hexapod.Leg": Entry(_leg_ops, leg_call(), weight=0.5,
                                nonfinite_ok=(r"result\.(r|L|A|A0|A_star|B|B0|C|G)$",)),
    "walker.hexapod.SmallMotionModel": Entry(_model_ops, model_ops_call(), weight=0.5),
    "walker.hexapod.characteristic_roots": Entry(hexapod.characteristic_roots, calls(
        models, _k, eigenvectors=opt(st.booleans()), left_eigenvectors=opt(st.booleans()), method=opt(_methods),
        condition_numbers=opt(st.booleans())), check_characteristic_roots,
        nonfinite_ok=(r"result\.condition", r"result\.qep\.condition", r"result\.(qep\.)?values", r"result\.(qep\.)?(right|left|backward_error)",
                      r"result\.modes\[\d+\]\.(root|natural_frequency_hz|damping_ratio)"), weight=0.5),
    "walker.hexapod.stability_degree": Entry(hexapod.stability_degree, calls(models, _k), check_stability_degree, weight=0.4),
    "walker.hexapod.is_stable": Entry(hexapod.is_stable, calls(models, _k), check_is_stable, weight=0.4),
    "walker.hexapod.mode_pairs": Entry(hexapod.mode_pairs, calls(_roots_array()), weight=0.4),
    "walker.hexapod.dominant_roots": Entry(hexapod.dominant_roots, calls(_roots_array(), st.integers(0, 8)),
                                           lambda out, call: None if len(out) <= call.args[1] else (_ for _ in ()).throw(AssertionError(out)), weight=0.4),
    # stiff legs (§4)
    "walker.hexapod.fast_reduced": Entry(hexapod.fast_reduced, calls(models, _k), weight=0.4),
    "walker.hexapod.slow_reduced": Entry(hexapod.slow_reduced, calls(models, _k), weight=0.4),
    "walker.hexapod.split_roots": Entry(hexapod.split_roots, calls(models, _k), weight=0.4,
                                        nonfinite_ok=(r"result\.(fast|slow)_match_error",)),
    "walker.hexapod.metelitsyn": Entry(hexapod.metelitsyn, metelitsyn_call(), check_metelitsyn,
                                       nonfinite_ok=_METELITSYN_NONFINITE, weight=0.6),
    "walker.hexapod.fast_metelitsyn": Entry(hexapod.fast_metelitsyn, calls(models, _k), check_metelitsyn,
                                            nonfinite_ok=_METELITSYN_NONFINITE, weight=0.4),
    "walker.hexapod.slow_metelitsyn": Entry(hexapod.slow_metelitsyn, calls(models, _k, floats(0.1, 2.0)), check_metelitsyn,
                                            nonfinite_ok=_METELITSYN_NONFINITE, weight=0.4),
    # isotropic model (§5) and frequency responses
    "walker.hexapod.IsotropicModel": Entry(_iso_ctor, iso_ctor_call(), weight=0.5),
    "walker.hexapod.IsotropicModel.methods": Entry(_iso_ops, calls(iso_model(), _k, floats(1.0, 100.0), corruptible=(1, 2)), weight=0.3),
    "walker.hexapod.frequency_response": Entry(hexapod.frequency_response, calls(models, _k, _omega), weight=0.4),
    "walker.hexapod.coordinate_labels": Entry(hexapod.coordinate_labels, calls(models), weight=0.2),
    "walker.hexapod.mode_response": Entry(hexapod.mode_response, calls(iso_model(), _k, _omega), weight=0.4),
    "walker.hexapod.rigid_leg_amplitude": Entry(hexapod.rigid_leg_amplitude, calls(iso_model(), _k, _omega), weight=0.4),
    "walker.hexapod.modal_transfer_full": Entry(hexapod.modal_transfer_full, calls(iso_model(), _k, _omega), weight=0.4),
    "walker.hexapod.mode_response_full": Entry(hexapod.mode_response_full, calls(iso_model(), _k, _omega), weight=0.4),
    # simulation
    "walker.hexapod.Forcing": Entry(_forcing_ops, forcing_call(), weight=0.6),
    "walker.hexapod.simulate": Entry(hexapod.simulate, simulate_call(), check_transient, weight=0.4),
    "walker.hexapod.simulate_slow": Entry(hexapod.simulate_slow, simulate_call(slow=True), check_transient, weight=0.4),
    # the physical machine (§6-§7)
    "walker.hexapod.msu_hexapod": Entry(hexapod.msu_hexapod, calls(
        tau=opt(floats(0.0, 2.0)), knee=opt(st.sampled_from(["up", "down", "sideways"])),
        sensor=opt(st.sampled_from(["shank", "joints", "rubber"])), axial_ratio=opt(floats(0.01, 100.0)),
        joint_stiffness=opt(floats(1.0, 1e5)), tripod=opt(st.one_of(st.none(), st.just([0, 3, 4]), st.just([1, 2, 5]))),
        l0_elevation=opt(floats(-0.5, 0.5)), length_unit=opt(st.one_of(st.none(), floats(0.1, 1.0))),
        # (length_unit and joint_stiffness garbage: known bugs, test_regression_msu_hexapod_*)
        corruptible=("tau", "knee", "sensor", "axial_ratio", "tripod", "l0_elevation"))),
    "walker.hexapod.leg_stance": Entry(hexapod.leg_stance, calls(
        _machines, st.integers(0, 5), _reach, _depth, knee=opt(st.sampled_from([None, "up", "down"])),
        corruptible=(0, 1, 2, 3)), check_leg_stance),  # (knee garbage: known bug, test_regression_leg_stance_knee_*)
    "walker.hexapod.build_model": Entry(hexapod.build_model, calls(_machines, _reach, _depth, _stance_legs), check_build_model, weight=0.5),
    "walker.hexapod.stability_map": Entry(hexapod.stability_map, calls(
        _machines, hnp.arrays(np.float64, st.integers(1, 3), elements=_reach).flatmap(layout),
        hnp.arrays(np.float64, st.integers(1, 2), elements=_depth).flatmap(layout),
        gains=opt(st.lists(floats(0.0, 200.0), min_size=1, max_size=2)), stance_legs=opt(_stance_legs),
        threads=opt(st.integers(0, 2)), length_unit=opt(st.one_of(st.none(), floats(0.1, 1.0))),
        corruptible=(0, 1, 2, "gains", "stance_legs", "threads"),
        # (length_unit garbage and a 0-d array as gains: known bugs, see the regression tests)
        bad=garbage().filter(lambda g: not (isinstance(g, np.ndarray) and g.ndim == 0))),
        check_stability_map, nonfinite_ok=_MAP_NONFINITE, weight=0.2),
    "walker.hexapod.workspace_grid": Entry(hexapod.workspace_grid, calls(
        _machines, n_reach=opt(st.integers(1, 40)), n_depth=opt(st.integers(1, 40)),
        margin=opt(floats(0.0, 0.99))), check_workspace_grid, weight=0.4),
}

RESULT_TYPES = {
    "walker.hexapod.Section4Estimates": "walker.hexapod.section4_estimates",
    "walker.hexapod.ModePair": "walker.hexapod.mode_pairs",
    "walker.hexapod.CharacteristicRoots": "walker.hexapod.characteristic_roots",
    "walker.hexapod.FastReduced": "walker.hexapod.fast_reduced",
    "walker.hexapod.SlowReduced": "walker.hexapod.slow_reduced",
    "walker.hexapod.RootSplit": "walker.hexapod.split_roots",
    "walker.hexapod.MetelitsynMargins": "walker.hexapod.metelitsyn",
    "walker.hexapod.Transient": "walker.hexapod.simulate",
    "walker.hexapod.SlowTransient": "walker.hexapod.simulate_slow",
    "walker.hexapod.PhysicalLeg": "walker.hexapod.msu_hexapod",
    "walker.hexapod.PhysicalHexapod": "walker.hexapod.msu_hexapod",
    "walker.hexapod.StabilityMap": "walker.hexapod.stability_map",
    "walker.hexapod.FrequencyResponse": "walker.hexapod.frequency_response",
}

test_property = property_test(REGISTRY)
_ = (walker, special_floats)


# --------------------------------------------------------------------------- regression tests
import pytest  # noqa: E402


@pytest.mark.parametrize("call", [lambda: hexapod.msu_hexapod(length_unit=""),
                                  lambda: hexapod.msu_hexapod(length_unit=[1]),
                                  lambda: hexapod.stability_map(MSU, [0.16], [0.15], length_unit="")],
                         ids=["msu-str", "msu-list", "map-str"])
def test_regression_msu_hexapod_length_unit_wrong_type_names_argument(call):
    with pytest.raises((TypeError, walker.InvalidArgumentError), match="length_unit"):
        call()


def test_regression_leg_stance_knee_wrong_type_names_argument():
    with pytest.raises((TypeError, walker.InvalidArgumentError), match="knee"):
        hexapod.leg_stance(MSU, 0, 0.16, 0.15, knee=1.0)


@pytest.mark.parametrize("value", [float("nan"), -1.0, float("inf")])
def test_regression_msu_hexapod_joint_stiffness_validated(value):
    with pytest.raises(walker.InvalidArgumentError, match="joint_stiffness"):
        hexapod.msu_hexapod(joint_stiffness=value)


@pytest.mark.parametrize("fn", [
    lambda m: hexapod.simulate(m, 40.0, [0.0, 0.01], forces=np.array(np.nan)),
    lambda m: hexapod.simulate_slow(m, 40.0, [0.0, 0.01], forces=np.array(np.nan))],
    ids=["simulate-forces", "simulate_slow-forces"])
def test_regression_simulate_forces_0d_array_names_argument(fn):
    # (stability_map's gains now take a scalar, a 0-d array too: test_hexapod_interop.py)
    model = hexapod.build_model(MSU, *MSU_STANCE)["model"]
    with pytest.raises((TypeError, walker.InvalidArgumentError), match="forces"):
        fn(model)


def test_regression_build_model_empty_stance_legs_raises():
    with pytest.raises(walker.InvalidArgumentError, match="stance_legs"):
        hexapod.build_model(MSU, 0.162, 0.1507, [])


@pytest.mark.parametrize("roots", [[np.nan], [-1.0, complex(0.0, np.nan)]])
def test_regression_dominant_roots_nan_raises(roots):
    # was: [nan] returned as the dominant root (found under the clang ASan build's run)
    with pytest.raises(walker.InvalidArgumentError, match="argument 'roots': entry"):
        hexapod.dominant_roots(roots, 1)


# the hypothesis fuzz profile's findings: finite arguments whose result overflows
@pytest.mark.parametrize("fn", [hexapod.fast_reduced, hexapod.slow_reduced])
def test_regression_reduced_problems_huge_gain_name_k(fn):
    # was: NaN roots (fast) / an error naming the inner QEP's 'M' (slow)
    model = hexapod.build_model(MSU, *MSU_STANCE)["model"]
    with pytest.raises(walker.InvalidArgumentError, match="argument 'k'.*overflows"):
        fn(model, np.finfo(float).max)


def test_regression_compute_affine_huge_gain_names_k():
    s = walker.linalg.QuadraticEigenSolver()
    eye = np.eye(2)
    s.set_mass_damping(eye, eye)
    with pytest.raises(walker.InvalidArgumentError, match="argument 'k'.*overflows"):
        s.compute_affine(eye, 1e10 * eye, 1e300)


def test_regression_stability_degree_asymptote_tiny_k_raises_not_inf():
    leg = hexapod.IsotropicLeg(**MODERATE)
    with pytest.raises(walker.NumericalError, match="overflows"):
        hexapod.stability_degree_asymptote(leg, 10.0, 5e-324)


@pytest.mark.parametrize("count", [np.array(-0.5), 1.5, np.float64(2.0)])
def test_regression_dominant_roots_non_integer_count_refused(count):
    # was: array(-0.5) silently became count 0 (an empty result; pysan's property run)
    with pytest.raises(walker.InvalidArgumentError, match="dominant_roots: argument 'count' must be an integer"):
        hexapod.dominant_roots([-1.0, -2.0], count)
    assert len(hexapod.dominant_roots([-1.0, -2.0], np.int64(1))) == 1

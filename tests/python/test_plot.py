"""walker.plot: the figures return pyplot-free matplotlib Figures whose plotted data equal
independent computations (closed forms of the theory pages, numpy solves, the walker API at the
same points); saved with walker.plot.save they are decodable images."""
from __future__ import annotations

import ast
import inspect
import math
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.collections import LineCollection, QuadMesh  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

import walker  # noqa: E402
import walker.plot  # noqa: E402
from walker import biped, hexapod, locus  # noqa: E402

P = walker.plot


# --------------------------------------------------------------------------- helpers


def lines(fig) -> dict:
    """gid -> Line2D over every axes of the figure (or of one Axes)."""
    out = {}
    for ax in ([fig] if isinstance(fig, Axes) else fig.axes):
        for ln in ax.get_lines():
            if ln.get_gid():
                out[ln.get_gid()] = ln
    return out


def main_axes(fig: Figure) -> list:
    return [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]


def assert_labelled(fig: Figure, *units: str) -> None:
    """A Figure, every (non-colorbar) axes with x and y labels and a title (axes or
    figure); each of `units` appears in some axis label."""
    assert isinstance(fig, Figure)
    labels = []
    for ax in main_axes(fig):
        assert ax.get_xlabel().strip() and ax.get_ylabel().strip(), (ax.get_xlabel(), ax.get_ylabel())
        labels += [ax.get_xlabel(), ax.get_ylabel()]
    assert any(ax.get_title() for ax in main_axes(fig)) or (fig._suptitle and fig._suptitle.get_text())
    for u in units:
        assert any(u in s for s in labels), (u, labels)


def decodes(path: Path) -> None:
    import matplotlib.image

    img = matplotlib.image.imread(str(path))
    assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100
    assert float(np.ptp(img[..., :3])) > 0.1  # not a blank image


def first_approx_closed_form(tau, n0, n1):
    """(4.10) on [0, 2) continued by θ(τ) -> θ(ξ), ψ(τ) -> −ψ(ξ), ξ = τ − 2 (biped.md §11)."""
    tau = np.asarray(tau, dtype=float)
    xi = np.where(tau < 2.0, tau, tau - 2.0)
    sgn = np.where(tau < 2.0, 1.0, -1.0)
    return n0 / 6.0 * xi * (xi - 1) * (xi - 2), sgn * 0.5 * n1 * xi * (xi - 2)


def second_approx_closed_form(tau, n0, n1):
    """(4.11) with P4 and the corrected 1728 (biped.md §11), continued like (4.10)."""
    tau = np.asarray(tau, dtype=float)
    xi = np.where(tau < 2.0, tau, tau - 2.0)
    sgn = np.where(tau < 2.0, 1.0, -1.0)
    th1, ps1 = first_approx_closed_form(xi, n0, n1)
    P4 = 45 * xi**4 - 180 * xi**3 + 168 * xi**2 + 24 * xi + 16
    th2 = -n0 * n1**2 / 5040.0 * xi * (xi - 1) * (xi - 2) * P4
    ps2 = n0**2 * n1 / 1728.0 * xi**3 * (xi - 2) ** 3 * (3 * xi - 4) * (3 * xi - 2)
    return th1 + th2, sgn * (ps1 + ps2)


def section4_model(leg_mass: float = 16.0 / 6.0, tau_sensor: float = 1e-3) -> hexapod.IsotropicModel:
    """The section-4 six-leg isotropic model as the CLI builds it (hexapod.md §5.5, §8):
    c = 5e4 N/m, m0 = 1e3 kg, beta0 = 3e4 N s/m, gamma = 1.5e5 N/m (the printed 1.5e8 is a
    misprint, §11.14), M = 10 kg, A = M L at the section-5 footprint."""
    c = 5e4
    leg = hexapod.IsotropicLeg(m=leg_mass, m0=1e3, c=c, beta=tau_sensor * c, beta0=3e4, gamma=1.5e5)
    a, b, reach, depth = 0.7, 0.21, 0.2, 0.2
    feet = np.array([(x, s * (b / 2 + reach), -depth) for x in (a / 2, 0.0, -a / 2) for s in (1.0, -1.0)])
    L = hexapod.IsotropicModel(np.eye(6), feet, leg).Lsum
    return hexapod.IsotropicModel(10.0 * L, feet, leg)


@pytest.fixture(scope="module")
def iso() -> hexapod.IsotropicModel:
    return section4_model()


@pytest.fixture(scope="module")
def msu():
    return hexapod.msu_hexapod()


@pytest.fixture(scope="module")
def maps(msu):
    r, d = hexapod.workspace_grid(msu, 7, 6)
    return {"shank": hexapod.stability_map(msu, r, d, gains=[40.0, 240.0], threads=1),
            "joints": hexapod.stability_map(hexapod.msu_hexapod(sensor="joints"), r, d,
                                            gains=[40.0, 240.0], threads=1)}


@pytest.fixture(scope="module")
def six_leg_locus(msu):
    model = hexapod.build_model(msu, 0.162, 0.15)["model"]
    L = locus.root_locus(model, np.linspace(-50.0, 100.0, 61), threads=1)
    cr = locus.imaginary_axis_crossings(model, -50.0, 100.0, threads=1)
    return model, L, cr


@pytest.fixture(scope="module")
def stances(msu):
    return locus.stance_boundaries(msu, np.linspace(0.10, 0.24, 3), np.linspace(0.06, 0.22, 3),
                                   -50.0, 1000.0, stance_legs=list(msu.tripod), threads=1)


# --------------------------------------------------------------------------- Fig. 2


def test_momentum_parabola_data_is_the_closed_form_4_5_through_the_printed_points():
    fig = P.momentum_parabola(points=801)
    assert_labelled(fig, "(dimensionless)")
    ln = lines(fig)
    x, y = ln["delta_l"].get_data()
    # closed form of the trace: Δl_y = −1/6 + Δl_x²/2 (biped.md §8)
    np.testing.assert_allclose(y, -1.0 / 6.0 + 0.5 * x**2, atol=1e-14)
    assert x.min() == pytest.approx(-1.0, abs=1e-15) and x.max() == pytest.approx(1.0, abs=1e-15)
    # the printed points (biped.md §14) are on the sampled curve
    assert y.max() == pytest.approx(1.0 / 3.0, abs=1e-15)           # ends (±1, 1/3)
    assert y[np.argmin(np.abs(x))] == pytest.approx(-1.0 / 6.0, abs=1e-12)  # minimum −1/6 at 0
    k = np.flatnonzero(np.sign(y[:-1]) != np.sign(y[1:]))
    roots = x[k] - y[k] * (x[k + 1] - x[k]) / (y[k + 1] - y[k])   # zero crossings, linear interp.
    assert len(roots) == 4  # there and back over one period
    np.testing.assert_allclose(np.sort(np.abs(roots)), np.full(4, 1 / math.sqrt(3)), atol=1e-5)
    # the markers are the printed values
    np.testing.assert_allclose(np.column_stack(ln["printed_ends"].get_data()), [[-1, 1 / 3], [1, 1 / 3]])
    np.testing.assert_allclose(np.column_stack(ln["printed_minimum"].get_data()), [[0, -1 / 6]])
    np.testing.assert_allclose(np.column_stack(ln["printed_zeros"].get_data()),
                               [[-1 / math.sqrt(3), 0], [1 / math.sqrt(3), 0]])
    # against τ: (4.5) written out independently (period 4, kinks at even τ)
    tau, lx = ln["delta_lx"].get_data()
    _, ly = ln["delta_ly"].get_data()
    xi = np.where(tau < 2, tau, tau - 2)
    np.testing.assert_allclose(lx, np.where(tau < 2, tau - 1, 3 - tau), atol=1e-14)
    np.testing.assert_allclose(ly, 1 / 3 + 0.5 * xi**2 - xi, atol=1e-14)


def test_momentum_parabola_rejects_too_few_points():
    with pytest.raises(walker.InvalidArgumentError, match="'points'"):
        P.momentum_parabola(points=2)


# --------------------------------------------------------------------------- Fig. 4


@pytest.mark.parametrize("n0,n1,K0", [(1.0, 1.0, 2.0), (0.7, 1.3, 1.5)])
def test_theta_psi_curves_equal_closed_forms_4_10_4_11_and_the_exact_periodic_solution(n0, n1, K0):
    ax = P.theta_psi(n0, n1, K0, points=401)
    assert isinstance(ax, Axes)
    assert_labelled(ax.figure, "[rad]")
    fig = ax
    tau = np.linspace(0.0, 4.0, 401)
    ln = lines(fig)
    th1, ps1 = first_approx_closed_form(tau, n0, n1)
    psi, theta = ln["first"].get_data()
    np.testing.assert_allclose(theta, th1, atol=1e-14)
    np.testing.assert_allclose(psi, ps1, atol=1e-14)
    th2, ps2 = second_approx_closed_form(tau, n0, n1)
    psi, theta = ln["second"].get_data()
    np.testing.assert_allclose(theta, th2, atol=1e-13)
    np.testing.assert_allclose(psi, ps2, atol=1e-13)
    gait = biped.find_periodic_gait(n0, n1, K0)
    ex = gait.sample(tau)
    psi, theta = ln["exact"].get_data()
    np.testing.assert_allclose(theta, ex.theta, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(psi, ex.psi, rtol=1e-13, atol=1e-15)
    # invariants of the natural periodic solution: closed over one period, ψ(τ+2) = −ψ(τ)
    assert abs(theta[-1] - theta[0]) < 1e-10 and abs(psi[-1] - psi[0]) < 1e-10
    np.testing.assert_allclose(psi[200:], -psi[:201], atol=1e-10)
    # (4.11) is the better approximation (its error is of fifth order, that of (4.10) third)
    assert np.max(np.abs(theta - th2)) < 0.3 * np.max(np.abs(theta - th1))
    assert np.max(np.abs(psi - ps2)) < 0.3 * np.max(np.abs(psi - ps1))


# --------------------------------------------------------------------------- Fig. 5


def test_spin_at_tau_2_is_gait_delta_phi_and_curves_equal_sample_and_closed_form_4_12():
    n0, K0, n1s = 1.0, 2.0, (0.5, 1.0)
    fig = P.spin(n0, n1s, K0, steps=2, points_per_step=101)
    assert isinstance(fig, Axes)
    assert_labelled(fig.figure, "[rad]")
    ln = lines(fig)
    for n1 in n1s:
        gait = biped.find_periodic_gait(n0, n1, K0)
        tau, phi = ln[f"exact n1={n1:g}"].get_data()
        assert tau[0] == 0.0 and tau[-1] == 4.0
        i2 = np.flatnonzero(tau == 2.0)
        assert i2.size == 1
        assert phi[i2[0]] == pytest.approx(gait.delta_phi, rel=1e-12)
        np.testing.assert_allclose(phi, gait.sample(tau).phi - gait.phi0, rtol=1e-12, atol=1e-15)
        # §10: φ(τ) + φ(2 − τ) = φ(0) + φ(2) on [0, 2] (the grid is symmetric), period 4
        half = phi[:101]
        np.testing.assert_allclose(half + half[::-1], phi[0] + phi[100], atol=1e-10)
        assert abs(phi[-1] - phi[0]) < 1e-10
        # the dashed approximation is (4.12) on [0, 2] (and its Δφ = (2/45) n0 n1 (1 − 2 K0))
        t, approx = ln[f"approx n1={n1:g}"].get_data()
        s = t[:101]
        Phi1 = 2 * (3 * s**3 - 15 * s**2 + 25 * s - 15)
        Phi2 = 9 * s**3 - 45 * s**2 + 70 * s - 30
        np.testing.assert_allclose(approx[:101], n1 * n0 / 180 * s**2 * ((K0 - 1) * Phi1 - K0 * Phi2),
                                   atol=1e-14)
        assert approx[100] == pytest.approx(2 / 45 * n0 * n1 * (1 - 2 * K0), rel=1e-12)
    # the paper's printed Δφ = −0.136 at n0 = n1 = 1, K0 = 2 (Fig. 5), to its 3 decimals
    assert abs(biped.find_periodic_gait(1.0, 1.0, 2.0).delta_phi - (-0.136)) <= 0.0005


def test_spin_rejects_bad_steps_and_empty_n1_values():
    with pytest.raises(walker.InvalidArgumentError, match="'steps'"):
        P.spin(steps=0)
    with pytest.raises(walker.InvalidArgumentError, match="'n1_values'"):
        P.spin(n1_values=())


# --------------------------------------------------------------------------- Figs. 6, 7


@pytest.mark.parametrize("parameter,values", [("n0", [0.5, 1.0, 1.5]), ("n1", [0.5, 1.0, 2.0])])
def test_periodic_dependence_points_equal_find_periodic_gait_per_parameter(parameter, values):
    fixed, K0 = 1.0, 2.0
    fig = P.periodic_dependence(parameter, values, fixed, K0)
    assert_labelled(fig, "[rad]", parameter)
    ln = lines(fig)
    fine = np.linspace(0.0, 4.0, 8001)
    ly0, dphi, mth, mps = [], [], [], []
    for v in values:
        n0, n1 = (v, fixed) if parameter == "n0" else (fixed, v)
        g = biped.find_periodic_gait(n0, n1, K0)
        s = g.sample(fine)
        ly0.append(g.ly0)
        dphi.append(g.delta_phi)
        mth.append(np.max(np.abs(s.theta)))
        mps.append(np.max(np.abs(s.psi)))
    for gid, ref, rtol in (("ly0", ly0, 1e-12), ("delta_phi", dphi, 1e-12),
                           ("max_theta", mth, 1e-5), ("max_psi", mps, 1e-6)):
        x, y = ln[gid].get_data()
        np.testing.assert_allclose(x, values)
        np.testing.assert_allclose(y, ref, rtol=rtol)
    # the dashed first approximations are the closed forms of §11
    v = np.asarray(values)
    n0 = v if parameter == "n0" else np.full_like(v, fixed)
    n1 = v if parameter == "n1" else np.full_like(v, fixed)
    np.testing.assert_allclose(ln["ly0 first"].get_ydata(), -2 / 315 * n1**2, rtol=1e-14)
    np.testing.assert_allclose(ln["delta_phi first"].get_ydata(), 2 / 45 * n0 * n1 * (1 - 2 * K0), rtol=1e-14)
    np.testing.assert_allclose(ln["max_theta first"].get_ydata(), n0 / (9 * math.sqrt(3)), rtol=1e-14)
    np.testing.assert_allclose(ln["max_psi first"].get_ydata(), n1 / 2, rtol=1e-14)
    np.testing.assert_allclose(ln["ly0 resummed"].get_ydata(), -2 / 315 * n1**2 / (1 - n1**2 / 15), rtol=1e-14)


def test_periodic_dependence_rejects_an_unknown_parameter():
    with pytest.raises(walker.InvalidArgumentError, match="'parameter'"):
        P.periodic_dependence("K0")
    with pytest.raises(walker.InvalidArgumentError, match="'values'"):
        P.periodic_dependence("n1", [1.0, float("nan")])


# --------------------------------------------------------------------------- frequency responses


def test_frequency_responses_equal_numpy_solves_3_8_3_10_and_high_frequency_amplitude_falls_with_k(iso):
    gains = (80.0, 160.0, 320.0)
    f = np.geomspace(0.3, 60.0, 50)
    w = 2 * np.pi * f
    fig = P.frequency_responses(iso, gains, f)
    assert_labelled(fig, "[Hz]", "[m/N]")
    assert all(ax.get_xscale() == "log" and ax.get_yscale() == "log" for ax in main_axes(fig))
    ln = lines(fig)
    sm = iso.to_small_motion_model()
    N = sm.num_legs
    fvec = np.tile([0.0, 0.0, 1.0 / N], N)
    leg = iso.leg
    _, Mn = iso.normal_modes()
    Mn = np.asarray(Mn).reshape(-1)
    mode = int(np.argmax(Mn))
    amps = []
    for k in gains:
        x, y = ln[f"full k={k:g}"].get_data()
        np.testing.assert_allclose(x, f)
        # the walker API at the same frequencies
        H = hexapod.frequency_response(sm, k, w).response  # (outputs, inputs, freq)
        np.testing.assert_allclose(y, np.abs(fvec @ H[2]), rtol=1e-12)
        # an independent numpy solve of the symmetric form (−ω²M + iωD + K) z = B f, B = (−ΣL'f, f)
        M, D, K = sm.matrices(k)
        B = sm.input_matrix()
        ref = np.array([abs(np.linalg.solve(-wj**2 * M + 1j * wj * D + K, B @ fvec)[2]) for wj in w])
        np.testing.assert_allclose(y, ref, rtol=1e-7)
        amps.append(y)
        # panel (b): (3.8), the 2x2 mode system of (3.4) with right-hand side (0, Φ_n = 1)
        Mm = Mn[mode]
        ref38 = []
        for wj in w:
            z = 1j * wj
            S = np.array([[Mm * z * z, leg.m * z * z + leg.beta * z + leg.c],
                          [-(leg.m0 * z * z + leg.beta0 * z + leg.gamma),
                           (leg.m + leg.m0) * z * z + (leg.beta + leg.beta0) * z + (1 + k) * leg.c + leg.gamma]])
            ref38.append(abs(np.linalg.solve(S, [0.0, 1.0])[0]))
        np.testing.assert_allclose(ln[f"mode k={k:g}"].get_ydata(), ref38, rtol=1e-7)
        W = ((leg.gamma - w**2 * (Mm * (1 + k) + leg.m0)) ** 2 + leg.beta0**2 * w**2) ** -0.5  # (3.10)
        np.testing.assert_allclose(ln[f"rigid k={k:g}"].get_ydata(), W, rtol=1e-12)
    # the experiment's statement (hexapod.md §12): larger k lowers the high-frequency response —
    # above the slow body frequencies ν_s = [γ/(m0 + kM)]^½/2π and below the fast leg
    # frequencies ν_f = (kc/m0)^½/2π (§5.5) the amplitude falls strictly with k
    nu_s = max(math.sqrt(leg.gamma / (leg.m0 + k * Mm)) for k in gains) / (2 * math.pi)
    nu_f = min(math.sqrt(k * leg.c / leg.m0) for k in gains) / (2 * math.pi)
    band = (f > 1.5 * nu_s) & (f < nu_f)
    assert band.sum() >= 10
    a80, a160, a320 = (a[band] for a in amps)
    assert np.all(a160 < a80) and np.all(a320 < a160)
    # at 5 Hz doubling k lowers the amplitude by more than 25 %
    i = np.argmin(np.abs(f - 5.0))
    assert amps[1][i] < 0.75 * amps[0][i] and amps[2][i] < 0.75 * amps[1][i]


def test_frequency_responses_of_a_small_motion_model_have_one_panel_and_other_outputs(iso):
    sm = iso.to_small_motion_model()
    f = np.geomspace(1.0, 30.0, 12)
    forces = np.zeros((sm.num_legs, 3))
    forces[0] = (1.0, 0.0, 0.5)
    fig = P.frequency_responses(sm, (100.0,), f, forces=forces, output=6 + 2)  # foot 0, y_0,z
    assert len(main_axes(fig)) == 1
    assert_labelled(fig, "[Hz]", "[m/N]")
    H = hexapod.frequency_response(sm, 100.0, 2 * np.pi * f).response
    np.testing.assert_allclose(lines(fig)["full k=100"].get_ydata(), np.abs(forces.ravel() @ H[8]),
                               rtol=1e-12)


def test_frequency_responses_reject_bad_arguments(iso):
    with pytest.raises(walker.InvalidArgumentError, match="'forces'"):
        P.frequency_responses(iso, forces=np.ones((5, 3)))
    with pytest.raises(walker.InvalidArgumentError, match="'freq_hz'"):
        P.frequency_responses(iso, freq_hz=[0.0, 1.0])
    with pytest.raises(walker.InvalidArgumentError, match="'output'"):
        P.frequency_responses(iso, output=24)
    with pytest.raises(walker.InvalidArgumentError, match="'model'"):
        P.frequency_responses("msu")


# --------------------------------------------------------------------------- section-5 figures


@pytest.mark.parametrize("color,gain_index", [("fast_degree", 0), ("slow_degree", 1),
                                              ("stability_degree", 0)])
def test_stability_maps_fill_the_map_fields_inside_the_workspace(maps, color, gain_index):
    fig = P.stability_maps(maps, gain_index=gain_index, color=color, title="t")
    assert_labelled(fig, "l2")
    axes = main_axes(fig)
    assert len(axes) == len(maps)
    for ax, (label, m) in zip(axes, maps.items()):
        mesh = [c for c in ax.collections if isinstance(c, QuadMesh)][0]
        ref = np.where(m.workspace == 1, getattr(m, color)[gain_index], np.nan)
        got = np.ma.filled(np.ma.asarray(mesh.get_array()).astype(float), np.nan).reshape(ref.shape)
        np.testing.assert_array_equal(got, ref)
        assert f"k = {m.gains[gain_index]:g}" in ax.get_title()
    with pytest.raises(walker.InvalidArgumentError, match="'color'"):
        P.stability_maps(maps, color="delta")
    with pytest.raises(walker.InvalidArgumentError, match="'gain_index'"):
        P.stability_maps(maps, gain_index=2)


def test_root_locus_segments_are_the_tracked_roots_and_crossings_are_marked(six_leg_locus):
    model, L, cr = six_leg_locus
    assert cr, "the six-leg stance must cross the imaginary axis in [-50, 100]"
    fig = P.root_locus(L, cr, xlim=(-60.0, 5.0), title="six legs")
    assert isinstance(fig, Axes)
    assert_labelled(fig.figure, "[1/s]", "[rad/s]")
    ax = fig
    branches = [c for c in ax.collections if isinstance(c, LineCollection)]
    assert len(branches) == L.roots.shape[1]
    for b, lc in enumerate(branches):
        z = L.roots[:, b]
        segs = np.asarray(lc.get_segments())
        np.testing.assert_array_equal(segs[:, 0, 0], z[:-1].real)
        np.testing.assert_array_equal(segs[:, 1, 1], z[1:].imag)
        np.testing.assert_array_equal(lc.get_array(), L.p[:-1])
    x, y = lines(fig)["crossings"].get_data()
    om = np.array([c["omega"] for c in cr])
    np.testing.assert_array_equal(x, 0.0)
    np.testing.assert_allclose(np.sort(y), np.sort(np.concatenate([om, -om])))
    # a crossing is where a root of the model lies on the imaginary axis
    for c in cr:
        z = hexapod.characteristic_roots(model, c["p"]).values
        assert np.min(np.abs(z - 1j * c["omega"])) < 1e-6 * max(1.0, abs(c["omega"]))
    assert ax.get_xlim() == (-60.0, 5.0)


def test_stance_boundary_meshes_are_the_boundaries_inside_the_workspace(stances, msu):
    fig = P.stance_boundary(stances, l2=msu.legs[0].l2)
    assert_labelled(fig, "l2")
    axes = main_axes(fig)
    assert len(axes) == 2
    assert np.isfinite(np.where(stances.workspace, stances.lower_boundary, np.nan)).any()
    for ax, data in zip(axes, (stances.lower_boundary, stances.upper_boundary)):
        ref = np.where(stances.workspace, data, np.nan)
        meshes = [c for c in ax.collections if isinstance(c, QuadMesh)]
        if np.isfinite(ref).any():
            got = np.ma.filled(np.ma.asarray(meshes[0].get_array()).astype(float), np.nan)
            np.testing.assert_array_equal(got.reshape(ref.shape), ref)
        else:
            assert not meshes and "none in" in ax.get_title()
    fig2 = P.stance_boundary(stances)
    assert_labelled(fig2, "[m]")


def test_transient_heave_settles_on_the_static_solve_and_the_tikhonov_error_falls(iso):
    fig, info = P.transient(iso, 160.0, (0.0, 0.0, -500.0), t_end=2.0, lambdas=(3, 10),
                            samples=401)
    assert_labelled(fig, "[s]", "[mm]", "[N]")
    ln = lines(fig)
    np.testing.assert_array_equal(ln["q_full"].get_ydata(), 1e3 * info["q_full"][:, 2])
    np.testing.assert_array_equal(ln["q_slow"].get_ydata(), 1e3 * info["q_slow"][:, 2])
    assert set(info) == {"t", "q_full", "q_slow", "F", "lambdas", "errors", "slope", "steps"}
    # independent: the static deflection K(k) z = B f (paper form, forcing (0, f)) by numpy
    sm = iso.to_small_motion_model()
    _, _, K = sm.matrices(160.0, "paper")
    f = np.zeros(3 * sm.num_legs)
    f[:3] = (0.0, 0.0, -500.0)
    z = np.linalg.solve(K, sm.input_matrix("paper") @ f)
    np.testing.assert_allclose(info["q_full"][-1, :6], z[:6], rtol=2e-3, atol=1e-3 * np.abs(z[:6]).max())
    assert info["errors"][1] < info["errors"][0]
    with pytest.raises(walker.InvalidArgumentError, match="'force'"):
        P.transient(iso, 160.0, (0.0, -500.0))


# --------------------------------------------------------------------------- saving, wrappers, style


@pytest.mark.parametrize("suffix", [".png", ".pdf", ".svg"])
def test_save_writes_each_format(tmp_path, suffix):
    out = P.save(P.momentum_parabola(points=51), tmp_path / "sub" / f"fig{suffix}")
    assert out == tmp_path / "sub" / f"fig{suffix}"
    head = out.read_bytes()[:8]
    assert {".png": head.startswith(b"\x89PNG"), ".pdf": head.startswith(b"%PDF"),
            ".svg": b"<?xml" in out.read_bytes()[:100]}[suffix]
    if suffix == ".png":
        decodes(out)


def test_save_rejects_an_unknown_suffix_and_a_non_figure(tmp_path):
    with pytest.raises(walker.InvalidArgumentError, match="'path'"):
        P.save(P.momentum_parabola(points=51), tmp_path / "fig.jpeg")
    with pytest.raises(walker.InvalidArgumentError, match="'fig'"):
        P.save("figure", tmp_path / "fig.png")


def test_hexapod_figures_saved_to_a_path_are_decodable_pngs(tmp_path, maps, six_leg_locus, stances, iso, msu):
    """Each hexapod figure written by save() to a path (what the CLI and the report do) decodes."""
    _, L, cr = six_leg_locus
    figures = {
        "maps.png": P.stability_maps(maps, color="fast_degree"),
        "locus.png": P.root_locus(L, crossings=cr, xlim=(-60, 5)),
        "sb.png": P.stance_boundary(stances, l2=msu.legs[0].l2),
    }
    fig, info = P.transient(iso, 160.0, (0.0, 0.0, -500.0), t_end=1.0, lambdas=(3, 10))
    figures["tr.png"] = fig
    assert len(info["errors"]) == 2 and info["steps"] > 0
    for name, fig in figures.items():
        assert P.save(fig, tmp_path / name, dpi=110) == tmp_path / name
        decodes(tmp_path / name)


def test_figures_use_one_style_and_leave_global_rc_untouched():
    before = dict(matplotlib.rcParams)
    figs = [P.momentum_parabola(points=51), P.theta_psi(points=51), P.spin(n1_values=(1.0,), steps=1),
            P.periodic_dependence("n1", [0.5, 1.0])]
    assert dict(matplotlib.rcParams) == before
    sizes = {ax.xaxis.label.get_fontsize() for fig in figs
             for ax in main_axes(fig.figure if isinstance(fig, Axes) else fig)}
    assert sizes == {P._STYLE["axes.labelsize"]}


def test_plain_savefig_outside_the_style_gives_the_same_pixels_as_save(tmp_path, iso, maps):
    """The style is pinned on the figure (explicit colours, tick and grid properties), so the
    CLI may write it with fig.savefig under the global rcParams."""
    import matplotlib.image

    makers = [lambda: P.spin(n1_values=(0.5, 1.0), steps=1),
              lambda: P.frequency_responses(iso, (80.0, 320.0), np.geomspace(1.0, 30.0, 20)),
              lambda: P.stability_maps(maps)]
    for i, make in enumerate(makers):
        a, b = tmp_path / f"a{i}.png", tmp_path / f"b{i}.png"
        P.save(make(), a, dpi=80)
        made = make()
        (made.figure if isinstance(made, Axes) else made).savefig(b, dpi=80)
        np.testing.assert_array_equal(matplotlib.image.imread(str(a)), matplotlib.image.imread(str(b)))


def test_no_pyplot_is_imported_by_walker_plot():
    code = ("import sys, walker.plot as P, tempfile, os\n"
            "d = tempfile.mkdtemp()\n"
            "P.save(P.momentum_parabola(points=51), os.path.join(d, 'a.png'))\n"
            "P.save(P.theta_psi(points=51), os.path.join(d, 'b.svg'))\n"
            "assert 'matplotlib.pyplot' not in sys.modules, 'pyplot imported'\n")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)


def test_plot_stub_matches_the_runtime_module():
    """plot.pyi (parsed with ast): the same __all__ as walker.plot, and every function with the
    runtime's parameter names and kinds."""
    stub = Path(P.__file__).with_suffix(".pyi")
    tree = ast.parse(stub.read_text(encoding="utf-8"))
    funcs = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    all_ = next(ast.literal_eval(n.value) for n in tree.body if isinstance(n, ast.Assign)
                and any(isinstance(t, ast.Name) and t.id == "__all__" for t in n.targets))
    assert sorted(all_) == sorted(P.__all__)
    for name in P.__all__:
        assert name in funcs, name
        sig = inspect.signature(getattr(P, name))
        a = funcs[name].args
        stub_pos = [x.arg for x in a.posonlyargs + a.args]
        stub_kw = [x.arg for x in a.kwonlyargs]
        run_pos = [p.name for p in sig.parameters.values()
                   if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
        run_kw = [p.name for p in sig.parameters.values() if p.kind == p.KEYWORD_ONLY]
        assert (stub_pos, stub_kw) == (run_pos, run_kw), name
        assert getattr(P, name).__doc__, name


# --------------------------------------------------------------------------- ax=, fig=, limits, results


def test_one_axes_functions_draw_into_the_given_axes_and_return_it(six_leg_locus):
    _, L, cr = six_leg_locus
    fig = Figure()
    a, b, c = fig.subplots(1, 3)
    assert P.theta_psi(points=51, ax=a) is a
    assert P.spin(n1_values=(1.0,), steps=1, points_per_step=21, ax=b) is b
    assert P.root_locus(L, cr, ax=c) is c
    # the artists are in the given axes: θ(ψ)'s curves, the spin's curve, one collection per branch
    assert {"first", "second", "exact"} <= set(lines(a))
    assert "exact n1=1" in lines(b)
    assert len([x for x in c.collections if isinstance(x, LineCollection)]) == L.roots.shape[1]
    # nothing else was created but the locus' colour bar beside c
    assert len(main_axes(fig)) == 3 and len(fig.axes) == 4
    with pytest.raises(walker.InvalidArgumentError, match="'ax'"):
        P.spin(ax=fig)


def test_several_axes_functions_draw_into_the_given_figure_and_return_it(maps, stances, iso):
    fig = Figure()
    assert P.stability_maps(maps, fig=fig) is fig
    assert len(main_axes(fig)) == len(maps)
    fig2 = Figure()
    assert P.momentum_parabola(points=51, fig=fig2) is fig2 and "delta_l" in lines(fig2)
    with pytest.raises(walker.InvalidArgumentError, match="'fig'"):
        P.stance_boundary(stances, fig="figure")


def test_stability_maps_accept_one_stability_map_and_a_list(maps):
    m = maps["shank"]
    fig = P.stability_maps(m, color="fast_degree")
    (ax,) = main_axes(fig)
    mesh = [c for c in ax.collections if isinstance(c, QuadMesh)][0]
    ref = np.where(m.workspace == 1, m.fast_degree[0], np.nan)
    got = np.ma.filled(np.ma.asarray(mesh.get_array()).astype(float), np.nan).reshape(ref.shape)
    np.testing.assert_array_equal(got, ref)
    assert len(main_axes(P.stability_maps([maps["shank"], maps["joints"]]))) == 2
    with pytest.raises(walker.InvalidArgumentError, match="'maps'"):
        P.stability_maps(42)


def test_root_locus_default_limits_exclude_the_far_real_roots_and_contain_the_dominant_ones():
    """The MSU six-leg model has real roots near Re z = -1e4 (stiff sensors): the default frame
    excludes them, yet contains the rightmost roots at every k and the crossings."""
    model = hexapod.build_model(hexapod.msu_hexapod(), 0.162, 0.15)["model"]
    ks = np.linspace(0.0, 1000.0, 41)
    L = locus.root_locus(model, ks, threads=1)
    cr = locus.imaginary_axis_crossings(model, 0.0, 1000.0, locus=L)
    far = float(np.nanmin(L.roots.real))
    assert far < -1e3
    ax = P.root_locus(L, cr)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    assert far < 100 * x0 < 0 < x1                  # the far real root is 100x further left
    # the dominant root at each k (independently: numpy's max real part of the characteristic roots)
    for k in ks[::10]:
        z = hexapod.characteristic_roots(model, float(k)).values
        d = z[np.argmax(z.real)]
        assert x0 < d.real < x1 and y0 < d.imag < y1
    for c in cr:
        assert y0 < c["omega"] < y1
    assert ((x0, x1), (y0, y1)) == P.locus_limits(L, cr)
    # explicit limits override the default
    ax = P.root_locus(L, cr, xlim=(-30.0, 2.0), ylim=(-50.0, 50.0))
    assert ax.get_xlim() == (-30.0, 2.0) and ax.get_ylim() == (-50.0, 50.0)


def test_xlim_ylim_reach_every_function_and_bad_limits_are_rejected(maps, stances):
    ax = P.spin(n1_values=(1.0,), steps=1, points_per_step=21, xlim=(0.5, 1.5), ylim=(-1, 1))
    assert ax.get_xlim() == (0.5, 1.5) and ax.get_ylim() == (-1.0, 1.0)
    fig = P.stability_maps(maps, xlim=(0.5, 1.0), ylim=[(0.2, 0.9), None])
    a, b = main_axes(fig)
    assert a.get_xlim() == b.get_xlim() == (0.5, 1.0)
    assert a.get_ylim() == (0.9, 0.2)                 # depth stays inverted
    assert b.get_ylim() != (0.9, 0.2)
    fig = P.periodic_dependence("n1", [0.5, 1.0], xlim=(0.4, 1.1))
    assert all(x.get_xlim() == (0.4, 1.1) for x in main_axes(fig))
    fig = P.stance_boundary(stances, ylim=(0.05, 0.2))
    assert all(x.get_ylim() == (0.05, 0.2) for x in main_axes(fig))
    with pytest.raises(walker.InvalidArgumentError, match="'xlim'"):
        P.spin(xlim=(2.0, 1.0))
    with pytest.raises(walker.InvalidArgumentError, match="'ylim'"):
        P.stability_maps(maps, ylim=[(0, 1)] * 3)


def test_theta_psi_accepts_a_periodic_gait():
    g = biped.find_periodic_gait(0.7, 1.3, 1.5)
    a = P.theta_psi(g, points=51)
    b = P.theta_psi(0.7, 1.3, 1.5, points=51)
    np.testing.assert_array_equal(lines(a)["exact"].get_ydata(), lines(b)["exact"].get_ydata())


@pytest.mark.parametrize("suffix", [".png", ".pdf", ".svg"])
def test_save_marks_the_file_as_walkers_and_a_plain_savefig_is_not(tmp_path, suffix):
    fig = P.momentum_parabola(points=51)
    assert P._written_by_walker(P.save(fig, tmp_path / f"w{suffix}"))
    fig.savefig(tmp_path / f"m{suffix}")
    assert not P._written_by_walker(tmp_path / f"m{suffix}")
    (tmp_path / "t.png").write_text("not a figure")
    assert not P._written_by_walker(tmp_path / "t.png")

"""walker.hexapod.simulate / simulate_slow / Forcing against SciPy on an independently
assembled system, the energy invariant, the frequency response, and the error contract."""
from __future__ import annotations

import threading

import numpy as np
import pytest
import scipy.integrate

import walker
from walker import hexapod

from conftest import L_of, make_model, numpy_matrices, random_model_data


def first_order(data: dict, k: float) -> tuple[np.ndarray, np.ndarray]:
    """x' = A x + B f of the symmetric form, assembled in numpy (independent of walker):
    M_s z'' + D_s z' + K_s z = (-sum L_i' f_i, f_1, ..., f_N)."""
    M, D, K = numpy_matrices(data, k)
    n = M.shape[0]
    N = len(data["legs"])
    P = np.zeros((n, 3 * N))
    for i, leg in enumerate(data["legs"]):
        P[:6, 3 * i:3 * i + 3] = -L_of(leg["r"]).T
        P[6 + 3 * i:9 + 3 * i, 3 * i:3 * i + 3] = np.eye(3)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ D]])
    B = np.vstack([np.zeros((n, 3 * N)), Minv @ P])
    return A, B


def test_simulate_matches_scipy_radau_on_the_numpy_assembled_system_with_a_step_force() -> None:
    rng = np.random.default_rng(11)
    data = random_model_data(rng, 6)
    model = make_model(data)
    k = 20.0
    A, B = first_order(data, k)
    n = model.dimension
    F = np.array([0.0, 30.0, -200.0])
    f = np.zeros(3 * 6)
    f[6:9] = F  # leg 2
    q0 = np.array([0.002, 0.0, -0.001, 0.0, 0.003, 0.0])
    t = np.linspace(0.0, 0.6, 61)
    tr = hexapod.simulate(model, k, t, q0=q0, forces=[hexapod.Forcing.step(2, F, t0=0.1)],
                          rtol=1e-10, atol=1e-14)
    x0 = np.concatenate([q0, np.zeros(n - 6 + n)])

    def rhs(s, x):
        return A @ x + (B @ f if s >= 0.1 else 0.0)

    ref = np.empty((len(t), 2 * n))
    part1 = scipy.integrate.solve_ivp(rhs, (0.0, 0.1), x0, method="Radau", rtol=1e-12,
                                      atol=1e-15, jac=A, dense_output=True)
    part2 = scipy.integrate.solve_ivp(rhs, (0.1, 0.6), part1.y[:, -1], method="Radau",
                                      rtol=1e-12, atol=1e-15, jac=A, dense_output=True)
    for j, s in enumerate(t):
        ref[j] = part1.sol(s) if s <= 0.1 else part2.sol(s)
    got = np.hstack([tr.q, tr.y, tr.qdot, tr.ydot])
    scale = np.max(np.abs(ref), axis=0) + 1e-30
    assert np.max(np.abs(got - ref) / scale) < 1e-6
    # F_i = C_i y_i (1.5)
    C2 = data["legs"][2]["C"]
    np.testing.assert_allclose(tr.F[:, 6:9], tr.y[:, 6:9] @ C2.T, rtol=1e-12, atol=1e-12)
    assert tr.stats.restarts == 1 and tr.stats.steps > 0


def test_energy_never_increases_at_k0_without_forcing() -> None:
    rng = np.random.default_rng(12)
    model = make_model(random_model_data(rng, 3))
    t = np.linspace(0.0, 3.0, 301)
    tr = hexapod.simulate(model, 0.0, t, qdot0=[0.05, 0.0, 0.02, 0.1, 0.0, 0.0], rtol=1e-10)
    dE = np.diff(tr.energy)
    assert np.all(dE <= 1e-8 * tr.energy[0])
    assert tr.energy[-1] < 0.02 * tr.energy[0]


def test_harmonic_steady_state_matches_frequency_response() -> None:
    rng = np.random.default_rng(13)
    model = make_model(random_model_data(rng, 3))
    k = 5.0
    delta = hexapod.characteristic_roots(model, k).stability_degree
    w = 7.0
    a = np.array([10.0, 0.0, 40.0])
    T = 2 * np.pi / w
    t_end = np.ceil(22.0 / delta / T) * T  # e^{-delta t} < 3e-10
    t = t_end - T + np.linspace(0.0, T, 65)[:-1]
    tr = hexapod.simulate(model, k, np.concatenate([[0.0], t]),
                          forces=hexapod.Forcing.harmonic(1, a, w), rtol=1e-11, atol=1e-15)
    f = np.zeros(9, dtype=complex)
    f[3:6] = a  # f = Re(a e^{iwt})
    H = hexapod.frequency_response(model, k, w).response[:, :, 0]  # paper form == symmetric form response
    z = np.real(np.outer(np.exp(1j * w * t), H @ f))
    got = np.hstack([tr.q, tr.y])[1:]
    assert np.max(np.abs(got - z)) < 1e-6 * np.max(np.abs(z))


def test_slow_model_follows_the_full_model_for_stiff_legs() -> None:
    """Tikhonov: the q-difference to the forced slow model falls about like 1/lambda."""
    rng = np.random.default_rng(14)
    base = random_model_data(rng, 6)
    t = np.linspace(0.0, 1.0, 101)
    force = hexapod.Forcing.step(0, [0.0, 0.0, -300.0], t0=0.0)
    errs = []
    for lam in (30.0, 300.0):
        data = {"A": base["A"], "legs": [dict(leg, C=leg["C"] * lam**2, B=leg["B"] * lam)
                                         for leg in base["legs"]]}
        model = make_model(data)
        assert hexapod.is_stable(model, 2.0)
        full = hexapod.simulate(model, 2.0, t, forces=[force], rtol=1e-10, atol=1e-14)
        slow = hexapod.simulate_slow(model, 2.0, t, forces=[force], rtol=1e-10, atol=1e-14)
        late = t >= 0.2  # after the boundary layer
        errs.append(np.max(np.abs(full.q[late] - slow.q[late])) / np.max(np.abs(slow.q)))
    assert errs[1] < errs[0] / 5  # ~ 1/10 for a tenfold lambda
    assert errs[1] < 0.05


def test_forcing_profiles_evaluate_as_documented() -> None:
    s = hexapod.Forcing.step(1, [1.0, 2.0, 3.0], t0=0.5)
    assert s.kind == "step" and s.leg == 1
    np.testing.assert_array_equal(s(0.4), [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(s(0.5), [1.0, 2.0, 3.0])
    p = hexapod.Forcing.pulse(0, [0.0, 0.0, 2.0], 1.0, 0.01)
    np.testing.assert_allclose(p(1.005), [0.0, 0.0, 200.0])
    assert p.breakpoints() == pytest.approx([1.0, 1.01])
    h = hexapod.Forcing.harmonic(0, [1.0, 0.0, 0.0], 2.0, sin_amplitude=[0.0, 1.0, 0.0])
    np.testing.assert_allclose(h(0.3), [np.cos(0.6), np.sin(0.6), 0.0])
    sm = hexapod.Forcing.sampled(0, [0.0, 1.0, 2.0], [[0, 0, 0], [2, 0, 0], [0, 0, 0]])
    np.testing.assert_allclose(sm(0.25), [0.5, 0.0, 0.0])


def test_simulate_errors_name_the_argument() -> None:
    rng = np.random.default_rng(15)
    model = make_model(random_model_data(rng, 3))
    t = np.linspace(0.0, 0.1, 3)
    with pytest.raises(walker.DimensionError, match="simulate: argument 'q0'"):
        hexapod.simulate(model, 0.0, t, q0=[0.0, 0.0])
    with pytest.raises(walker.DimensionError, match="simulate: argument 'y0'"):
        hexapod.simulate(model, 0.0, t, y0=np.zeros(5))
    with pytest.raises(walker.InvalidArgumentError, match="leg"):
        hexapod.simulate(model, 0.0, t, forces=[hexapod.Forcing.step(7, [1.0, 0.0, 0.0])])
    with pytest.raises(walker.InvalidArgumentError, match="'forces'"):
        hexapod.simulate(model, 0.0, t, forces=[1.0])
    with pytest.raises(walker.InvalidArgumentError, match="'method'"):
        hexapod.simulate(model, 0.0, t, method="euler")
    with pytest.raises(walker.InvalidArgumentError, match="'k'"):
        hexapod.simulate(model, np.nan, t)
    with pytest.raises(walker.InvalidArgumentError, match="'q0'"):
        hexapod.simulate(model, 0.0, t, q0=[np.nan, 0, 0, 0, 0, 0])
    with pytest.raises(walker.InvalidArgumentError, match="duration"):
        hexapod.Forcing.pulse(0, [1.0, 0.0, 0.0], 0.0, 0.0)
    with pytest.raises(walker.SolverError) as info:
        hexapod.simulate(model, 0.0, np.linspace(0.0, 5.0, 3), qdot0=[1, 0, 0, 0, 0, 0],
                         max_steps=3)
    assert info.value.flag_name == "CV_TOO_MUCH_WORK"


def test_simulate_from_threads_releases_the_gil_and_agrees() -> None:
    rng = np.random.default_rng(16)
    model = make_model(random_model_data(rng, 6))
    t = np.linspace(0.0, 0.5, 51)
    serial = hexapod.simulate(model, 30.0, t, q0=[0.01, 0, 0, 0, 0, 0]).q
    out: list = [None] * 3

    def work(i: int) -> None:
        out[i] = hexapod.simulate(model, 30.0, t, q0=[0.01, 0, 0, 0, 0, 0]).q

    threads = [threading.Thread(target=work, args=(i,)) for i in range(3)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for q in out:
        np.testing.assert_array_equal(q, serial)

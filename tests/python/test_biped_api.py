"""walker.biped API additions: balancer_acceleration against an independent numpy Newton-Euler
solve of (1.1)/(1.2) and against finite differences of the simulation, user load-transfer laws
Λ(s) of (1.5) (callable, table, per axis), the Euler-rate maps of (4.6), simulate_balancer with
outputs after t0, reduced_rhs with full momenta (biped.md §9.2), the normalised ankle direction."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import walker
from walker import biped

M, G = 70.0, 9.81
I_B = np.array([[9.0, 0.3, -0.2], [0.3, 8.0, 0.1], [-0.2, 0.1, 3.0]])
RHO_B = np.array([0.02, -0.01, 0.1])


def skew(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def numpy_newton_euler(q, w_b, r0, a0, supports, lam):
    """(1.1) and (1.2) as one 6x6 linear system in (ω̇, R), written from biped.md §3.2, §3.3
    (fixed components), R_j = W_j R with W = E (one support) or (E - Λ, Λ) (two)."""
    Q = Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()
    rho, I, om = Q @ RHO_B, Q @ I_B @ Q.T, Q @ w_b
    Pv = np.array([0.0, 0.0, -M * G])
    W = [np.eye(3)] if len(supports) == 1 else [np.eye(3) - np.diag(lam), np.diag(lam)]
    A = np.zeros((6, 6))
    b = np.zeros(6)
    # (1.1): M ω̇ × ρ - R = -M r̈0 - M ω × (ω × ρ) + P ... i.e. R = -P + M(r̈0 + ω̇×ρ + ω×(ω×ρ))
    A[:3, :3] = -M * skew(rho)
    A[:3, 3:] = -np.eye(3)
    b[:3] = Pv - M * a0 - M * np.cross(om, np.cross(om, rho))
    # (1.2): I ω̇ + ω × I ω + M ρ × r̈0 = ρ × P - Σ (r0 - r_j) × W_j R
    A[3:, :3] = I
    A[3:, 3:] = sum(skew(r0 - rj) @ Wj for rj, Wj in zip(supports, W))
    b[3:] = np.cross(rho, Pv) - np.cross(om, I @ om) - M * np.cross(rho, a0)
    x = np.linalg.solve(A, b)
    return x[:3], x[3:], [Wj @ x[3:] for Wj in W]


@pytest.fixture
def body():
    return biped.Body(M, G, I_B, RHO_B)


@pytest.mark.parametrize("two", [False, True])
def test_balancer_acceleration_equals_an_independent_numpy_newton_euler_solve(body, two):
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        w = rng.normal(size=3)
        r0, v0, a0 = rng.normal(size=3) * 0.3 + [0, 0, 0.9], rng.normal(size=3), rng.normal(size=3)
        sup = rng.normal(size=(2 if two else 1, 3)) * 0.2
        lam = rng.uniform(0, 1, size=3) if two else None
        acc = biped.balancer_acceleration(body, q, w, np.array([r0, v0, a0]), 0.0, sup, lam)
        wd, R, Rj = numpy_newton_euler(q, w, r0, a0, sup, lam)
        assert np.allclose(acc.omega_dot, wd, rtol=0, atol=1e-11 * (1 + np.abs(wd).max()))
        assert np.allclose(acc.R, R, rtol=0, atol=1e-10 * (1 + np.abs(R).max()))
        assert acc.R_contact.shape == (len(sup), 3)
        assert np.allclose(acc.R_contact, Rj, rtol=0, atol=1e-10 * (1 + np.abs(R).max()))
        Q = Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()
        # the rotation-matrix form of the attitude gives the same numbers
        acc_Q = biped.balancer_acceleration(body, Q, w, np.array([r0, v0, a0]), 0.0, sup, lam)
        assert np.allclose(acc_Q.omega_dot, acc.omega_dot, rtol=0, atol=1e-12 * (1 + np.abs(wd).max()))
        assert np.allclose(acc.omega_dot_body, Q.T @ acc.omega_dot, rtol=0, atol=1e-12 * (1 + np.abs(wd).max()))
        assert 0 < acc.rcond <= 1


def test_balancer_acceleration_matches_finite_differences_of_the_simulation(body):
    traj = biped.bobbing_line([0, 0, 0.9], [1.0, 0, 0], [0, 0, 0.02], 6.0)
    track = biped.comfortable_gait_track(1.0, 1.0, 0.1, steps=3)
    t = np.array([0.2 - 1e-4, 0.2, 0.2 + 1e-4])
    m = biped.simulate_balancer(body, traj, track, biped.BalancerState.from_euler(0.02, -0.03, 0.0), t,
                                t0=0.0, rtol=1e-12, atol=1e-14)
    acc = biped.balancer_acceleration(body, m.q[1], m.omega_body[1], traj, 0.2, track.footholds[0])
    fd = (m.omega_body[2] - m.omega_body[0]) / 2e-4
    assert np.allclose(acc.omega_dot_body, fd, rtol=0, atol=1e-6 * (1 + np.abs(fd).max()))
    assert np.allclose(acc.R, m.R[1], rtol=1e-12, atol=1e-9)


def test_balancer_acceleration_bad_input_names_the_argument(body):
    good = dict(attitude=[1, 0, 0, 0], omega_body=[0, 0, 0], trajectory=np.eye(3), t=0.0, supports=[0, 0, 0])
    cases = [("attitude", [1, 0, 0]), ("attitude", [1, 0, np.nan, 0]), ("attitude", [2, 0, 0, 0]),
             ("omega_body", [0, 0]), ("omega_body", [0, np.nan, 0]), ("trajectory", np.zeros((2, 3))),
             ("trajectory", np.full((3, 3), np.nan)), ("supports", np.zeros((3, 3))),
             ("supports", [0, np.inf, 0]), ("t", np.nan)]
    for name, value in cases:
        kw = dict(good, **{name: value})
        with pytest.raises(walker.InvalidArgumentError, match=f"balancer_acceleration: argument '{name}'"):
            biped.balancer_acceleration(body, **kw)
    with pytest.raises(walker.InvalidArgumentError, match="argument 'weights'"):
        biped.balancer_acceleration(body, **dict(good, supports=np.zeros((2, 3))))
    with pytest.raises(walker.InvalidArgumentError, match="argument 'weights'"):
        biped.balancer_acceleration(body, **good, weights=0.5)
    with pytest.raises(walker.InvalidArgumentError, match="argument 'weights'"):
        biped.balancer_acceleration(body, **dict(good, supports=np.zeros((2, 3))), weights=[0.5, np.nan, 0.5])


def ds_run(body, transfer):
    traj = biped.uniform_line([0, 0, 0.9], [1.0, 0, 0])
    track = biped.comfortable_gait_track(1.0, 1.0, 0.1, steps=4, double_support=0.1, transfer=transfer)
    return biped.simulate_balancer(body, traj, track, biped.BalancerState.from_euler(0.02, -0.03, 0.0),
                                   np.linspace(0, 1.2, 31)), track


def test_user_callable_equal_to_a_builtin_shape_reproduces_it_to_1e_12_invariant(body):
    ref, _ = ds_run(body, "smoothstep")
    mine, track = ds_run(body, lambda s: s * s * (3 - 2 * s))
    assert track.load_transfer.is_custom and track.load_transfer.is_scalar
    assert np.abs(mine.q - ref.q).max() <= 1e-12
    assert np.abs(mine.R_leg - ref.R_leg).max() <= 1e-12 * M * G


def test_per_axis_callable_equals_the_builtin_diagonal_and_the_front_leg_carries_lambda_R_invariant(body):
    ref, _ = ds_run(body, ("cosine", "linear", "smoothstep"))
    law = biped.LoadTransfer.function(lambda s: (0.5 * (1 - np.cos(np.pi * s)), s, s * s * (3 - 2 * s)))
    assert not law.is_scalar
    mine, track = ds_run(body, law)
    assert np.abs(mine.q - ref.q).max() <= 1e-12
    assert np.abs(mine.R_leg - ref.R_leg).max() <= 1e-12 * M * G
    # inside the first double support [0.5, 0.6], leg 1 (front) carries Λ(s) R componentwise
    j = np.flatnonzero((mine.t > 0.5) & (mine.t < 0.6))
    assert len(j) > 0
    for k in j:
        s = (mine.t[k] - 0.5) / 0.1
        assert np.allclose(mine.R_leg[1, k], law(s) * mine.R[k], rtol=1e-13, atol=1e-10)


def test_table_law_equals_a_callable_with_numpy_interp_invariant(body):
    s = np.array([0.0, 0.2, 0.5, 0.9, 1.0])
    vals = np.array([[0, 0, 0], [0.1, 0.3, 0.2], [0.5, 0.5, 0.7], [0.8, 1.1, 0.9], [1, 1, 1]], dtype=float)
    table = biped.LoadTransfer.table(s, vals)
    for x in np.linspace(0, 1, 17):
        assert np.allclose(table(x), [np.interp(x, s, vals[:, k]) for k in range(3)], rtol=0, atol=1e-15)
    ref, _ = ds_run(body, lambda x: np.array([np.interp(x, s, vals[:, k]) for k in range(3)]))
    mine, _ = ds_run(body, table)
    # the two laws agree to rounding only (np.interp's formula), and the kinks of the table
    # change CVODE's step sequence: agreement to the integration tolerance (rtol 1e-10)
    assert np.abs(mine.q - ref.q).max() <= 1e-8
    scalar = biped.LoadTransfer.table([0, 1], [0, 1])
    assert scalar.is_scalar and np.allclose(scalar(0.3), 0.3)


def test_load_transfer_is_validated_once():
    with pytest.raises(walker.InvalidArgumentError, match="LoadTransfer.table: argument 's'.*strictly increasing"):
        biped.LoadTransfer.table([0, 0.5, 0.5, 1], [0, 0.2, 0.3, 1])
    with pytest.raises(walker.InvalidArgumentError, match="from 0 to 1"):
        biped.LoadTransfer.table([0.1, 1], [0, 1])
    with pytest.raises(walker.InvalidArgumentError, match=r"Lambda\(1\) = E"):
        biped.LoadTransfer.table([0, 1], [0, 0.9])
    with pytest.raises(walker.InvalidArgumentError, match="argument 'values'"):
        biped.LoadTransfer.table([0, 0.5, 1], [0, np.nan, 1])
    with pytest.raises(walker.DimensionError):
        biped.LoadTransfer.table([0, 1], np.zeros((2, 2)))
    with pytest.raises(walker.InvalidArgumentError, match=r"Lambda\(0\) = 0"):
        biped.FootprintTrack([[0, 0, 0], [1, 0, 0]], switch_times=[1.0], double_support=0.1,
                             transfer=lambda s: 0.5 + 0.5 * s)
    with pytest.raises(walker.DimensionError):
        biped.LoadTransfer.function(lambda s: (s, s))
    law = biped.LoadTransfer.function(lambda s: np.nan if 0.4 < s < 0.6 else s)
    with pytest.raises(walker.NumericalError, match="non-finite"):
        law(0.5)


def test_euler_rate_maps_round_trip_to_1e_14_and_dQ_equals_Q_skew_omega_by_finite_differences():
    rng = np.random.default_rng(11)
    for _ in range(100):
        ang = np.array([rng.uniform(-3, 3), rng.uniform(-1.3, 1.3), rng.uniform(-3, 3)])
        rates = rng.uniform(-2, 2, size=3)
        w = biped.body_rate_from_euler_rates(ang, rates)
        back = biped.euler_rates_from_body_rate(ang, w)
        assert np.abs(back - rates).max() <= 1e-14 / np.cos(ang[1]) * 4
        h = 1e-6
        Qf = lambda a: Rotation.from_euler("XYZ", a).as_matrix()  # noqa: E731  R_x(ψ) R_y(θ) R_z(φ)
        dQ = (Qf(ang + h * rates) - Qf(ang - h * rates)) / (2 * h)
        assert np.abs(Qf(ang).T @ dQ - skew(w)).max() <= 1e-8
    with pytest.raises(walker.NumericalError, match="gimbal singularity"):
        biped.euler_rates_from_body_rate([0.1, np.pi / 2, 0.2], [1.0, 0, 0])
    with pytest.raises(walker.InvalidArgumentError, match="argument 'angles'"):
        biped.euler_rates_from_body_rate([0.1, np.nan, 0.2], [1.0, 0, 0])
    with pytest.raises(walker.DimensionError):
        biped.body_rate_from_euler_rates([0.1, 0.2], [1.0, 0, 0])


def test_simulate_balancer_outputs_after_t0_equal_those_of_a_run_reporting_t0_invariant(body):
    traj = biped.uniform_line([0, 0, 0.9], [1.0, 0, 0])
    track = biped.comfortable_gait_track(1.0, 1.0, 0.1, steps=4, double_support=0.1)
    init = biped.BalancerState.from_euler(0.02, -0.03, 0.0, [0.1, 0, 0])
    times = np.linspace(0, 1.25, 26)
    ref = biped.simulate_balancer(body, traj, track, init, times)
    late = biped.simulate_balancer(body, traj, track, init, times[16:], t0=0.0)
    assert np.allclose(late.t, times[16:])
    assert np.abs(late.q - ref.q[16:]).max() <= 1e-9
    assert np.abs(late.R_leg - ref.R_leg[:, 16:]).max() <= 1e-9 * M * G
    with pytest.raises(walker.InvalidArgumentError, match="argument 'times'.*before the initial time"):
        biped.simulate_balancer(body, traj, track, init, times, t0=0.5)


def test_reduced_rhs_with_full_momenta_equals_the_comfortable_form_and_the_closed_form_of_section_9_2():
    p = biped.ReducedParams(0.7, 0.4, 1.3, lx0=0.05, ly0=-0.02, lz=0.1)
    y = np.array([0.2, -0.3, 0.4])
    for tau in (0.1, 1.3, 2.7):
        l = biped.momentum(tau, p)
        assert np.array_equal(biped.reduced_rhs(tau, y, p, momentum=l), biped.reduced_rhs(tau, y, p))
    l = np.array([0.3, -0.8, 0.25])
    th, ps = y[0], y[1]
    f = biped.reduced_rhs(0.0, y, p, momentum=l)
    K0, n0, n1 = 1.3, 0.7, 0.4
    expect = [n0 * (l[1] * np.cos(ps) + l[2] * np.sin(ps)),
              n1 * l[0] + n0 * (l[1] * np.sin(ps) - l[2] * np.cos(ps)) * np.tan(th),
              n1 * (K0 - 1) * l[0] * np.sin(th)
              + n0 * (l[2] * np.cos(ps) - l[1] * np.sin(ps)) * (np.sin(th) ** 2 + K0 * np.cos(th) ** 2) / np.cos(th)]
    assert np.allclose(f, expect, rtol=1e-14, atol=1e-15)
    with pytest.raises(walker.InvalidArgumentError, match="reduced_rhs: argument 'momentum'"):
        biped.reduced_rhs(0.0, y, p, momentum=[0, np.nan, 0])
    with pytest.raises(walker.DimensionError):
        biped.reduced_rhs(0.0, y, p, momentum=[0, 0])


def test_three_link_ik_normalises_a_non_unit_ankle_direction_zero_or_nan_raises():
    hip, foot, c = [0, 0, 0.9], [0.1, 0.05, 0], np.array([0.1, 0, 1.0])
    unit = biped.three_link_ik(hip, foot, 0.45, 0.4, 0.08, c / np.linalg.norm(c))
    for k in (0.3, 7.0):
        j = biped.three_link_ik(hip, foot, 0.45, 0.4, 0.08, k * c)
        assert np.allclose(j["ankle"], unit["ankle"], rtol=0, atol=1e-15)
        assert np.allclose(j["knee"], unit["knee"], rtol=0, atol=1e-14)
    for bad in ([0, 0, 0], [0, np.nan, 1]):
        with pytest.raises(walker.InvalidArgumentError, match="three_link_ik: argument 'ankle_direction'"):
            biped.three_link_ik(hip, foot, 0.45, 0.4, 0.08, bad)


def test_a_run_ending_inside_double_support_keeps_lambda_of_the_full_phase_invariant(body):
    """Λ(s), s = (t - t_i)/τ_ds, over the full double-support duration: a run whose last output
    falls inside a double-support phase reports the same motion as a longer run."""
    traj = biped.uniform_line([0, 0, 0.9], [1.0, 0, 0])
    track = biped.comfortable_gait_track(1.0, 1.0, 0.1, steps=4, double_support=0.1, transfer="cosine")
    init = biped.BalancerState.from_euler(0.02, -0.03, 0.0)
    short = biped.simulate_balancer(body, traj, track, init, [0.0, 0.53, 0.56])
    long = biped.simulate_balancer(body, traj, track, init, [0.0, 0.53, 0.56, 0.9])
    assert np.abs(short.R_leg - long.R_leg[:, :3]).max() <= 1e-9 * M * G
    s = (0.56 - 0.5) / 0.1
    lam = 0.5 * (1 - np.cos(np.pi * s))
    assert np.allclose(short.R_leg[1, 2], lam * short.R[2], rtol=1e-13, atol=1e-10)

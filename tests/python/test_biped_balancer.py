"""walker.biped, the 3-D balancer: against an independent SciPy DOP853 integration of (1.4)
written here from the theory page (biped.md §3.4), the link to the reduced model (4.7), closed
forms (3.1), (4.5), §5/§6 quantities, threads, and bad input."""
import threading

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

import walker
from walker import biped

M, G, V, T = 70.0, 9.81, 1.2, 1.2
T0 = T / 4
P = M * G


def link_case(n0=1.0, n1=1.0, K0=2.0):
    A = P * V * T0**3 / n0
    return A, A / K0, n1 * A / (P * T0**2)


def skew(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def scipy_balancer(body_I, rho_b, traj, feet, switch, q0, w0, t_eval, rtol=1e-12):
    """(1.4) in the weighted form of biped.md §3, single support, integrated with DOP853 on the
    state (rotation vector-free: quaternion (w, x, y, z), omega_b); feet[k] carries [switch[k], switch[k+1])."""
    Pv = np.array([0.0, 0.0, -P])

    def rhs(t, y, foot):
        q = y[:4] / np.linalg.norm(y[:4])
        w = y[4:]
        Q = Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()
        r, _, a = traj(t)
        rho = Q @ rho_b
        I = Q @ body_I @ Q.T
        om = Q @ w
        s = foot - r
        drive = -Pv + M * a + M * np.cross(om, np.cross(om, rho))
        A = I + M * skew(s) @ skew(rho)
        b = np.cross(rho, Pv - M * a) - np.cross(om, I @ om) + np.cross(s, drive)
        wdot = Q.T @ np.linalg.solve(A, b)
        qd = 0.5 * np.array([-q[1] * w[0] - q[2] * w[1] - q[3] * w[2],
                             q[0] * w[0] + q[2] * w[2] - q[3] * w[1],
                             q[0] * w[1] + q[3] * w[0] - q[1] * w[2],
                             q[0] * w[2] + q[1] * w[1] - q[2] * w[0]])
        return np.concatenate([qd, wdot])

    y = np.concatenate([q0, w0])
    out = []
    for k in range(len(feet)):
        ta, tb = switch[k], switch[k + 1]
        sel = t_eval[(t_eval >= ta) & ((t_eval < tb) | ((k == len(feet) - 1) & (t_eval <= tb)))]
        sol = solve_ivp(rhs, (ta, tb), y, method="DOP853", rtol=rtol, atol=rtol * 1e-2,
                        t_eval=sel, dense_output=False, args=(feet[k],))
        out.append(sol.y.T)
        y = solve_ivp(rhs, (ta, tb), y, method="DOP853", rtol=rtol, atol=rtol * 1e-2,
                      args=(feet[k],)).y[:, -1]
    return np.vstack(out)


def test_simulate_balancer_vs_scipy_dop853_on_the_same_equations_rho_nonzero_bobbing():
    I = np.array([[9.0, 0.3, -0.2], [0.3, 8.0, 0.1], [-0.2, 0.1, 3.0]])
    rho_b = np.array([0.01, -0.02, 0.05])
    body = biped.Body(M, G, I, rho=rho_b)
    traj = biped.bobbing_line([0, 0, 0.9], [1.0, 0, 0], [0, 0, 0.02], 2 * np.pi / 0.6)
    track = biped.comfortable_gait_track(1.0, 1.2, 0.1, steps=3)
    x0 = biped.BalancerState.from_euler(0.02, -0.03, 0.0, [0.1, -0.2, 0.05])
    t = np.linspace(0.0, 1.4, 29)
    m = biped.simulate_balancer(body, traj, track, x0, t, rtol=1e-12, atol=1e-14)
    feet = track.footholds
    switch = np.concatenate([[0.0], track.switch_times, [1.4]])
    ref = scipy_balancer(I, rho_b, traj, feet, switch, x0.q, x0.omega_body, t)
    qref = ref[:, :4] / np.linalg.norm(ref[:, :4], axis=1)[:, None]
    qref *= np.sign(qref[:, :1])
    assert np.max(np.abs(m.q - qref)) < 1e-8
    assert np.max(np.abs(m.omega_body - ref[:, 4:])) < 1e-7
    assert m.R.shape == (29, 3) and m.R_leg.shape == (2, 29, 3)
    np.testing.assert_allclose(m.R_leg.sum(axis=0), m.R, rtol=0, atol=1e-9 * P)


def test_balancer_reproduces_reduced_model_euler_angles_link_spec_10():
    A, C, y0 = link_case()
    gait = biped.find_periodic_gait(1.0, 1.0, 2.0)
    body = biped.Body.symmetric(M, G, A, C)
    L0 = [P * y0 * T0 * (0 - 1), P * V * T0**2 * (gait.ly0 + 1 / 3), 0.0]
    Q0 = Rotation.from_euler("XYZ", [gait.psi0, gait.theta0, 0.0]).as_matrix()   # R_x R_y R_z
    x0 = biped.BalancerState.from_momentum(body, Q0, L0)
    taus = np.linspace(0, 8, 81)
    m = biped.simulate_balancer(body, biped.comfortable_line(0.0, 0.9, V),
                                biped.comfortable_gait_track(V, T, y0, steps=5), x0, taus * T0,
                                rtol=1e-12, atol=1e-14)
    r = biped.integrate_reduced(gait.params, gait.theta0, gait.psi0, 0.0, taus)
    theta, psi, phi = r.theta, r.psi, r.phi
    assert np.max(np.abs(m.theta - theta)) < 1e-9
    assert np.max(np.abs(m.psi - psi)) < 1e-9
    assert np.max(np.abs(m.phi - phi)) < 1e-9
    # L follows (4.5) and R = -P exactly (rho = 0, uniform line)
    dlx, dly = biped.delta_l(taus)
    np.testing.assert_allclose(m.L[:, 0] / (P * y0 * T0), dlx, atol=1e-8)
    np.testing.assert_allclose(m.L[:, 1] / (P * V * T0**2), gait.ly0 + dly, atol=1e-8)
    np.testing.assert_allclose(m.R, np.tile([0, 0, P], (len(taus), 1)), rtol=0, atol=1e-12 * P)


def test_standing_still_closed_form_3_1_any_inertia():
    rng = np.random.default_rng(2)
    X = rng.normal(size=(3, 3))
    body = biped.Body(50.0, G, X @ X.T + np.eye(3))
    r0, foot = np.array([0.1, -0.05, 1.0]), np.array([0.0, 0.02, 0.0])
    track = biped.FootprintTrack([foot], [0])
    t = np.linspace(0, 2, 11)
    m = biped.simulate_balancer(body, biped.uniform_line(r0, [0, 0, 0]), track,
                                biped.BalancerState.from_euler(0.1, 0.2, 0.3, [0.2, -0.1, 0.4]), t,
                                rtol=1e-11, atol=1e-13)
    for j, tj in enumerate(t):
        exact = biped.standing_still_momentum(body, r0, foot, m.L[0], tj)
        assert np.linalg.norm(m.L[j] - exact) <= 1e-9 * np.linalg.norm(exact)


def test_feasibility_and_leg_torques_closed_forms_spec_5_6():
    A, C, y0 = link_case()
    body = biped.Body.symmetric(M, G, A, C)
    track = biped.comfortable_gait_track(V, T, y0, steps=4)
    t = np.linspace(0, T, 49)
    m = biped.simulate_balancer(body, biped.comfortable_line(0, 0.9, V), track, biped.BalancerState(), t)
    f = biped.gait_feasibility(m, track, friction=0.5)
    assert f["feasible"]
    loaded = m.foothold >= 0
    np.testing.assert_allclose(f["friction_margin"][loaded], 0.5 * P, rtol=1e-12)
    assert np.all(np.isnan(f["friction_margin"][~loaded]))
    short = biped.gait_feasibility(m, track, friction=0.5, leg_lengths=[0.45, 0.45])
    assert not short["feasible"] and not np.isnan(short["reach"]["first_violation"])
    fwd = biped.leg_motion(m, track, 0, [0.6, 0.55])
    back = biped.leg_motion(m, track, 0, [0.6, 0.55], knee="bird")
    on = fwd["loaded"] == 1
    np.testing.assert_array_equal(fwd["hip_torque"], back["hip_torque"])
    hip = np.cross(m.r0[on] - fwd["foot"][on], m.R_leg[0][on])
    np.testing.assert_allclose(fwd["hip_torque"][on], hip, rtol=1e-12, atol=1e-12 * P)
    assert np.all(fwd["hip_torque"][~on] == 0)
    j = biped.two_link_ik(m.r0[on][0], fwd["foot"][on][0], 0.6, 0.55)
    diff = fwd["knee_torque"][on][0] - back["knee_torque"][on][0]
    np.testing.assert_allclose(diff, 2 * j["h"] * np.cross(j["b_hat"], m.R_leg[0][on][0]), atol=1e-10 * P)


def test_find_periodic_motion_has_the_reduced_natural_ly0():
    A, C, y0 = link_case()
    body = biped.Body.symmetric(M, G, A, C)
    track = biped.comfortable_gait_track(V, T, y0, steps=4)
    L0 = [-P * y0 * T0, P * V * T0**2 * (-2 / 315 + 1 / 3), 0.0]
    guess = biped.BalancerState.from_momentum(body, np.eye(3), L0)
    p = biped.find_periodic_motion(body, biped.comfortable_line(0, 0.9, V), track, 0.0, T, guess)
    assert p["residual"] < 1e-10
    q = p["initial"].q
    Q = Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()
    L = Q @ (body.inertia @ p["initial"].omega_body)
    ly0 = L[1] / (P * V * T0**2) - 1 / 3
    assert abs(ly0 - biped.find_periodic_gait(1.0, 1.0, 2.0).ly0) < 1e-8


def test_event_located_distance_switching_closed_form():
    body = biped.Body.symmetric(70.0, G, 10.0, 4.0)
    feet = [[0.1, 0.1, 0], [0.5, -0.1, 0], [0.95, 0.1, 0]]
    track = biped.FootprintTrack(feet, [0, 1, 0], switch_distance=0.2, double_support=0.05)
    m = biped.simulate_balancer(body, biped.comfortable_line(0, 0.9, 1.1), track, biped.BalancerState(),
                                np.linspace(0, 1.2, 13))
    starts = [p.t_begin for p in m.phases if p.double_support]
    np.testing.assert_allclose(starts, [(0.1 + 0.2) / 1.1, (0.5 + 0.2) / 1.1], atol=1e-9)


def test_spline_trajectory_reproduces_cubic():
    t = np.array([0, 0.3, 0.5, 1.1, 1.4, 2.0])
    pts = np.stack([1 + t - t**3, 0.5 * t**2, np.zeros_like(t)], axis=1)
    s = biped.spline_trajectory(t, pts)
    r, v, a = s(0.8)
    np.testing.assert_allclose(r, [1 + 0.8 - 0.8**3, 0.32, 0], atol=1e-12)
    np.testing.assert_allclose(v, [1 - 3 * 0.64, 0.8, 0], atol=1e-11)
    np.testing.assert_allclose(a, [-6 * 0.8, 1.0, 0], atol=1e-9)


def test_simulate_balancer_threads_release_the_gil_and_agree():
    A, C, y0 = link_case()
    body = biped.Body.symmetric(M, G, A, C)
    track = biped.comfortable_gait_track(V, T, y0, steps=12)
    traj = biped.comfortable_line(0, 0.9, V)
    t = np.linspace(0, 5 * T, 201)
    results = [None] * 4

    def run(i):
        results[i] = biped.simulate_balancer(body, traj, track, biped.BalancerState.from_euler(0.01 * i, 0, 0), t).euler

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for i in range(4):
        serial = biped.simulate_balancer(body, traj, track, biped.BalancerState.from_euler(0.01 * i, 0, 0), t).euler
        np.testing.assert_array_equal(results[i], serial)


def test_balancer_bad_input_raises_named_errors():
    with pytest.raises(ValueError, match="positive definite"):
        biped.Body(1.0, G, np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="inertia"):
        biped.Body(1.0, G, np.eye(2))
    with pytest.raises(ValueError, match="out of time order"):
        biped.FootprintTrack(np.zeros((3, 3)), [0, 1, 0], 0.0, [0.5, 0.4])
    with pytest.raises(walker.InvalidArgumentError, match="transfer"):
        biped.comfortable_gait_track(1.0, 1.0, 0.1, transfer="quadratic")
    a, Mm = 2.0, 10.0
    singular = biped.Body(Mm, G, np.diag([a, a, 1.0]), rho=[0, 0, -a / Mm])
    one = biped.FootprintTrack([[0.0, 0.0, 0.0]], [0])
    with pytest.raises(walker.NumericalError, match="near singular"):
        biped.simulate_balancer(singular, biped.uniform_line([0, 0, 1], [0, 0, 0]), one, biped.BalancerState(), [0, 1])
    with pytest.raises(ValueError, match="unreachable"):
        biped.two_link_ik([0, 0, 1], [0, 0, 0], 0.3, 0.3)
    with pytest.raises(ValueError, match="unit quaternion"):
        biped.simulate_balancer(biped.Body.symmetric(1, G, 1, 1), biped.uniform_line([0, 0, 1], [0, 0, 0]), one,
                                biped.BalancerState([2, 0, 0, 0]), [0, 1])
    with pytest.raises(ValueError, match="knee"):
        biped.two_link_ik([0, 0, 1], [0.1, 0, 0], 0.6, 0.6, knee="sideways")

"""Biped walking: Beletsky's "balancer" (C++ ``walker::biped``).

V. V. Beletsky, *Dynamics of biped walking*; equations as corrected in ``biped.md``. A heavy
rigid body (the balancer) carries, at its suspension point O, two massless legs; the motion
of O and the footprint track are prescribed and the attitude follows from the dynamics. This
module covers the general 3-D hybrid model (sections 1–3 of the paper) and the *comfortable
gait* of section 4: O moves uniformly along x, the footholds alternate at ±y0, and the body
is dynamically symmetric (A = B, C).

The 3-D balancer (biped.md §3–§7, §10)
    :class:`Body` (mass, g, any SPD inertia tensor about O, the offset ρ to the centre of
    mass); suspension trajectories r0(t) built in C++ (:func:`uniform_line`,
    :func:`comfortable_line` (4.1), :func:`bobbing_line`, :func:`spline_trajectory` through
    sampled points), :class:`SuspensionTrajectory`; the footprint track and phase schedule
    (:class:`FootprintTrack`: footholds, switch times or a state-dependent switch distance
    located by CVODE's events, double support with the load-transfer weights Λ(t) of (1.5):
    built-in shapes or any user law, a callable or a sampled table (:class:`LoadTransfer`);
    :func:`comfortable_gait_track` (4.2) with (4.4) by default; :class:`Phase`);
    :func:`simulate_balancer` — (1.4) in its weighted form, quaternion attitude, integrated
    phase by phase on CVODE from t0 (outputs may start later) (:class:`BalancerState`,
    :class:`BalancerMotion`: q, Q, ψ θ φ, ω, L, r0, the reactions (1.1) per leg);
    :func:`balancer_acceleration` — (1.1), (1.2) at one state, time and support set: ω̇ and
    the reactions (:class:`BalancerAcceleration`); the Euler-rate maps of (4.6)
    :func:`body_rate_from_euler_rates`, :func:`euler_rates_from_body_rate`;
    :func:`gait_feasibility` — no lift-off, friction
    cone (2.1), push condition (2.2), reachability, first violation times and the verdict;
    legs (§6): :func:`two_link_ik`, :func:`three_link_ik` (knee "forward"/"human" or
    "backward"/"bird"), :func:`leg_motion` (joints and joint torques (2.3) over a motion),
    :func:`friction_margin`, :func:`push_quantity`; standing still (3.1)
    :func:`standing_still_momentum`; :func:`find_periodic_motion` — periodic 3-D gaits
    (the state after half a period, mirrored y → −y, returns).

The comfortable gait (biped.md §8)
    :func:`delta_l` — the zero-mean periodic part (Δl_x, Δl_y) of the dimensionless angular
    momentum (4.5), period 4 in the dimensionless time τ = (t − t_i)/T0, T0 = T/4 (kinks at
    even τ, where the support changes); :func:`delta_l_derivative`; the feasibility
    condition (4.4) Δ0 = −VT/4 (:func:`feasible_offset`, :func:`is_feasible`); the
    dimensionless parameters n0 = PVT0³/A, n1 = Py0T0²/A, K0 = A/C of (4.7) from physical
    data (:class:`GaitPhysical`, :func:`dimensionless_parameters`, :class:`GaitParameters`).

The reduced Euler-angle equations (4.7) (§9)
    :class:`ReducedParams` (n0, n1, K0 and the mean momenta l_x⁰, l_y⁰, l_z);
    :func:`reduced_rhs` — (θ', ψ', φ') (with the comfortable gait's momenta, or with given
    full momenta ``momentum=(l_x, l_y, l_z)``, biped.md §9.2) with ψ the lateral tilt about x, θ the pitch about the
    intermediate y axis, φ the spin about the body axis z'; the exact linear form of the
    motion of the symmetry axis e = (sin θ, −cos θ sin ψ, cos θ cos ψ), e' = Ω(τ) × e,
    Ω = (n1 l_x, n0 l_y, n0 l_z) (:func:`axis_omega`, :func:`axis_from_angles`,
    :func:`angles_from_axis`, :func:`phi_rate`), integrated by Taylor series on each half
    period (:func:`propagate_axis`, :func:`axis_fundamental_matrix`, options
    :class:`TaylorOptions`); :func:`integrate_reduced` — θ, ψ, φ at given times
    (:class:`ReducedTrajectory`, unpacks as ``tau, theta, psi, phi``).
    Near θ = ±π/2 (the Euler-angle singularity of (4.7)): the axis form is regular, so an
    axis that comes close to a pole and turns back is integrated accurately (θ never NaN);
    an axis that passes a pole raises :class:`walker.NumericalError` naming θ and τ (also
    from :func:`find_periodic_gait`); |θ0| >= π/2 is an :class:`walker.InvalidArgumentError`.

The natural periodic solution (§10)
    :func:`find_periodic_gait` — for given n0, n1, K0 and θ0 the mean momentum l_y⁰ and the
    initial tilt ψ0 with θ(τ + 2) = θ(τ), ψ(τ + 2) = −ψ(τ), i.e. the half-period conditions
    θ(2) = θ0, ψ(2) = −ψ0 (:func:`half_period_residual`); by Newton with the exact Jacobian
    (default) or by the paper's fixed-point iteration of (4.8) (:class:`PeriodicOptions`).
    The result (:class:`PeriodicGait`) carries l_y⁰, ψ0, the spin per step Δφ = φ(2) − φ0,
    the residual and the iteration count; :func:`sample` gives θ, ψ, φ along it.
    :func:`monodromy_matrix` Φ(4) = (S Φ(2))² and :func:`floquet_multipliers` (a (3,)
    complex array); a gait carries both as :attr:`PeriodicGait.monodromy` and
    :attr:`PeriodicGait.floquet_multipliers`, computed on first access and cached.

The paper's analytic approximations (§11)
    First approximation (4.10) :func:`theta_first`, :func:`psi_first`; the mean momentum
    :func:`ly0_first` −(2/315) n1² and :func:`ly0_first_resummed`; the second approximation
    (4.11) (with the corrected 1728) :func:`theta_second_correction`,
    :func:`psi_second_correction`, :func:`theta_second`, :func:`psi_second`; the spin (4.12)
    with its continuation (4.13) :func:`phi_approx` and Δφ = (2/45) n0 n1 (1 − 2K0)
    :func:`delta_phi_approx`. Every function of τ is vectorised: ``tau`` may be a float
    (a float is returned) or an array of any shape (an array of that shape is returned), and
    is continued over the whole line by the rules of §11 (θ(τ) → θ(ξ), ψ(τ) → −ψ(ξ),
    ξ = τ − 2 on [2, 4); φ by (4.13)).

Arrays are numpy arrays in and out. Bad input raises :class:`walker.InvalidArgumentError`
(a :class:`ValueError`; :class:`walker.DimensionError` for shapes) naming the function and
the argument; the Euler angles reaching their singularity θ = ±π/2 raises
:class:`walker.NumericalError` (a :class:`RuntimeError`), a periodic search that does not
converge :class:`walker.SolverError`. Integrations, searches and vectorised evaluations
release the GIL; every object is an immutable value, so Python threads may share them.
"""
from ._core.biped import (  # noqa: F401
    BalancerAcceleration,
    BalancerMotion,
    BalancerState,
    Body,
    FootprintTrack,
    LoadTransfer,
    Phase,
    SuspensionTrajectory,
    balancer_acceleration,
    body_rate_from_euler_rates,
    euler_rates_from_body_rate,
    bobbing_line,
    comfortable_gait_track,
    comfortable_line,
    find_periodic_motion,
    friction_margin,
    gait_feasibility,
    leg_motion,
    push_quantity,
    simulate_balancer,
    spline_trajectory,
    standing_still_momentum,
    three_link_ik,
    two_link_ik,
    uniform_line,
    GaitParameters,
    GaitPhysical,
    HalfPeriodResidual,
    PeriodicGait,
    PeriodicOptions,
    ReducedParams,
    ReducedTrajectory,
    TaylorOptions,
    angles_from_axis,
    axis_from_angles,
    axis_fundamental_matrix,
    axis_omega,
    delta_l,
    delta_l_derivative,
    delta_phi_approx,
    dimensionless_parameters,
    feasible_offset,
    find_periodic_gait,
    floquet_multipliers,
    half_period_residual,
    integrate_reduced,
    is_feasible,
    ly0_first,
    ly0_first_resummed,
    momentum,
    monodromy_matrix,
    phi_approx,
    phi_rate,
    propagate_axis,
    psi_first,
    psi_second,
    psi_second_correction,
    reduced_rhs,
    sample,
    theta_first,
    theta_second,
    theta_second_correction,
)

__all__ = [
    # the 3-D balancer (§3–§7)
    "Body",
    "SuspensionTrajectory",
    "uniform_line",
    "comfortable_line",
    "bobbing_line",
    "spline_trajectory",
    "Phase",
    "LoadTransfer",
    "FootprintTrack",
    "comfortable_gait_track",
    "BalancerState",
    "BalancerMotion",
    "simulate_balancer",
    "BalancerAcceleration",
    "balancer_acceleration",
    "body_rate_from_euler_rates",
    "euler_rates_from_body_rate",
    "standing_still_momentum",
    "gait_feasibility",
    "friction_margin",
    "push_quantity",
    "two_link_ik",
    "three_link_ik",
    "leg_motion",
    "find_periodic_motion",
    # the comfortable gait (§8)
    "delta_l",
    "delta_l_derivative",
    "feasible_offset",
    "is_feasible",
    "GaitPhysical",
    "GaitParameters",
    "dimensionless_parameters",
    # the reduced equations (4.7) (§9)
    "ReducedParams",
    "TaylorOptions",
    "momentum",
    "axis_omega",
    "axis_from_angles",
    "angles_from_axis",
    "reduced_rhs",
    "phi_rate",
    "propagate_axis",
    "axis_fundamental_matrix",
    "ReducedTrajectory",
    "integrate_reduced",
    # the natural periodic solution (§10)
    "HalfPeriodResidual",
    "half_period_residual",
    "PeriodicOptions",
    "PeriodicGait",
    "find_periodic_gait",
    "sample",
    "monodromy_matrix",
    "floquet_multipliers",
    # the analytic approximations (§11)
    "theta_first",
    "psi_first",
    "ly0_first",
    "ly0_first_resummed",
    "theta_second_correction",
    "psi_second_correction",
    "theta_second",
    "psi_second",
    "phi_approx",
    "delta_phi_approx",
]


# ------------------------------------------------------------ PeriodicGait: Floquet data (§10)

_floquet_cache: dict = {}  # id(gait) -> (monodromy, multipliers); entries leave with their gait


def _floquet_data(gait: PeriodicGait):
    key = id(gait)
    data = _floquet_cache.get(key)
    if data is None:
        import weakref

        import numpy as _np
        monodromy = _np.array(monodromy_matrix(gait.params, taylor=gait.taylor), dtype=float)
        multipliers = _np.array(floquet_multipliers(monodromy), dtype=complex)
        monodromy.setflags(write=False)
        multipliers.setflags(write=False)
        data = (monodromy, multipliers)
        # two threads may both compute it: the results are equal and one is kept
        data = _floquet_cache.setdefault(key, data)
        weakref.finalize(gait, _floquet_cache.pop, key, None)
    return data


def _monodromy(self: PeriodicGait):
    """The monodromy matrix Φ(4) = (S Φ(2))², S = diag(1, −1, 1), of the axis form at this gait
    (biped.md §10): a read-only (3, 3) float array, ``monodromy_matrix(gait.params,
    taylor=gait.taylor)``, computed on first access and cached. At the natural l_y⁰ it is the
    identity up to the integration error."""
    return _floquet_data(self)[0]


def _floquet_multipliers(self: PeriodicGait):
    """The Floquet multipliers of this gait: the eigenvalues of :attr:`monodromy`, a read-only
    (3,) complex array, ``floquet_multipliers(gait.monodromy)``, computed on first access and
    cached."""
    return _floquet_data(self)[1]


PeriodicGait.monodromy = property(_monodromy, doc=_monodromy.__doc__)
PeriodicGait.floquet_multipliers = property(_floquet_multipliers, doc=_floquet_multipliers.__doc__)

# pybind11 writes every Eigen vector as '"[3, 1]"'; the array returned has shape (3,)
floquet_multipliers.__doc__ = (floquet_multipliers.__doc__ or "").replace(
    'numpy.complex128], "[3, 1]"]', 'numpy.complex128], "(3,)"]', 1)

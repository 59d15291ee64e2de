"""
Biped walking: the balancer model (Beletsky)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BalancerAcceleration', 'BalancerMotion', 'BalancerState', 'Body', 'FootprintTrack', 'GaitParameters', 'GaitPhysical', 'HalfPeriodResidual', 'LoadTransfer', 'PeriodicGait', 'PeriodicOptions', 'Phase', 'ReducedParams', 'ReducedTrajectory', 'SuspensionTrajectory', 'TaylorOptions', 'angles_from_axis', 'axis_from_angles', 'axis_fundamental_matrix', 'axis_omega', 'balancer_acceleration', 'bobbing_line', 'body_rate_from_euler_rates', 'comfortable_gait_track', 'comfortable_line', 'delta_l', 'delta_l_derivative', 'delta_phi_approx', 'dimensionless_parameters', 'euler_rates_from_body_rate', 'feasible_offset', 'find_periodic_gait', 'find_periodic_motion', 'floquet_multipliers', 'friction_margin', 'gait_feasibility', 'half_period_residual', 'integrate_reduced', 'is_feasible', 'leg_motion', 'ly0_first', 'ly0_first_resummed', 'momentum', 'monodromy_matrix', 'phi_approx', 'phi_rate', 'propagate_axis', 'psi_first', 'psi_second', 'psi_second_correction', 'push_quantity', 'reduced_rhs', 'sample', 'simulate_balancer', 'spline_trajectory', 'standing_still_momentum', 'theta_first', 'theta_second', 'theta_second_correction', 'three_link_ik', 'two_link_ik', 'uniform_line']
class GaitPhysical:
    """
    Physical data of the comfortable gait (SI units): weight P = Mg [N] > 0, speed V of the
    suspension point O along x [m/s] >= 0, gait period T (two steps) [s] > 0 (T0 = T/4),
    half track width y0 [m] >= 0, equatorial and polar moments of inertia about O, A and C
    [kg m²] > 0. Checked by dimensionless_parameters.
    """
    def __init__(self, *, P: typing.SupportsFloat | typing.SupportsIndex, V: typing.SupportsFloat | typing.SupportsIndex, T: typing.SupportsFloat | typing.SupportsIndex, y0: typing.SupportsFloat | typing.SupportsIndex, A: typing.SupportsFloat | typing.SupportsIndex, C: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def A(self) -> float:
        """
        Equatorial moment of inertia about O [kg m²].
        """
    @property
    def C(self) -> float:
        """
        Polar moment of inertia about O [kg m²].
        """
    @property
    def P(self) -> float:
        """
        Weight P = Mg [N].
        """
    @property
    def T(self) -> float:
        """
        Gait period (two steps) [s]; T0 = T/4.
        """
    @property
    def V(self) -> float:
        """
        Speed of the suspension point along x [m/s].
        """
    @property
    def y0(self) -> float:
        """
        Half track width [m].
        """
class ReducedParams:
    """
    Parameters of the reduced equations (4.7): n0, n1, K0 = A/C (> 0) and the mean
    dimensionless momenta l_x⁰, l_y⁰ and l_z (constant); l = l⁰ + Δl(τ) with Δl of (4.5).
    All finite (checked at construction); the natural periodic gait has l_x⁰ = l_z = 0.
    
    ReducedParams(n0, n1, K0, *, lx0=0, ly0=0, lz=0): lx0, ly0, lz are l_x⁰, l_y⁰, l_z.
    """
    def __eq__(self, other: typing.Any) -> bool:
        """
        True when other is a ReducedParams with all six fields equal.
        """
    def __hash__(self) -> int:
        """
        Hash of the six fields (consistent with __eq__; the fields are read-only).
        """
    def __init__(self, n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex, K0: typing.SupportsFloat | typing.SupportsIndex, *, lx0: typing.SupportsFloat | typing.SupportsIndex = 0.0, ly0: typing.SupportsFloat | typing.SupportsIndex = 0.0, lz: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def replace(self, *, n0: typing.Any = None, n1: typing.Any = None, K0: typing.Any = None, lx0: typing.Any = None, ly0: typing.Any = None, lz: typing.Any = None) -> ReducedParams:
        """
        A copy with the given fields changed (each of n0, n1, K0, lx0, ly0, lz: None keeps
        the current value); validated like the constructor.
        """
    @property
    def K0(self) -> float:
        """
        K0 = A/C of (4.7).
        """
    @property
    def lx0(self) -> float:
        """
        Mean momentum l_x⁰ (dimensionless).
        """
    @property
    def ly0(self) -> float:
        """
        Mean momentum l_y⁰ (dimensionless).
        """
    @property
    def lz(self) -> float:
        """
        Momentum l_z (constant, dimensionless).
        """
    @property
    def n0(self) -> float:
        """
        n0 = P V T0³/A of (4.7).
        """
    @property
    def n1(self) -> float:
        """
        n1 = P y0 T0²/A of (4.7).
        """
class GaitParameters:
    """
    The dimensionless parameters of (4.7): n0 = P V T0³/A, n1 = P y0 T0²/A, K0 = A/C.
    """
    def __init__(self, *, n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex, K0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def reduced_params(self, *, lx0: typing.SupportsFloat | typing.SupportsIndex = 0.0, ly0: typing.SupportsFloat | typing.SupportsIndex = 0.0, lz: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> ReducedParams:
        """
        ReducedParams with these n0, n1, K0 and the given mean momenta lx0, ly0, lz
        (l_x⁰, l_y⁰, l_z of (4.7), dimensionless).
        """
    @property
    def K0(self) -> float:
        """
        K0 = A/C (dimensionless).
        """
    @property
    def n0(self) -> float:
        """
        n0 = P V T0³/A (dimensionless).
        """
    @property
    def n1(self) -> float:
        """
        n1 = P y0 T0²/A (dimensionless).
        """
class TaylorOptions:
    """
    Controls of the Taylor-series integrator of the axis form e' = Ω(τ) × e: a series ends
    when three consecutive terms are below tolerance·|sum| (default 1e-17: truncation below
    rounding); steps satisfy Σ_j |W_j| |h|^(j+1) <= rho_max (default 3: a half period in 2-4
    steps for n0, n1 ~ 1); a series not converged after max_order terms halves the step.
    """
    def __init__(self, *, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-17, rho_max: typing.SupportsFloat | typing.SupportsIndex = 3.0, max_order: typing.SupportsInt | typing.SupportsIndex = 60) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def max_order(self) -> int:
        """
        Terms allowed per series.
        """
    @property
    def rho_max(self) -> float:
        """
        Step-size bound sum_j |W_j| |h|^(j+1).
        """
    @property
    def tolerance(self) -> float:
        """
        Relative truncation tolerance of a series.
        """
class HalfPeriodResidual:
    """
    The half-period residual of the natural periodicity conditions θ(2) = θ0, ψ(2) = −ψ0:
    F = (θ(2) − θ0, ψ(2) + ψ0) (ψ part reduced to (−π, π]), its exact Jacobian
    J = ∂F/∂(l_y⁰, ψ0) from the variational equations, and the axis e(2).
    """
    def __repr__(self) -> str:
        ...
    @property
    def F(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        F = (θ(2) − θ0, ψ(2) + ψ0) [rad].
        """
    @property
    def J(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        J = ∂F/∂(l_y⁰, ψ0) (2x2).
        """
    @property
    def e2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        The symmetry axis e(2).
        """
class ReducedTrajectory:
    """
    Samples of (θ, ψ, φ) of (4.7): angles[j] = (θ, ψ, φ) at tau[j]; ψ continuous
    (unwrapped). Unpacks as tau, theta, psi, phi = trajectory.
    """
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def angles(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (len(tau), 3): θ, ψ, φ.
        """
    @property
    def phi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Spin φ(τ) about the body axis z'.
        """
    @property
    def psi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Lateral tilt ψ(τ) about the fixed x axis.
        """
    @property
    def tau(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Sample times τ (dimensionless).
        """
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Pitch θ(τ) about the intermediate y axis.
        """
class PeriodicOptions:
    """
    Controls of find_periodic_gait: method 'newton' (default; the recommended algorithm of
    biped.md §10: Newton on the half-period residual with the exact Jacobian) or
    'fixed_point' (the paper's scheme: start from (4.10) with ψ0 = 0, new l_y⁰ and ψ0 from
    the integrals (4.8), re-integrate, repeat); tolerance on ‖F‖∞ (Newton) or on the change
    of (l_y⁰, ψ0) (fixed point); max_iterations; the Newton start (default the paper's
    l_y⁰ = −(2/315) n1², ψ0 = 0); the Taylor integrator's options.
    """
    def __init__(self, *, method: str = 'newton', tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-13, max_iterations: typing.SupportsInt | typing.SupportsIndex = 50, ly0_guess: typing.Any = None, psi0_guess: typing.Any = None, taylor: typing.Any = None) -> None:
        """
        Keywords: method, tolerance, max_iterations, ly0_guess (None: the paper's value),
        psi0_guess [rad] (None: 0), taylor (TaylorOptions; None: defaults).
        """
    def __repr__(self) -> str:
        ...
    @property
    def ly0_guess(self) -> typing.Any:
        """
        Newton start for l_y⁰ (None: −(2/315) n1²).
        """
    @property
    def max_iterations(self) -> int:
        """
        Iterations allowed.
        """
    @property
    def method(self) -> str:
        """
        'newton' or 'fixed_point'.
        """
    @property
    def psi0_guess(self) -> typing.Any:
        """
        Newton start for ψ0 [rad] (None: 0).
        """
    @property
    def taylor(self) -> TaylorOptions:
        """
        TaylorOptions of the axis integrator.
        """
    @property
    def tolerance(self) -> float:
        """
        Convergence tolerance (on ‖F‖∞ for Newton, on the update for fixed point).
        """
class PeriodicGait:
    """
    The natural periodic solution of (4.7) for the comfortable gait: θ(τ + 2) = θ(τ),
    ψ(τ + 2) = −ψ(τ), l_x⁰ = l_z = 0 and the natural mean momentum l_y⁰; delta_phi is the
    spin per step φ(2) − φ0 (φ(4) = φ0).
    """
    def __repr__(self) -> str:
        ...
    def sample(self, taus: typing.Any) -> ReducedTrajectory:
        """
        θ, ψ, φ of the periodic solution at taus (>= 0, non-decreasing): a ReducedTrajectory.
        """
    @property
    def delta_phi(self) -> float:
        """
        Δφ = φ(2) − φ0.
        """
    @property
    def floquet_multipliers(self):
        """
        The Floquet multipliers of this gait: the eigenvalues of :attr:`monodromy`, a read-only
            (3,) complex array, ``floquet_multipliers(gait.monodromy)``, computed on first access and
            cached.
        """
    @property
    def iterations(self) -> int:
        """
        Newton updates or fixed-point sweeps.
        """
    @property
    def ly0(self) -> float:
        """
        The natural mean momentum l_y⁰.
        """
    @property
    def method(self) -> str:
        """
        The method used: 'newton' or 'fixed_point'.
        """
    @property
    def monodromy(self):
        """
        The monodromy matrix Φ(4) = (S Φ(2))², S = diag(1, −1, 1), of the axis form at this gait
            (biped.md §10): a read-only (3, 3) float array, ``monodromy_matrix(gait.params,
            taylor=gait.taylor)``, computed on first access and cached. At the natural l_y⁰ it is the
            identity up to the integration error.
        """
    @property
    def params(self) -> ReducedParams:
        """
        n0, n1, K0 and the natural l_y⁰ (l_x⁰ = l_z = 0).
        """
    @property
    def phi0(self) -> float:
        """
        φ(0) [rad].
        """
    @property
    def psi0(self) -> float:
        """
        ψ(0) = −ψ(2) [rad].
        """
    @property
    def residual(self) -> float:
        """
        ‖F‖∞ of the half-period residual at the solution.
        """
    @property
    def taylor(self) -> TaylorOptions:
        """
        TaylorOptions used (and used by sample).
        """
    @property
    def theta0(self) -> float:
        """
        θ(0) = θ(2) [rad].
        """
class Body:
    """
    The balancer (biped.md §1): mass M, gravity g, the inertia tensor about the suspension point O in body axes (symmetric positive definite) and ρ_b from O to the centre of mass. Validated at construction.
    
    Body(mass, g, inertia, rho=None): mass M [kg] > 0, g [m/s²] >= 0, inertia I (3x3) [kg m²], rho: ρ_b [m] (None: 0, the centre of mass at O). Bad values raise InvalidArgumentError naming the argument.
    """
    @staticmethod
    def symmetric(mass: typing.SupportsFloat | typing.SupportsIndex, g: typing.SupportsFloat | typing.SupportsIndex, A: typing.SupportsFloat | typing.SupportsIndex, C: typing.SupportsFloat | typing.SupportsIndex) -> Body:
        """
        Axisymmetric body of the comfortable gait (§8): mass [kg], g [m/s²], I = diag(A, A, C)
        [kg m²] (A equatorial, C polar moment about O), ρ = 0.
        """
    def __init__(self, mass: typing.SupportsFloat | typing.SupportsIndex, g: typing.SupportsFloat | typing.SupportsIndex, inertia: typing.Any, rho: typing.Any = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def g(self) -> float:
        """
        Gravity g [m/s²].
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        Inertia tensor I about O in body axes (3x3) [kg m²].
        """
    @property
    def mass(self) -> float:
        """
        Mass M [kg].
        """
    @property
    def rho(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        ρ_b from O to the centre of mass, body axes (3,) [m].
        """
    @property
    def weight(self) -> float:
        """
        P = M g [N].
        """
class SuspensionTrajectory:
    """
    A prescribed trajectory r0(t) of the suspension point O with ṙ0 and r̈0 (built in C++: uniform_line, comfortable_line, bobbing_line, spline_trajectory).
    """
    def __call__(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        """
        (r0, r0', r0'') at time t [s]: position [m], velocity [m/s], acceleration [m/s²].
        """
    def __repr__(self) -> str:
        ...
    @property
    def name(self) -> str:
        """
        Which constructor built it, with its data.
        """
class Phase:
    """
    One phase: single support on foothold `front` or double support from `rear` to `front`.
    """
    def __repr__(self) -> str:
        ...
    @property
    def double_support(self) -> bool:
        """
        rear != front.
        """
    @property
    def front(self) -> int:
        """
        Foothold index loading / carrying the body.
        """
    @property
    def rear(self) -> int:
        """
        Foothold index unloading (= front in single support).
        """
    @property
    def t_begin(self) -> float:
        """
        Start of the phase [s].
        """
    @property
    def t_end(self) -> float:
        """
        End of the phase [s].
        """
class LoadTransfer:
    """
    The load-transfer weights Λ = diag(λ1, λ2, λ3) of double support (1.5) as a function of the phase fraction s = (t - t_i)/τ_ds in [0, 1] (the same law in every double-support phase): R_front = Λ R, R_rear = (E - Λ) R. Built-in shapes (LoadTransfer.shape, LoadTransfer.diagonal) or a user law (LoadTransfer.function, LoadTransfer.table), validated once: Λ(0) = 0 and Λ(1) = E to 1e-12 and finite values ((1.5) asks nothing else; monotonicity and 0 <= λ <= 1 are not imposed).
    """
    @staticmethod
    def diagonal(x: str, y: str, z: str) -> LoadTransfer:
        """
        A built-in shape per fixed axis: x, y, z are the shape names of λ1, λ2, λ3 (as LoadTransfer.shape).
        """
    @staticmethod
    def function(f: typing.Any) -> LoadTransfer:
        """
        Any law: f(s) for s in [0, 1] returns a number (scalar λ) or three numbers (λ1, λ2, λ3). f is called with the GIL held (the simulation takes it for each call); f(0) = 0 and f(1) = 1 are checked here, later non-finite values raise NumericalError.
        """
    @staticmethod
    def shape(name: str) -> LoadTransfer:
        """
        One built-in shape for all three weights, name: 'linear' (λ = s), 'smoothstep' (3s² - 2s³) or 'cosine' ((1 - cos πs)/2).
        """
    @staticmethod
    def table(s: typing.Any, values: typing.Any) -> LoadTransfer:
        """
        A sampled law, linearly interpolated between the samples: s (n,) strictly increasing from 0 to 1 (both included), values (n,) (scalar λ) or (n, 3) (λ1, λ2, λ3), finite, with values[0] = 0 and values[-1] = 1.
        """
    def __call__(self, s: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (λ1, λ2, λ3) at the phase fraction s (clamped to [0, 1]).
        """
    def __repr__(self) -> str:
        ...
    @property
    def is_custom(self) -> bool:
        """
        A user law (function or table).
        """
    @property
    def is_scalar(self) -> bool:
        """
        λ1 = λ2 = λ3 (the virtual support point (1.6)).
        """
    @property
    def shapes(self) -> typing.Any:
        """
        The built-in shapes of (λ1, λ2, λ3), or None for a user law.
        """
class FootprintTrack:
    """
    The footprint track and phase schedule (biped.md §3, §4): footholds (K, 3), the leg (0/1) of each, the start and the K - 1 switch times (timed), or a state-dependent switch distance (switch when (r0 - r_k).direction = distance, located by CVODE's events); double-support phases of duration double_support with the load-transfer weights Λ(t) of (1.5).
    
    footholds: (K, 3) [m]; legs: K integers 0/1 (None: alternating from 0); start [s]; switch_times: K - 1 increasing times [s] (timed track); double_support: duration [s]; transfer: 'linear', 'smoothstep', 'cosine' or three of them (diagonal Λ), a callable s -> λ or (λ1, λ2, λ3) of the phase fraction s = (t - t_i)/τ_ds, or a LoadTransfer (e.g. LoadTransfer.table); switch_distance [m] with the unit switch_direction (state-dependent switching instead of switch_times).
    """
    def __init__(self, footholds: typing.Any, legs: typing.Any = None, start: typing.SupportsFloat | typing.SupportsIndex = 0.0, switch_times: typing.Any = None, *, double_support: typing.SupportsFloat | typing.SupportsIndex = 0.0, transfer: typing.Any = None, switch_distance: typing.Any = None, switch_direction: typing.Any = (1.0, 0.0, 0.0)) -> None:
        ...
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def load_weights(self, s: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (λ1, λ2, λ3) at s = (t - t_i)/τ_ds in [0, 1] (1.5).
        """
    def phases(self, t_end: typing.SupportsFloat | typing.SupportsIndex) -> list[Phase]:
        """
        The phases (Phase list) of a timed track over [start, t_end] (t_end [s]).
        """
    @property
    def double_support(self) -> float:
        """
        Double-support duration [s].
        """
    @property
    def footholds(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Foothold positions (K, 3) [m].
        """
    @property
    def legs(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        The leg (0/1) of each foothold.
        """
    @property
    def load_transfer(self) -> LoadTransfer:
        """
        The load-transfer law Λ(s) (LoadTransfer).
        """
    @property
    def start(self) -> float:
        """
        Start time [s].
        """
    @property
    def switch_times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The K - 1 switch times [s] (empty for a distance-switched track).
        """
    @property
    def timed(self) -> bool:
        """
        True when the switches are at given times.
        """
    @property
    def transfer(self) -> tuple:
        """
        The load-transfer shapes of (λ1, λ2, λ3) (1.5) (a user law: its description, three times).
        """
class BalancerState:
    """
    Attitude quaternion q = (w, x, y, z) and body angular velocity ω_b [rad/s] (the initial state of simulate_balancer). BalancerState(q=(1, 0, 0, 0), omega_body=(0, 0, 0)).
    """
    @staticmethod
    def from_euler(psi: typing.SupportsFloat | typing.SupportsIndex, theta: typing.SupportsFloat | typing.SupportsIndex, phi: typing.SupportsFloat | typing.SupportsIndex, omega_body: typing.Any = (0.0, 0.0, 0.0)) -> BalancerState:
        """
        From the paper's Euler angles psi, theta, phi [rad] (§2: Q = R_x(ψ) R_y(θ) R_z(φ)) and
        the body angular velocity omega_body [rad/s].
        """
    @staticmethod
    def from_momentum(body: Body, Q: typing.Any, L: typing.Any) -> BalancerState:
        """
        Attitude Q (3x3 rotation) with ω_b = I⁻¹ Qᵀ L for the angular momentum L about O
        [kg m²/s] (fixed frame) of the Body body.
        """
    def __init__(self, q: typing.Any = (1.0, 0.0, 0.0, 0.0), omega_body: typing.Any = (0.0, 0.0, 0.0)) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def omega_body(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Body angular velocity ω_b [rad/s], body axes.
        """
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        """
        Unit attitude quaternion (w, x, y, z).
        """
class BalancerMotion:
    """
    The balancer's motion (simulate_balancer; biped.md §4): one row per output time.
    """
    def __repr__(self) -> str:
        ...
    @property
    def L(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Angular momentum about O, fixed frame (n, 3) [kg m²/s].
        """
    @property
    def R(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Total reaction (1.1), (n, 3) [N].
        """
    @property
    def R_leg(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Reactions on leg 0 and leg 1, shape (2, n, 3) [N] ((1.3), (1.5)).
        """
    @property
    def a0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Suspension point acceleration (n, 3) [m/s²].
        """
    @property
    def euler(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (psi, theta, phi) per row (§2), psi and phi unwrapped.
        """
    @property
    def foothold(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, n]"]:
        """
        Foothold index carried by leg 0 / 1 per row, -1 when swinging.
        """
    @property
    def omega(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Angular velocity ω = Q ω_b (n, 3) [rad/s], fixed frame.
        """
    @property
    def omega_body(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Body angular velocity ω_b (n, 3) [rad/s], body axes.
        """
    @property
    def phase(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        Index into `phases` per row.
        """
    @property
    def phases(self) -> list[Phase]:
        """
        The Phase list run (switch times located when state-dependent).
        """
    @property
    def phi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Euler angle φ (n,) [rad], unwrapped.
        """
    @property
    def psi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Euler angle ψ (n,) [rad], unwrapped.
        """
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Unit quaternions (w, x, y, z) per row, (n, 4).
        """
    @property
    def r0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Suspension point position (n, 3) [m].
        """
    @property
    def rcond(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Reciprocal condition of the angular-acceleration matrix per row.
        """
    @property
    def rhs_evals(self) -> int:
        """
        Right-hand side evaluations summed over the phases.
        """
    @property
    def rotation(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Attitude matrices Q per row, (n, 3, 3).
        """
    @property
    def steps(self) -> int:
        """
        CVODE steps summed over the phases.
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Output times (n,) [s].
        """
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Euler angle θ (n,) [rad].
        """
    @property
    def v0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Suspension point velocity (n, 3) [m/s].
        """
class BalancerAcceleration:
    """
    The balancer equations (1.1), (1.2) at one instant (balancer_acceleration): ω̇, the total reaction R and its split over the loaded contacts.
    """
    def __repr__(self) -> str:
        ...
    @property
    def R(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Total reaction (1.1) (3,) [N].
        """
    @property
    def R_contact(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Reactions W_j R per loaded contact (k, 3) [N], in the order of `supports` ((1.3), (1.5)).
        """
    @property
    def omega_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Angular acceleration ω̇ (3,) [rad/s²], fixed frame.
        """
    @property
    def omega_dot_body(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Angular acceleration in body axes Qᵀ ω̇ (3,) [rad/s²] (the derivative of ω_b).
        """
    @property
    def rcond(self) -> float:
        """
        Reciprocal 1-norm condition number of the ω̇ matrix of biped.md §3.6.
        """
def angles_from_axis(e: typing.Any) -> tuple[float, float]:
    """
    (θ, ψ) of an axis e (not necessarily unit): θ = atan2(e_x, |(e_y, e_z)|) ∈ [−π/2, π/2],
    ψ = atan2(−e_y, e_z) ∈ (−π, π].
    """
def axis_from_angles(theta: typing.SupportsFloat | typing.SupportsIndex, psi: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    The symmetry axis e = Q (0, 0, 1)ᵀ = (sin θ, −cos θ sin ψ, cos θ cos ψ) for the Euler
    angles theta (θ) and psi (ψ) [rad].
    """
def axis_fundamental_matrix(params: ReducedParams, tau0: typing.SupportsFloat | typing.SupportsIndex, tau1: typing.SupportsFloat | typing.SupportsIndex, *, taylor: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    The fundamental matrix Φ(τ1, τ0) of e' = Ω × e (3x3, a rotation) from tau0 to tau1 for
    the ReducedParams params; taylor: TaylorOptions of the axis integrator (None: defaults). Releases the GIL.
    """
def axis_omega(tau: typing.SupportsFloat | typing.SupportsIndex, params: ReducedParams) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    Ω(τ) = (n1 l_x, n0 l_y, n0 l_z) at time tau for the ReducedParams params: the symmetry
    axis obeys e' = Ω × e (biped.md §9).
    """
def balancer_acceleration(body: Body, attitude: typing.Any, omega_body: typing.Any, trajectory: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex, supports: typing.Any, weights: typing.Any = None, *, min_rcond: typing.SupportsFloat | typing.SupportsIndex = 1e-10) -> BalancerAcceleration:
    """
    The balancer equations at one instant (biped.md §3.6): (1.2) with (1.1) solved for ω̇, then R by (1.1) and R_j = W_j R ((1.3), (1.5)); the right-hand side simulate_balancer integrates.
    
    body: Body; attitude: unit quaternion (w, x, y, z) or rotation matrix Q (3, 3); omega_body: ω_b [rad/s]; trajectory: SuspensionTrajectory (evaluated at t) or the rows (r0, r0', r0'') (3, 3) [m, m/s, m/s²]; t [s]; supports: one support point (3,) or (1, 3), or two (2, 3) in the order (rear π, front ν) [m]; weights: None in single support, Λ of the front contact (a number λ or (λ1, λ2, λ3)) in double support, the rear one taking E - Λ; min_rcond: conditioning floor (NumericalError below). Returns a BalancerAcceleration.
    """
def bobbing_line(start: typing.Any, velocity: typing.Any, amplitude: typing.Any, omega: typing.SupportsFloat | typing.SupportsIndex, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> SuspensionTrajectory:
    """
    r0 = start + velocity t + amplitude sin(omega t + phase) (vertical bob: amplitude (0, 0, a));
    start, amplitude [m], velocity [m/s] (3-vectors), omega [rad/s], phase [rad].
    """
def body_rate_from_euler_rates(angles: typing.Any, rates: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    (4.6): the body components ω_b = (ω_x', ω_y', ω_z') [rad/s] of the angular velocity from the angles (ψ, θ, φ) [rad] of §2 (Q = R_x(ψ) R_y(θ) R_z(φ), the order of BalancerMotion.euler) and their rates (ψ', θ', φ') [rad/s].
    """
def comfortable_gait_track(V: typing.SupportsFloat | typing.SupportsIndex, T: typing.SupportsFloat | typing.SupportsIndex, y0: typing.SupportsFloat | typing.SupportsIndex, *, x0: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps: typing.SupportsInt | typing.SupportsIndex = 8, Delta0: typing.Any = None, start: typing.SupportsFloat | typing.SupportsIndex = 0.0, double_support: typing.SupportsFloat | typing.SupportsIndex = 0.0, transfer: typing.Any = None) -> FootprintTrack:
    """
    The track of (4.2): step i at t_i = start + iT/2 on (x_ν⁰ + V t_i, (-1)^i y0, 0), x_ν⁰ = x0 - Δ0; Δ0 = -VT/4 (4.4) unless given.
    
    V: speed [m/s]; T: gait period (two steps) [s]; y0: half track width [m]; x0 [m]; steps: number of footholds; Delta0: the offset Δ0 [m] (None: the feasible -VT/4); start [s]; double_support: duration [s]; transfer: load-transfer law as FootprintTrack.
    """
def comfortable_line(x0: typing.SupportsFloat | typing.SupportsIndex, z0: typing.SupportsFloat | typing.SupportsIndex, V: typing.SupportsFloat | typing.SupportsIndex) -> SuspensionTrajectory:
    """
    (4.1): r0 = (x0 + V t, 0, z0); x0, z0 [m], V [m/s].
    """
def delta_l(tau: typing.Any) -> tuple:
    """
    (Δl_x, Δl_y) of (4.5): the zero-mean periodic part of the dimensionless angular
    momentum of the comfortable gait, period 4 in τ = (t − t_i)/T0 (kinks at even τ; the
    branch 2 ≤ τ < 4 is taken at τ = 2). Vectorised: tau may be a float or an array of any
    shape; returns two floats or two arrays of that shape. Releases the GIL.
    """
def delta_l_derivative(tau: typing.Any) -> tuple:
    """
    dΔl/dτ of (4.5) (the right derivative at the kinks τ = 0, 2 mod 4), vectorised as
    delta_l: tau (dimensionless time τ) a float or an array.
    """
def delta_phi_approx(n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex, K0: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    The spin per step of (4.12): Δφ = φ(2) − φ0 ≈ (2/45) n0 n1 (1 − 2K0) [rad], for the
    dimensionless n0, n1 and K0 = A/C.
    """
def dimensionless_parameters(gait: GaitPhysical) -> GaitParameters:
    """
    n0 = P V T0³/A, n1 = P y0 T0²/A, K0 = A/C with T0 = T/4 (biped.md §1, (4.7)) from the
    physical data gait (a GaitPhysical); raises InvalidArgumentError naming the offending
    quantity. Returns a GaitParameters.
    """
def euler_rates_from_body_rate(angles: typing.Any, omega_body: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    (4.6) solved for the rates: (ψ', θ', φ') [rad/s] from the angles (ψ, θ, φ) [rad] of §2 and the body rate omega_body = ω_b [rad/s]. Raises NumericalError at the gimbal singularity |cos θ| <= 1e-12.
    """
def feasible_offset(V: typing.SupportsFloat | typing.SupportsIndex, T: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    The foothold offset Δ0 = x0 − x_ν⁰ [m] of the feasible gait (4.4): Δ0 = −VT/4 (the hip is
    symmetric with respect to the foothold; only then the angular momentum stays bounded).
    V: walking speed [m/s]; T: gait period (two steps) [s].
    """
def find_periodic_gait(n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex, K0: typing.SupportsFloat | typing.SupportsIndex, theta0: typing.SupportsFloat | typing.SupportsIndex = 0.0, options: typing.Any = None, *, method: typing.Any = None) -> PeriodicGait:
    """
    The natural periodic solution for (n0, n1, K0, θ0 = theta0 [rad]) (biped.md §10): unknowns
    (l_y⁰, ψ0), conditions θ(2) = θ0, ψ(2) = −ψ0. method ('newton' or 'fixed_point')
    overrides options.method. n0 = 0 gives the limit n0 → 0 ((4.8) with ψ = ψ1, ψ0 = 0).
    Raises InvalidArgumentError for bad input, SolverError if the iteration does not
    converge (the message gives the residual and the iteration count), NumericalError if
    the Euler angles become singular. Releases the GIL.
    """
def find_periodic_motion(body: Body, trajectory: SuspensionTrajectory, track: FootprintTrack, t0: typing.SupportsFloat | typing.SupportsIndex, period: typing.SupportsFloat | typing.SupportsIndex, guess: BalancerState, *, mirror: bool = True, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-10, max_iterations: typing.SupportsInt | typing.SupportsIndex = 25, rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> dict:
    """
    A periodic 3-D gait by Newton (SVD steps): the state after half a period mirrored by S = diag(1, -1, 1) (mirror=True, the comfortable gait's symmetry) or after a full period returns.
    
    body, trajectory, track as simulate_balancer; t0: start time [s]; period [s]; guess: starting BalancerState; tolerance: on the residual; max_iterations; rtol: integration tolerance (atol = rtol/100). Returns a dict (initial, residual, iterations, rank, singular_values).
    """
def floquet_multipliers(monodromy: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "(3,)"]:
    """
    The Floquet multipliers: eigenvalues of the 3x3 monodromy matrix (a rotation: 1, e^±iα).
    """
def friction_margin(R: typing.Any, n: typing.Any, K: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    (2.1): K (R·n) - |R - n (R·n)| [N] for the reaction R [N], the unit ground normal n and the friction coefficient K (>= 0: inside the friction cone).
    """
def gait_feasibility(motion: BalancerMotion, track: FootprintTrack, *, friction: typing.SupportsFloat | typing.SupportsIndex = 0.6, normal: typing.Any = (0.0, 0.0, 1.0), require_push: bool = True, leg_lengths: typing.Any = None, knee: str = 'forward', reference: typing.Any = (1.0, 0.0, 0.0), ankle_direction: typing.Any = (0.0, 0.0, 1.0)) -> dict:
    """
    The §5 conditions at every output time: per leg (n, 2) arrays and per condition the first violation time (NaN: never) and the worst margin.
    
    motion: BalancerMotion; track: its FootprintTrack; friction: coefficient K of (2.1); normal: ground normal; require_push: check (2.2); leg_lengths: 2 or 3 link lengths [m] to check the reach (None: skip), with knee, reference and ankle_direction as three_link_ik.
    """
def half_period_residual(params: ReducedParams, theta0: typing.SupportsFloat | typing.SupportsIndex, psi0: typing.SupportsFloat | typing.SupportsIndex, *, taylor: typing.Any = None) -> HalfPeriodResidual:
    """
    F and J of the half-period conditions at params.ly0 and (θ0, ψ0) = (theta0, psi0) [rad]
    (biped.md §10, step 2 of the algorithm); taylor: TaylorOptions of the axis integrator (None: defaults). Releases the GIL.
    """
def integrate_reduced(params: ReducedParams, theta0: typing.SupportsFloat | typing.SupportsIndex, psi0: typing.SupportsFloat | typing.SupportsIndex, phi0: typing.SupportsFloat | typing.SupportsIndex, taus: typing.Any, *, taylor: typing.Any = None) -> ReducedTrajectory:
    """
    θ, ψ, φ of the reduced equations (4.7) at the non-decreasing times taus >= 0, started at
    τ = 0 from (θ0, ψ0, φ0): the axis by the Taylor integrator, φ by Gauss-Legendre
    quadrature of φ'(τ, e(τ)); the branches of (4.5) switch at even τ. Raises NumericalError
    if the axis reaches a pole (θ = ±π/2). params: ReducedParams; theta0, psi0, phi0 [rad];
    taylor: TaylorOptions of the axis integrator (None: defaults). Releases the GIL.
    """
def is_feasible(Delta0: typing.SupportsFloat | typing.SupportsIndex, V: typing.SupportsFloat | typing.SupportsIndex, T: typing.SupportsFloat | typing.SupportsIndex, rel_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> bool:
    """
    Whether the offset Delta0 (Δ0 [m]) satisfies the feasibility condition (4.4) Δ0 = −VT/4 to
    |Δ0 + VT/4| <= rel_tol |VT/4|; V: speed [m/s], T: gait period [s].
    """
def leg_motion(motion: BalancerMotion, track: FootprintTrack, leg: typing.SupportsInt | typing.SupportsIndex, lengths: typing.Any, *, knee: str = 'forward', reference: typing.Any = (1.0, 0.0, 0.0), ankle_direction: typing.Any = (0.0, 0.0, 1.0)) -> dict:
    """
    Joint positions [m] and the joint torques (2.3) u^i = (r^i - r_ν) × R_ν [N m] of one leg (0 or 1) over the motion (BalancerMotion) on the track (FootprintTrack); lengths: 2 or 3 link lengths [m]; knee, reference, ankle_direction as three_link_ik. Returns a dict of (n, 3) arrays and `loaded`.
    """
def ly0_first(n1: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    The paper's mean momentum l_y⁰ ≈ −(2/315) n1² (§11).
    """
def ly0_first_resummed(n1: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    l_y⁰ ≈ −(2/315) n1² / (1 − n1²/15) (§11; requires n1² < 15).
    """
def momentum(tau: typing.SupportsFloat | typing.SupportsIndex, params: ReducedParams) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    l(τ) = l⁰ + Δl(τ) (4.5): (l_x, l_y, l_z) at the dimensionless time tau for the
    ReducedParams params.
    """
def monodromy_matrix(params: ReducedParams, *, taylor: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    The monodromy matrix Φ(4) = (S Φ(2))², S = diag(1, −1, 1), of the axis form; requires
    l_x⁰ = l_z = 0. At the natural l_y⁰ it is the identity (every start is 4-periodic).
    params: ReducedParams; taylor: TaylorOptions of the axis integrator (None: defaults).
    """
def phi_approx(tau: typing.Any, n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex, K0: typing.SupportsFloat | typing.SupportsIndex, phi0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Any:
    """
    The spin (4.12): φ − φ0 = (n1 n0/180) τ² {(K0 − 1) Φ1(τ) − K0 Φ2(τ)} on [0, 2],
    Φ1 = 2(3τ³ − 15τ² + 25τ − 15), Φ2 = 9τ³ − 45τ² + 70τ − 30, continued by (4.13)
    φ(τ) → φ(2) + φ0 − φ(τ − 2) on [2, 4) (period 4), phi0 = φ0 [rad]. Vectorised over tau.
    """
def phi_rate(tau: typing.SupportsFloat | typing.SupportsIndex, e: typing.Any, params: ReducedParams) -> float:
    """
    φ' of (4.7) at time tau in terms of the unit axis e (valid off the poles e_x = ±1), for
    the ReducedParams params.
    """
def propagate_axis(params: ReducedParams, tau0: typing.SupportsFloat | typing.SupportsIndex, tau1: typing.SupportsFloat | typing.SupportsIndex, e0: typing.Any, *, taylor: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    e(τ1) of the linear axis equation e' = Ω(τ) × e from e(τ0) = e0, by Taylor series on
    each half period (Ω is a quadratic polynomial in τ there); either direction, any τ0,
    τ1 (split at the kinks of (4.5)). params: ReducedParams; tau0, tau1: start and end
    times; taylor: TaylorOptions of the axis integrator (None: defaults). Releases the GIL.
    """
def psi_first(tau: typing.Any, n1: typing.SupportsFloat | typing.SupportsIndex, psi0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Any:
    """
    First approximation (4.10) ψ1 = n1 τ(τ−2)/2 + ψ0 (psi0 [rad]) on [0, 2), continued by ψ(τ) → −ψ(ξ).
    Vectorised over tau.
    """
def psi_second(tau: typing.Any, n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
    """
    Second approximation ψ ≈ ψ1 + ψ2 of (4.10), (4.11) (ψ0 = 0) for n0, n1. Vectorised over tau.
    """
def psi_second_correction(tau: typing.Any, n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
    """
    Second-order correction of (4.11): ψ2 = n0² n1 τ³(τ−2)³(3τ−4)(3τ−2)/1728 (the printed
    1748 corrected to 1728 = 12³), continued by ψ(τ) → −ψ(ξ). Vectorised over tau.
    """
def push_quantity(R: typing.Any, r0: typing.Any, r_support: typing.Any, r0dot: typing.Any) -> float:
    """
    (2.2): (R·τ̂)(e_ν·τ̂) for the reaction R [N], the suspension point r0 [m] moving with r0dot [m/s] and the support point r_support [m] (> 0: the leg pushes).
    """
def reduced_rhs(tau: typing.SupportsFloat | typing.SupportsIndex, y: typing.Any, params: ReducedParams, *, momentum: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    (θ', ψ', φ') of the reduced equations (4.7), general form with l_z, at y = (θ, ψ, φ):
    (tau: dimensionless time; params: ReducedParams; momentum: None for the comfortable gait's
    l = (lx0 + Δl_x(τ), ly0 + Δl_y(τ), lz) (4.5), or the full dimensionless momenta (l_x, l_y, l_z)
    at this instant, any values (biped.md §9.2), which replace them: then only n0, n1, K0 of
    params are used)
    θ' = n0 (l_y cos ψ + l_z sin ψ), ψ' = n1 l_x + n0 (l_y sin ψ − l_z cos ψ) tan θ,
    φ' = n1 (K0 − 1) l_x sin θ + n0 (l_z cos ψ − l_y sin ψ)(sin²θ + K0 cos²θ)/cos θ.
    Raises NumericalError when |θ| reaches π/2 (the Euler angles are singular there).
    """
def sample(gait: PeriodicGait, taus: typing.Any) -> ReducedTrajectory:
    """
    θ, ψ, φ of the periodic solution gait (a PeriodicGait) at taus (>= 0, non-decreasing): a
    ReducedTrajectory.
    """
def simulate_balancer(body: Body, trajectory: SuspensionTrajectory, track: FootprintTrack, initial: BalancerState, times: typing.Any, *, method: str = 'adams', rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-10, atol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_steps: typing.SupportsInt | typing.SupportsIndex = 1000000, min_rcond: typing.SupportsFloat | typing.SupportsIndex = 1e-10, t0: typing.Any = None) -> BalancerMotion:
    """
    Integrate the balancer ((1.4), weighted form) phase by phase on CVODE (biped.md §4).
    
    body: Body; trajectory: SuspensionTrajectory r0(t); track: FootprintTrack; initial: BalancerState at t0; times: non-decreasing output times [s], times[0] >= t0; t0: the initial time [s] (None: times[0]; the first output may come after it); method: 'adams' or 'bdf'; rtol, atol: tolerances; max_step [s] (0: unlimited); max_steps: over the whole run; min_rcond: conditioning floor of the angular-acceleration matrix (NumericalError below). Returns a BalancerMotion; releases the GIL.
    """
def spline_trajectory(times: typing.Any, points: typing.Any) -> SuspensionTrajectory:
    """
    The interpolating cubic spline through points[j] (shape (n, 3)) [m] at times[j] [s], splined in C++.
    """
def standing_still_momentum(body: Body, r0: typing.Any, r_support: typing.Any, L0: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    (3.1): L(t) = L(0) + t (r0 - r_ν) × P (ρ = 0, any inertia) [kg m²/s]: body: Body; r0: the fixed suspension point [m]; r_support: the support point r_ν [m]; L0: L(0) [kg m²/s]; t [s].
    """
def theta_first(tau: typing.Any, n0: typing.SupportsFloat | typing.SupportsIndex, theta0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Any:
    """
    First approximation (4.10) θ1 = n0 τ(τ−1)(τ−2)/6 + θ0 on [0, 2), continued by
    θ(τ) → θ(ξ), ξ = τ − 2 (period 2), theta0 = θ0 [rad]. Vectorised over tau (float or array).
    """
def theta_second(tau: typing.Any, n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
    """
    Second approximation θ ≈ θ1 + θ2 of (4.10), (4.11) (θ0 = 0) for n0, n1. Vectorised over tau.
    """
def theta_second_correction(tau: typing.Any, n0: typing.SupportsFloat | typing.SupportsIndex, n1: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
    """
    Second-order correction of (4.11): θ2 = −n0 n1² τ(τ−1)(τ−2) P4(τ)/5040,
    P4 = 45τ⁴ − 180τ³ + 168τ² + 24τ + 16 (θ0 = ψ0 = 0), continued with period 2.
    Vectorised over tau.
    """
def three_link_ik(hip: typing.Any, foot: typing.Any, l0: typing.SupportsFloat | typing.SupportsIndex, l1: typing.SupportsFloat | typing.SupportsIndex, l2: typing.SupportsFloat | typing.SupportsIndex, ankle_direction: typing.Any, knee: str = 'forward', reference: typing.Any = (1.0, 0.0, 0.0)) -> dict:
    """
    3-link leg: the ankle at foot + l2 ĉ (ĉ = ankle_direction/|ankle_direction|, any finite non-zero direction), then the 2-link IK (§6) with l0, l1; hip, foot [m]; knee and reference as two_link_ik. Returns a dict (hip, knee, ankle, foot).
    """
def two_link_ik(hip: typing.Any, foot: typing.Any, l0: typing.SupportsFloat | typing.SupportsIndex, l1: typing.SupportsFloat | typing.SupportsIndex, knee: str = 'forward', reference: typing.Any = (1.0, 0.0, 0.0)) -> dict:
    """
    2-link leg inverse kinematics (§6): hip and foot positions [m], link lengths l0, l1 [m], knee 'forward' (human) or 'backward' (bird), reference: the direction that fixes the knee plane. Returns a dict (hip, knee, foot, a, h, e_hat, b_hat).
    """
def uniform_line(start: typing.Any, velocity: typing.Any) -> SuspensionTrajectory:
    """
    r0(t) = start + velocity t ((4.1) generalised): start [m], velocity [m/s] (3-vectors).
    """

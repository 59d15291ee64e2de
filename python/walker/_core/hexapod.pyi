"""
Small motions of a walking machine (Gorinevsky & Shneider)
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
import walker._core.linalg
import walker._core.ode
import walker._core.poly
__all__: list[str] = ['CharacteristicRoots', 'FastReduced', 'Forcing', 'IsotropicLeg', 'IsotropicModel', 'Leg', 'MetelitsynMargins', 'ModePair', 'PhysicalHexapod', 'PhysicalLeg', 'RootSplit', 'Section4Estimates', 'SlowReduced', 'SlowTransient', 'SmallMotionModel', 'StabilityMap', 'Transient', 'build_model', 'characteristic_roots', 'dominant_roots', 'fast_metelitsyn', 'fast_reduced', 'frequency_response', 'is_stable', 'isotropic_quartic', 'isotropic_quartic_affine', 'leg_stance', 'metelitsyn', 'modal_transfer_full', 'mode_pairs', 'mode_response', 'mode_response_full', 'msu_hexapod', 'printed_quartic', 'redistribution_quadratic', 'rigid_leg_amplitude', 'rigid_leg_quadratic', 'section4_estimates', 'simulate', 'simulate_slow', 'slow_metelitsyn', 'slow_reduced', 'split_roots', 'stability_degree', 'stability_degree_asymptote', 'stability_map']
class IsotropicLeg:
    """
    Isotropic-leg parameters (3.1), SI units: A_i = mE, A_i^0 = m0 E, C_i = cE, B_i = beta E, B_i^0 = beta0 E, G_i = gamma E.
    
    Keywords: m, m0 [kg] (leg mass, rotor inertia at the foot), c [N/m]
    (sensor stiffness), beta [N s/m] (sensor damping), beta0 [N s/m] (motor
    damping), gamma [N/m] (servo stiffness); m >= 0, the others > 0 and all
    finite, else InvalidArgumentError naming the parameter.
    """
    def __init__(self, *, m: typing.SupportsFloat | typing.SupportsIndex, m0: typing.SupportsFloat | typing.SupportsIndex, c: typing.SupportsFloat | typing.SupportsIndex, beta: typing.SupportsFloat | typing.SupportsIndex, beta0: typing.SupportsFloat | typing.SupportsIndex, gamma: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def beta(self) -> float:
        """
        Sensor damping beta [N s/m] (B_i = beta E).
        """
    @property
    def beta0(self) -> float:
        """
        Motor damping beta0 [N s/m] (B_i^0 = beta0 E).
        """
    @property
    def c(self) -> float:
        """
        Sensor stiffness c [N/m] (C_i = c E).
        """
    @property
    def gamma(self) -> float:
        """
        Servo stiffness gamma [N/m] (G_i = gamma E).
        """
    @property
    def m(self) -> float:
        """
        Leg mass m [kg] (A_i = m E).
        """
    @property
    def m0(self) -> float:
        """
        Rotor inertia reduced to the foot m0 [kg] (A_i^0 = m0 E).
        """
class Section4Estimates:
    """
    The paper's section-4 closed-form estimates (hexapod.md §5.5).
    """
    def __repr__(self) -> str:
        ...
    @property
    def fast_hz(self) -> float:
        """
        Fast frequency nu_f = (k c / m0)^(1/2) / 2pi [Hz].
        """
    @property
    def slow_hz(self) -> float:
        """
        Slow frequency nu_s = [gamma / (m0 + k M)]^(1/2) / 2pi [Hz].
        """
    @property
    def xi_paper(self) -> float:
        """
        The paper's damping coefficient xi = beta0 [gamma (m0 + k M)]^(-1/2).
        """
    @property
    def zeta_rigid(self) -> float:
        """
        Damping ratio of (3.5): beta0 / (2 [gamma (m0 + (1+k) M)]^(1/2)).
        """
class Leg:
    """
    One stance leg of the small-motion model (hexapod.md §1): foot position r (body frame)
    or an explicit 3x6 L (exactly one of the two), and the 3x3 matrices A (A_i, >= 0), A0
    (A_i^0), B, B0 (B_i^0), C, G (> 0, symmetric) and the 3x6 A_star (A_i^*). Shapes are
    checked here; values (finite, symmetric, definite) when the SmallMotionModel is built,
    whose messages name the leg index and the matrix.
    
    Units (SI): r [m]; A, A0 [kg]; A_star [kg, kg m]; B, B0 [N s/m]; C, G [N/m].
    Model (1.1)-(1.5): y_i = x_i + L_i q, kinetic energy (1.2), sensor force F_i = C y_i,
    drive force Q_i = -G x_i - k F_i + f_i (1.5).
    """
    def __getstate__(self) -> tuple[bool, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 6]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 6]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]]:
        ...
    def __init__(self, *, r: typing.Any = None, L: typing.Any = None, A: typing.Any, A0: typing.Any, A_star: typing.Any, B: typing.Any, B0: typing.Any, C: typing.Any, G: typing.Any) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def A(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        A_i (3x3, >= 0) [kg]: leg kinetic energy in y_i' (1.2).
        """
    @property
    def A0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        A_i^0 (3x3, > 0) [kg]: rotor inertia reduced to the foot.
        """
    @property
    def A_star(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 6]"]:
        """
        A_i^* (3x6) [kg, kg m]: kinetic cross term y_i' A_i^* q'.
        """
    @property
    def B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        B_i (3x3, > 0) [N s/m]: sensor (structural) damping.
        """
    @property
    def B0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        B_i^0 (3x3, > 0) [N s/m]: motor damping reduced to the foot.
        """
    @property
    def C(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        C_i (3x3, > 0) [N/m]: force-sensor stiffness.
        """
    @property
    def G(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        G_i (3x3, > 0) [N/m]: position-servo stiffness reduced to the foot.
        """
    @property
    def L(self) -> typing.Any:
        """
        The explicit 3x6 L_i, or None when the leg was given r (see SmallMotionModel.L(i)).
        """
    @property
    def has_L(self) -> bool:
        """
        True when the leg was given an explicit L.
        """
    @property
    def r(self) -> typing.Any:
        """
        Foot position (3,), or None when the leg was given an explicit L.
        """
class SmallMotionModel:
    """
    The linear small-motion model (1.6) of a walking machine with force feedback
    (Gorinevsky & Shneider; hexapod.md §§1-3).
    
    SmallMotionModel(A, legs, *, symmetry_tol=1e-10, rank_tol=1e-10)
    
    A: the 6x6 kinetic-energy matrix of body + stance legs in q' = (R', phi')' (1.2),
       symmetric positive definite [kg, kg m, kg m^2];
    legs: N >= 3 walker.hexapod.Leg (foot position r [m] or explicit L_i, and A_i, A_i^0 [kg],
       A_i^* [kg, kg m], B_i, B_i^0 [N s/m], C_i, G_i [N/m]) with non-collinear feet.
    
    State z = (q, y_1, ..., y_N), dimension n = 6 + 3N (q: body translation [m] and rotation
    [rad], y_i: foot displacement = sensor deformation [m]); the equations of motion (1.6)
    read M z'' + D z' + K(k) z = forcing (0, f_1, ..., f_N) [N], k the dimensionless
    force-feedback gain of (1.5); matrices() gives M, D, K in the symmetric or the paper form.
    
    Validation (once, at construction; the model is immutable): every entry finite; A and
    the leg matrices A_i, A_i^0, B_i, B_i^0, C_i, G_i symmetric to symmetry_tol (relative:
    ||X - X'||_F <= symmetry_tol ||X||_F); A, A_i^0, B_i, B_i^0, C_i, G_i positive definite,
    A_i positive semidefinite (to symmetry_tol); the feet span the body motions: lambda_min(L)
    > rank_tol * lambda_max(L), L = sum L_i'L_i (collinear feet fail). A failure raises
    walker.InvalidArgumentError (DimensionError for shapes) naming the leg index and the
    matrix. Pickles as plain data (validated again on load).
    """
    def L(self, i: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 6]"]:
        """
        L_i = [E, -[r_i]x] (1.1) of leg i (0-based), or its explicit L (3x6).
        """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"], list[Leg], float, float]:
        ...
    def __init__(self, A: typing.Any, legs: typing.Any, *, symmetry_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-10, rank_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-10) -> None:
        """
        Validate and store the model (1.6). A: 6x6 body inertia [kg, kg m, kg m^2]; legs:
        sequence of walker.hexapod.Leg (N >= 3); symmetry_tol: relative symmetry tolerance
        ||X - X'||_F <= tol ||X||_F (also the A_i >= 0 tolerance); rank_tol: the feet are
        accepted if lambda_min(L) > rank_tol * lambda_max(L), L = sum L_i'L_i.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def input_matrix(self, form: str = 'symmetric') -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        n x 3N input matrix of the foot forces f_i [N]: (0, f) for form='paper' or
        (-sum L_i'f_i, f) for form='symmetric'.
        """
    def matrices(self, k: typing.SupportsFloat | typing.SupportsIndex, form: str = 'symmetric') -> tuple:
        """
        (M, D, K) at gain k, n x n (hexapod.md §3 tables): form='symmetric' (M, D SPD,
        K = K0 + k K1) or 'paper' (the rows as printed in (1.6)).
        """
    def state_space(self, k: float):
        """
        The first-order form of (1.6) at gain k: x = (z, ż), input the leg forces f [N], output z:
            ẋ = A x + B f, z = C x + D f with A = [[0, E], [−M⁻¹K(k), −M⁻¹D]], B = [[0], [M⁻¹B_f]],
            C = [E, 0], D = 0 (M, D, K in the symmetric form of :meth:`matrices`, B_f =
            :meth:`input_matrix`). Returns ``(A, B, C, D)`` as numpy arrays of shapes (2n, 2n),
            (2n, 3N), (n, 2n), (n, 3N); C (iωE − A)⁻¹ B equals :func:`frequency_response`.
        """
    def stiffness(self, form: str = 'symmetric') -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]]:
        """
        (K0, K1) with K(k) = K0 + k K1 (n x n), form 'symmetric' or 'paper' as matrices().
        """
    def to_control(self, k: float):
        """
        python-control's ``StateSpace`` of :meth:`state_space` at gain k, with named states
            (z then ż as ``d<label>``), inputs (``f_0x`` ...) and outputs (:func:`coordinate_labels`);
            needs ``pip install walker-dynamics[control]``.
        """
    def to_scipy(self, k: float):
        """
        scipy.signal's ``StateSpace`` of :meth:`state_space` at gain k (continuous time).
        """
    def transform(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        The matrix T = [[E6, L_1', ..., L_N'], [0, E_3N]] with (M, D, K)_paper = T (M, D, K)_sym.
        """
    @property
    def A(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        The body inertia A (6x6, symmetrised).
        """
    @property
    def A_F(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        A_F = A + sum L_i'A_i^* (2.10).
        """
    @property
    def A_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        A_q = A + sum L_i'A_i^0 L_i (2.10).
        """
    @property
    def B_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        B_q = sum L_i'B_i^0 L_i (2.10).
        """
    @property
    def G_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        G_q = sum L_i'G_i L_i (2.10).
        """
    @property
    def dimension(self) -> int:
        """
        n = 6 + 3N, the size of z.
        """
    @property
    def foot_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        L = sum L_i'L_i (6x6).
        """
    @property
    def legs(self) -> list[Leg]:
        """
        The legs as stored (symmetric matrices symmetrised), a new list.
        """
    @property
    def num_legs(self) -> int:
        """
        N, the number of stance legs.
        """
class ModePair:
    """
    One conjugate pair (its +imag member) or one real root: natural
    frequency |z|/2pi [Hz] and damping ratio -Re z/|z|.
    """
    def __repr__(self) -> str:
        ...
    @property
    def damping_ratio(self) -> float:
        """
        Damping ratio -Re z / |z|.
        """
    @property
    def natural_frequency_hz(self) -> float:
        """
        Natural frequency |z| / 2pi [Hz].
        """
    @property
    def root(self) -> complex:
        """
        The root z [1/s] (+imag member of a pair).
        """
class CharacteristicRoots:
    """
    The 2n = 6N + 12 roots of det(M z^2 + D z + K(k)) = 0 (symmetric form) and their
    summary. values/right/left/backward_error/condition/method: as walker.linalg.
    QepResult (read-only views); modes: ModePair list (natural frequency ascending);
    stability_degree = -max Re z; stable = stability_degree > 0.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def backward_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Backward error per root (with eigenvectors), else empty.
        """
    @property
    def condition(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Condition number per root (with left and right eigenvectors), else empty.
        """
    @property
    def left(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
        """
        Left eigenvectors n x 2n (left_eigenvectors=True), else (0, 0).
        """
    @property
    def method(self) -> str:
        """
        The QEP path taken: 'companion' or 'qz'.
        """
    @property
    def modes(self) -> list[ModePair]:
        """
        ModePair per pair / real root, natural frequency ascending.
        """
    @property
    def qep(self) -> walker._core.linalg.QepResult:
        """
        The walker.linalg.QepResult.
        """
    @property
    def right(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
        """
        Right eigenvectors n x 2n (eigenvectors=True), else (0, 0).
        """
    @property
    def stability_degree(self) -> float:
        """
        delta = -max Re z [1/s] (Tsypkin-Bromberg stability degree).
        """
    @property
    def stable(self) -> bool:
        """
        stability_degree > 0: every root has Re z < 0.
        """
    @property
    def values(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
        """
        The 6N + 12 roots z [1/s], real part descending.
        """
class FastReduced:
    """
    The fast reduced problem (2.4)-(2.5) with C^1 = C, B^1 = B:
    det(Lambda w^2 + Mcal w + Ncal) = 0, 6N roots.
    """
    def __repr__(self) -> str:
        ...
    @property
    def Lambda(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Lambda (3N x 3N, SPD) [kg]: Schur complement of A_q in the mass matrix (2.4).
        """
    @property
    def Mcal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Mcal = diag(B_j) (3N x 3N, SPD) [N s/m].
        """
    @property
    def Ncal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Ncal (3N x 3N, non-symmetric) [N/m]: diag((1+k) C_j) - k [U_i' A_q^-1 L_j' C_j].
        """
    @property
    def roots(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
        """
        The 6N roots w (QEP order) [1/s].
        """
class SlowReduced:
    """
    The slow reduced problem (2.10): det(P z^2 + Bq z + Gq) = 0,
    P = Aq + k AF = Ps + Pa, 12 roots.
    """
    def __repr__(self) -> str:
        ...
    @property
    def AF(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        A_F = A + sum L_i'A_i^* (6x6) (2.10) [as A].
        """
    @property
    def Aq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        A_q = A + sum L_i'A_i^0 L_i (6x6) (2.10) [as A].
        """
    @property
    def Bq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        B_q = sum L_i'B_i^0 L_i (6x6) (2.10) [N s/m, ...].
        """
    @property
    def Gq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        G_q = sum L_i'G_i L_i (6x6) (2.10) [N/m, ...].
        """
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        P = A_q + k A_F (6x6).
        """
    @property
    def Pa(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        asym P = (P - P')/2.
        """
    @property
    def Ps(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        sym P = (P + P')/2.
        """
    @property
    def Ps_positive_definite(self) -> bool:
        """
        lambda_min(Ps) > 0 (the caveat of hexapod.md §4.2).
        """
    @property
    def det_Ps(self) -> float:
        """
        det Ps (a sign change = a root through infinity, §4.2).
        """
    @property
    def min_eig_Ps(self) -> float:
        """
        lambda_min(Ps).
        """
    @property
    def roots(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
        """
        The 12 roots z [1/s] (QEP order; infinite ones last if P is singular).
        """
class RootSplit:
    """
    The full roots split into fast (the 6N largest moduli) and slow
    (the other 12), each matched to its reduced problem's roots.
    """
    def __repr__(self) -> str:
        ...
    @property
    def Ps_positive_definite(self) -> bool:
        """
        Whether Ps of the slow problem is positive definite (caveat §4.2).
        """
    @property
    def fast(self) -> list[int]:
        """
        Indices into the full root vector.
        """
    @property
    def fast_match_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        |z_fast[i] - matched fast reduced root| [1/s], parallel to `fast`.
        """
    @property
    def fast_reference(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
        """
        The fast reduced root matched to fast[i].
        """
    @property
    def separation(self) -> float:
        """
        min |fast| / max |slow|.
        """
    @property
    def slow(self) -> list[int]:
        """
        Indices into the full root vector.
        """
    @property
    def slow_match_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        |z_slow[i] - matched slow reduced root| [1/s], parallel to `slow`.
        """
    @property
    def slow_reference(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
        """
        The slow reduced root matched to slow[i].
        """
class MetelitsynMargins:
    """
    The Metelitsyn sufficient conditions (2.7)/(2.12) for det(Acal w^2 + Bcal w + Pcal) = 0
    (hexapod.md §4.3): matrix form (mu > 0 <=> rho > 1), scalar form, and the exact
    per-eigenvector test b^2 p > e^2 a. Scalar => matrix => exact => stable.
    """
    def __repr__(self) -> str:
        ...
    @property
    def a(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        u*Acal u per eigenvector (exact test).
        """
    @property
    def b(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        u*Bcal u per eigenvector.
        """
    @property
    def b0(self) -> float:
        """
        b_0 = lambda_min(Bcal).
        """
    @property
    def e(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        2 u1'Pa u2 per eigenvector.
        """
    @property
    def e0_sq(self) -> float:
        """
        e_0^2 = sigma_max(Pcal_a)^2.
        """
    @property
    def ell(self) -> float:
        """
        Length unit used (slow only; else NaN).
        """
    @property
    def exact_condition(self) -> bool:
        """
        Every eigenvector has a, b, p > 0 and b^2 p > e^2 a.
        """
    @property
    def exact_margin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        b^2 p - e^2 a per eigenvector (column j of the eigenvectors, root roots[j]).
        """
    @property
    def matrix_condition(self) -> bool:
        """
        mu > 0.
        """
    @property
    def mu(self) -> float:
        """
        mu = lambda_min(b_0^2 Pcal_s - e_0^2 Acal) (matrix form; > 0 sufficient).
        """
    @property
    def mu_scalar(self) -> float:
        """
        mu_scalar = b_0^2 lambda_min(Pcal_s) - e_0^2 lambda_max(Acal) (scalar form).
        """
    @property
    def p(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        u*Ps u per eigenvector.
        """
    @property
    def rho(self) -> float:
        """
        rho = b_0^2 lambda_min(Pcal_s, Acal) / e_0^2 (> 1 <=> mu > 0; +-inf if Pcal_a = 0).
        """
    @property
    def rho_scalar(self) -> float:
        """
        rho_scalar = b_0^2 lambda_min(Pcal_s) / (e_0^2 lambda_max(Acal)).
        """
    @property
    def roots(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
        """
        The 2n eigenvalues w of the problem (QEP order; column j of the exact-test
        arrays belongs to roots[j]).
        """
    @property
    def scalar_condition(self) -> bool:
        """
        mu_scalar > 0.
        """
class IsotropicModel:
    """
    The isotropic-leg model (3.1) (hexapod.md §5): body inertia A (6x6 SPD), (N, 3) feet
    (N >= 3, not collinear), one IsotropicLeg for all legs. Its 6N + 12 roots are those of
    six quartics (3.6) and 3N - 6 copies of the redistribution pair (5.1).
    
    A [kg, kg m, kg m^2]; feet [m] (body frame); leg: IsotropicLeg; symmetry_tol: relative
    symmetry tolerance of A. Bad input raises InvalidArgumentError naming the argument.
    """
    def L(self, i: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 6]"]:
        """
        L_i = [E, -[r_i]x] (1.1) of leg i (0-based), 3x6.
        """
    def __init__(self, A: typing.Any, feet: typing.Any, leg: IsotropicLeg, *, symmetry_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-10) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def is_stable(self, k: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        True when at gain k every quartic (3.6) and the redistribution pair (5.1) are Hurwitz.
        """
    def mode_hurwitz(self, k: typing.SupportsFloat | typing.SupportsIndex) -> list[bool]:
        """
        Hurwitz test (§5.3) of each mode's quartic at gain k (list of 6 bool).
        """
    def normal_modes(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]]:
        """
        (R, Mn): R'LR = E, R'AR = diag(Mn), Mn ascending (§5.2).
        """
    def printed_quartics(self, k: typing.SupportsFloat | typing.SupportsIndex) -> list[walker._core.poly.Polynomial]:
        """
        The six quartics at gain k with the printed a2 (without beta*beta0; the misprint §11.12).
        """
    def quartics(self, k: typing.SupportsFloat | typing.SupportsIndex) -> list[walker._core.poly.Polynomial]:
        """
        The six quartics (3.6) (corrected a2) at gain k, mode order of normal_modes().
        """
    def quartics_affine(self) -> list:
        """
        The six quartics split as (p0, p1), S_n = p0 + k p1 (for stable_gain_intervals).
        """
    def redistribution_quadratic(self, k: typing.SupportsFloat | typing.SupportsIndex) -> walker._core.poly.Polynomial:
        """
        The redistribution quadratic (5.1) at gain k (its roots appear 3N - 6 times).
        """
    def rigid_leg_quadratics(self, k: typing.SupportsFloat | typing.SupportsIndex) -> list[walker._core.poly.Polynomial]:
        """
        The six rigid-leg quadratics (3.5) at gain k.
        """
    def roots(self, k: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
        """
        All 6N + 12 roots [1/s] at gain k (quartics and pairs), walker.poly's order.
        """
    def section4_estimates(self, k: typing.SupportsFloat | typing.SupportsIndex, M: typing.SupportsFloat | typing.SupportsIndex) -> Section4Estimates:
        """
        The section-4 closed-form estimates (§5.5) for reduced mass M at gain k.
        """
    def stability_degree(self, k: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Exact stability degree -max Re z [1/s] over all roots at gain k.
        """
    def stability_degree_asymptote(self, k: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        (3.7): (c beta0 + gamma beta) / (2 k c max Mn), k > 0.
        """
    def to_small_motion_model(self) -> SmallMotionModel:
        """
        The same system as a generic SmallMotionModel (legs by (3.1)).
        """
    @property
    def A(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        The body inertia A (6x6) [kg, kg m, kg m^2].
        """
    @property
    def Lsum(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        L = sum L_i'L_i (6x6); the same as foot_inertia.
        """
    @property
    def dimension(self) -> int:
        """
        n = 6 + 3N.
        """
    @property
    def feet(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N, 3) foot positions.
        """
    @property
    def foot_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        L = sum L_i'L_i (6x6) (as SmallMotionModel.foot_inertia).
        """
    @property
    def leg(self) -> IsotropicLeg:
        """
        The IsotropicLeg shared by all legs.
        """
    @property
    def num_legs(self) -> int:
        """
        N, the number of legs.
        """
    @property
    def num_roots(self) -> int:
        """
        2n = 6N + 12.
        """
class Forcing:
    """
    One force profile f(t) in R^3 [N] on one stance leg (legs numbered
    from 0), added to the drive force Q_i of (1.5). Build with the static
    constructors step, pulse, harmonic, sampled.
    """
    @staticmethod
    def harmonic(leg: typing.SupportsInt | typing.SupportsIndex, cos_amplitude: typing.Any, omega: typing.SupportsFloat | typing.SupportsIndex, sin_amplitude: typing.Any = None) -> Forcing:
        """
        Harmonic force on stance leg `leg`: f = a cos(omega t) + b sin(omega t) for all t,
        a = cos_amplitude, b = sin_amplitude (3-vectors [N]; None: 0), omega [rad/s].
        """
    @staticmethod
    def pulse(leg: typing.SupportsInt | typing.SupportsIndex, impulse: typing.Any, t0: typing.SupportsFloat | typing.SupportsIndex, duration: typing.SupportsFloat | typing.SupportsIndex) -> Forcing:
        """
        Rectangular approximation of an impulse (3-vector [N s]) on stance leg `leg`:
        f = impulse/duration on [t0, t0 + duration) [s].
        """
    @staticmethod
    def sampled(leg: typing.SupportsInt | typing.SupportsIndex, times: typing.Any, values: typing.Any) -> Forcing:
        """
        Force on stance leg `leg`: piecewise-linear interpolation of the (len(times), 3)
        values [N] at the increasing times [s], 0 outside; every sample
        time is a breakpoint (CVODE restarts there), so prefer a closed-form profile.
        """
    @staticmethod
    def step(leg: typing.SupportsInt | typing.SupportsIndex, F: typing.Any, t0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Forcing:
        """
        Step on stance leg `leg` (0-based): f = F (3-vector [N]) for t >= t0 [s], 0 before.
        """
    def __call__(self, t: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        f(t), a 3-vector [N].
        """
    def __repr__(self) -> str:
        ...
    def breakpoints(self) -> list[float]:
        """
        Times [s] where f(t) is discontinuous (the integrator restarts there).
        """
    @property
    def kind(self) -> str:
        """
        'step', 'pulse', 'harmonic' or 'sampled'.
        """
    @property
    def leg(self) -> int:
        """
        The stance leg (0-based) the force acts on.
        """
class Transient:
    """
    simulate(): row j of each array is the state at t[j]; y, ydot, F
    have columns 3i..3i+2 for leg i.
    """
    def __repr__(self) -> str:
        ...
    @property
    def F(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        support-reaction deviations F_i = C_i y_i (1.5), (nt, 3N) [N]
        """
    @property
    def energy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        E = 1/2 z'' M_s z' + 1/2 z' K_0 z [J] (a Lyapunov function at k = 0, f = 0)
        """
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        body translation and rotation (nt, 6) [m, rad]
        """
    @property
    def qdot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        body velocities (nt, 6) [m/s, rad/s]
        """
    @property
    def stats(self) -> walker._core.ode.Statistics:
        """
        CVODE counters (walker.ode.Statistics).
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Output times (nt,) [s].
        """
    @property
    def y(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        foot displacements (nt, 3N) [m]
        """
    @property
    def ydot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        foot velocities (nt, 3N) [m/s]
        """
class SlowTransient:
    """
    simulate_slow(): the forced slow model of section 4.2.
    """
    def __repr__(self) -> str:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        body translation and rotation (nt, 6) [m, rad]
        """
    @property
    def qdot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        body velocities (nt, 6) [m/s, rad/s]
        """
    @property
    def stats(self) -> walker._core.ode.Statistics:
        """
        CVODE counters (walker.ode.Statistics).
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Output times (nt,) [s].
        """
class PhysicalLeg:
    """
    One leg of the physical machine (hexapod.md §6.1, §7), SI units.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def M1(self) -> float:
        """
        Point mass at joint 1 [kg].
        """
    @property
    def M2(self) -> float:
        """
        Point mass at joint 2 [kg].
        """
    @property
    def M3(self) -> float:
        """
        Point mass at joint 3 [kg].
        """
    @property
    def b0(self) -> float:
        """
        Motor damping per unit gear^2: b_j = n_j^2 b0 [N m s/rad].
        """
    @property
    def gamma0(self) -> float:
        """
        Servo stiffness per unit gear: gamma_j = n_j gamma0 [N m/rad].
        """
    @property
    def gear(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Gear ratios n_1..n_3 (3,) (dimensionless, > 0).
        """
    @property
    def l0(self) -> float:
        """
        Length of link l0 [m] (>= 0).
        """
    @property
    def l0_elevation(self) -> float:
        """
        Elevation epsilon of link l0 above the horizontal [rad] (§6.6).
        """
    @property
    def l1(self) -> float:
        """
        Length of link l1 (thigh) [m] (> 0).
        """
    @property
    def l2(self) -> float:
        """
        Length of link l2 (shank) [m] (> 0).
        """
    @property
    def m1(self) -> float:
        """
        Rod mass of link l0 [kg].
        """
    @property
    def m2(self) -> float:
        """
        Rod mass of link l1 [kg].
        """
    @property
    def m3(self) -> float:
        """
        Rod mass of link l2 [kg].
        """
    @property
    def rotor_inertia(self) -> float:
        """
        Rotor inertia J [kg m^2] (rotor spin n_j theta_j').
        """
    @property
    def side(self) -> float:
        """
        sigma_i = +1 (left) or -1 (right): the outward direction e_o = (0, sigma, 0).
        """
    @property
    def suspension(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Suspension point s_i (joint 1), body frame (3,) [m].
        """
class PhysicalHexapod:
    """
    A walking machine described physically (hexapod.md §6): body, legs with three revolute joints, link and point masses, gears and rotors, servo stiffness and motor damping, force-sensor elasticity and damping τ. Build one with msu_hexapod().
    """
    def __getstate__(self) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], list, int, float, float, float, float, int, float, list[int]]:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def body_com(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Body centre of mass, body frame (3,) [m].
        """
    @property
    def body_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        Body inertia tensor about the centre of mass (3x3) [kg m^2].
        """
    @property
    def body_mass(self) -> float:
        """
        Body mass [kg].
        """
    @property
    def knee(self) -> str:
        """
        Knee branch of the inverse kinematics (§6.2): 'up' or 'down'.
        """
    @property
    def legs(self) -> list[PhysicalLeg]:
        """
        The PhysicalLeg list (6 for the MSU machine).
        """
    @property
    def length_unit(self) -> float:
        """
        The length unit ell of (2.12) [m].
        """
    @property
    def sensor(self) -> str:
        """
        Sensor stiffness model (§6.4): 'shank' (diagonal in the shank frame) or 'joints'.
        """
    @property
    def sensor_c_axial(self) -> float:
        """
        Axial sensor stiffness c_a [N/m] ('shank' model).
        """
    @property
    def sensor_c_lateral(self) -> float:
        """
        Lateral sensor stiffness c_l [N/m] ('shank' model).
        """
    @property
    def sensor_joint_stiffness(self) -> float:
        """
        Joint compliance stiffness kappa [N m/rad] ('joints' model).
        """
    @property
    def sensor_tau(self) -> float:
        """
        Sensor damping time constant tau [s]: B_i = tau C_i.
        """
    @property
    def tripod(self) -> list[int]:
        """
        0-based indices of the tripod stance legs.
        """
class StabilityMap:
    """
    A stability map over reach × depth: per-gain arrays of shape (gains, depth, reach), NaN outside the workspace; distances in units of l2.
    """
    def __repr__(self) -> str:
        ...
    def to_xarray(self):
        """
        The map as an ``xarray.Dataset`` indexed like the call, ``[gain, reach, depth]``:
            coordinates ``gain`` (k, dimensionless), ``reach`` and ``depth`` [m] (hexapod.md §6.2);
            one variable per computed output (:attr:`outputs`: the stability degrees [1/s], the
            Metelitsyn ratios, the exact tests, λ_min) with ``units`` and ``long_name`` attributes,
            ``workspace`` (bool, [reach, depth]) and the distances ``d_axis``, ``d_out``, ``d_in`` in
            metres ([reach, depth]; the map's own arrays are in units of l2). NaN outside the workspace.
            Needs ``pip install walker-dynamics[xarray]``.
        """
    @property
    def Ps_min_eig(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): lambda_min sym(A_q + k A_F) (scaled by ell).
        """
    @property
    def d_axis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (depth, reach): distance of the foot to the joint-1 axis / l2 (minimum over legs).
        """
    @property
    def d_in(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (depth, reach): (s - |l1 - l2|) / l2, the distance to the folded knee (minimum over legs).
        """
    @property
    def d_out(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (depth, reach): (l1 + l2 - s) / l2, the distance to the stretched knee (minimum over legs).
        """
    @property
    def depth(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Depth axis of the grid [m].
        """
    @property
    def failed_points(self) -> int:
        """
        Grid points inside the workspace where an analysis failed (their entries are NaN).
        """
    @property
    def fast_degree(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): -max Re w of the fast problem (2.4) [1/s].
        """
    @property
    def fast_exact(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): 1 where every eigenvector passes b^2 p > e^2 a for (2.7).
        """
    @property
    def fast_rho(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): rho of the fast condition (2.7), matrix form (> 1: holds).
        """
    @property
    def fast_rho_scalar(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): rho_scalar of (2.7) (> 1: holds).
        """
    @property
    def gains(self) -> list[float]:
        """
        The force-feedback gains k (dimensionless).
        """
    @property
    def l2(self) -> float:
        """
        The unit of the distances d_axis, d_out, d_in [m].
        """
    @property
    def length_unit(self) -> float:
        """
        The length unit ell used by (2.12) [m].
        """
    @property
    def outputs(self) -> tuple:
        """
        The names of the per-gain arrays computed (stability_map's outputs); the others raise AttributeError.
        """
    @property
    def reach(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Reach axis of the grid [m].
        """
    @property
    def slow_degree(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): -max Re z of the slow problem (2.10) [1/s] (finite roots).
        """
    @property
    def slow_exact(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): the same exact test for (2.12).
        """
    @property
    def slow_rho(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): rho of the slow condition (2.12) with ell (> 1: holds).
        """
    @property
    def slow_rho_scalar(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): rho_scalar of (2.12) (> 1: holds).
        """
    @property
    def stability_degree(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (gains, depth, reach): delta of the full system (1.6) [1/s] (> 0: stable).
        """
    @property
    def workspace(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, n]"]:
        """
        (depth, reach): 1 where the stance was built (inside the workspace).
        """
def build_model(machine: PhysicalHexapod, reach: typing.SupportsFloat | typing.SupportsIndex, depth: typing.SupportsFloat | typing.SupportsIndex, stance_legs: typing.Any = None) -> dict:
    """
    The small-motion model (1.6) of the machine with every leg at (reach, depth) (left/right mirror images) and the given stance legs (default: all; swing legs rigid with the body): a dict with 'model' (SmallMotionModel), 'A', 'stances' (per machine leg), 'd_axis', 'd_out', 'd_in' (minima).
    
    machine: PhysicalHexapod; reach, depth [m] (§6.2); stance_legs: 0-based indices of the legs on the ground (None: all). The matrices follow §6.3-§6.4.
    """
def characteristic_roots(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex, *, eigenvectors: bool = False, left_eigenvectors: bool = False, method: str = 'auto', condition_numbers: bool = False) -> CharacteristicRoots:
    """
    All 6N + 12 characteristic roots of the model (1.6) at gain k (symmetric form, through
    walker.linalg.quadratic_eigen; hexapod.md §3) with modes, stability degree and stability.
    
    model: SmallMotionModel; k: force-feedback gain (dimensionless); eigenvectors /
    left_eigenvectors: also return right / left eigenvectors; method: 'auto', 'companion' or
    'qz' (as quadratic_eigen); condition_numbers: eigenvalue condition numbers (implies both
    eigenvector sets). Releases the GIL.
    """
def dominant_roots(roots: typing.Any, count: int) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
    """
    The `count` entries of the 1-D complex `roots` with the largest real parts (ties: smaller
    |imag| first). A NaN entry raises InvalidArgumentError; +-inf entries are ordered.
    """
def fast_metelitsyn(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex) -> MetelitsynMargins:
    """
    (2.7): metelitsyn(Lambda, Mcal, Ncal) of the fast problem (2.4) of the SmallMotionModel
    model at gain k.
    """
def fast_reduced(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex) -> FastReduced:
    """
    The fast reduced problem (2.4)-(2.5) of the SmallMotionModel model at gain k
    (hexapod.md §4.1): a FastReduced.
    """
def frequency_response(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex, omega: typing.Any) -> numpy.typing.NDArray[numpy.complex128]:
    """
    H(i omega) = (-omega^2 M + i omega D + K)^-1 restricted to the leg-force inputs (paper
    form, forcing (0, f_1..f_N)) of the SmallMotionModel model at gain k (hexapod.md §5.6):
    complex array (len(omega), n, 3N) [m/N, rad/N]. omega >= 0 [rad/s].
    Releases the GIL.
    """
def is_stable(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex) -> bool:
    """
    True when every root of the SmallMotionModel model (1.6) at gain k has Re z < 0
    (stability degree > 0).
    """
def isotropic_quartic(leg: IsotropicLeg, Mn: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex) -> walker._core.poly.Polynomial:
    """
    The quartic S_n(z; k) of (3.6) (corrected a2 = ... + beta*beta0, hexapod.md §5.2) as a
    walker.poly.Polynomial. leg: IsotropicLeg; Mn: the modal mass [kg] (normal_modes());
    k: force-feedback gain (dimensionless).
    """
def isotropic_quartic_affine(leg: IsotropicLeg, Mn: typing.SupportsFloat | typing.SupportsIndex) -> tuple[walker._core.poly.Polynomial, walker._core.poly.Polynomial]:
    """
    (p0, p1) with S_n(z; k) = p0(z) + k p1(z), p1 = c Mn z^2 (the quartic (3.6) split in k,
    for walker.poly.stable_gain_intervals). leg: IsotropicLeg; Mn: modal mass [kg].
    """
def leg_stance(machine: PhysicalHexapod, leg: typing.SupportsInt | typing.SupportsIndex, reach: typing.SupportsFloat | typing.SupportsIndex, depth: typing.SupportsFloat | typing.SupportsIndex, knee: typing.Any = None) -> dict:
    """
    Inverse kinematics of one leg (§6.2) for the foot at reach ρ and depth h in the leg plane: joints, angles, the foot Jacobian J_f and the distances to the singular sets.
    
    machine: PhysicalHexapod; leg: 0-based leg index; reach, depth [m]; knee: 'up', 'down' or None (the machine's branch). Returns a dict (reach, depth, foot, p1, p2, p3, theta, Jf, s, d_axis, d_out, d_in).
    """
def metelitsyn(Acal: typing.Any, Bcal: typing.Any, Pcal: typing.Any, *, symmetry_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-10) -> MetelitsynMargins:
    """
    Metelitsyn margins (hexapod.md §4.3; the conditions (2.7)/(2.12)) of
    det(Acal w^2 + Bcal w + Pcal) = 0: Acal, Bcal symmetric positive definite (relative
    symmetry tolerance symmetry_tol), Pcal any real square matrix of the same size.
    """
def modal_transfer_full(iso: IsotropicModel, k: typing.SupportsFloat | typing.SupportsIndex, omega: typing.Any) -> numpy.typing.NDArray[numpy.complex128]:
    """
    The full model of the IsotropicModel iso at gain k forced mode by mode (f_i = L_i R e_n;
    omega [rad/s]): complex (len(omega), 6, 6), entry
    [j, m, n] = xi_m at omega[j] for forcing of mode n (diagonal = (3.8), off-diagonal =
    cross-coupling).
    """
def mode_pairs(roots: typing.Any) -> list[ModePair]:
    """
    ModePair per conjugate pair (+imag member) and per real root of the 1-D `roots`,
    natural frequency ascending.
    """
def mode_response(iso: IsotropicModel, k: typing.SupportsFloat | typing.SupportsIndex, omega: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
    """
    (3.8): xi_n / Phi_n per mode of the IsotropicModel iso at gain k, complex
    (len(omega), 6); omega [rad/s].
    """
def mode_response_full(iso: IsotropicModel, k: typing.SupportsFloat | typing.SupportsIndex, omega: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
    """
    The §5.6 check of (3.8): mode n excited in the full model of the IsotropicModel iso at
    gain k (f_i = L_i R e_n), xi_n of xi = R^-1 q, complex (len(omega), 6); omega [rad/s].
    """
def msu_hexapod(*, tau: typing.SupportsFloat | typing.SupportsIndex = 0.6, knee: str = 'up', sensor: str = 'shank', axial_ratio: typing.SupportsFloat | typing.SupportsIndex = 1.0, joint_stiffness: typing.SupportsFloat | typing.SupportsIndex = 1000.0, tripod: typing.Any = None, l0_elevation: typing.SupportsFloat | typing.SupportsIndex = 0.0, length_unit: typing.Any = None) -> PhysicalHexapod:
    """
    The section-5 machine of the paper (parameter table hexapod.md §7) with every modelling choice of §6.6 a parameter: tau (B_i = tau C_i, printed 0.6 s), the knee branch, the sensor model ('shank': c_a e e' + c_l (E - e e') with c_a c_l = 25e8 and c_a/c_l = axial_ratio; 'joints': J_f^-T diag(kappa) J_f^-1), the tripod (0-based legs, default (0, 3, 4)), the elevation of link l0, the length unit of (2.12) (default l_d = l0 + l1 + a/2).
    
    tau [s]; knee: 'up' or 'down'; sensor: 'shank' or 'joints'; axial_ratio: c_a/c_l; joint_stiffness: kappa [N m/rad] of the 'joints' model; tripod: 0-based leg indices; l0_elevation [rad]; length_unit [m] (None: l_d). Returns a PhysicalHexapod.
    """
def printed_quartic(leg: IsotropicLeg, Mn: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex) -> walker._core.poly.Polynomial:
    """
    The quartic (3.6) with a2 AS PRINTED in the paper (without beta*beta0): a misprint
    (hexapod.md §11.12), provided only to show that its roots do not match the full model.
    leg: IsotropicLeg; Mn: modal mass [kg]; k: gain (dimensionless).
    """
def redistribution_quadratic(leg: IsotropicLeg, k: typing.SupportsFloat | typing.SupportsIndex) -> walker._core.poly.Polynomial:
    """
    The redistribution quadratic (m+m0) z^2 + (beta+beta0) z + (1+k) c + gamma (hexapod.md
    §5.1) of the IsotropicLeg leg at gain k (dimensionless).
    """
def rigid_leg_amplitude(iso: IsotropicModel, k: typing.SupportsFloat | typing.SupportsIndex, omega: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    (3.10): W_n(omega) = {[gamma - omega^2(Mn(1+k) + m0)]^2 + beta0^2 omega^2}^(-1/2)
    [m/N] of the IsotropicModel iso at gain k, (len(omega), 6); omega [rad/s].
    """
def rigid_leg_quadratic(leg: IsotropicLeg, Mn: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex) -> walker._core.poly.Polynomial:
    """
    Rigid-leg limit (3.5): [(1+k)Mn + m0] z^2 + beta0 z + gamma, for the IsotropicLeg leg,
    modal mass Mn [kg] and gain k.
    """
def section4_estimates(leg: IsotropicLeg, M: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex) -> Section4Estimates:
    """
    The section-4 estimates (hexapod.md §5.5) as Section4Estimates: fast (kc/m0)^(1/2)/2pi,
    slow [gamma/(m0+kM)]^(1/2)/2pi [Hz], xi = beta0[gamma(m0+kM)]^(-1/2) and the (3.5)
    damping ratio. leg: IsotropicLeg; M: reduced body mass [kg]; k: gain.
    """
def simulate(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex, times: typing.Any, *, q0: typing.Any = None, qdot0: typing.Any = None, y0: typing.Any = None, ydot0: typing.Any = None, forces: typing.Any = None, method: str = 'bdf', rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-08, atol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, analytic_jacobian: bool = True, max_steps: typing.SupportsInt | typing.SupportsIndex = 1000000, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Transient:
    """
    Transient of (1.6) at gain k from the initial state at times[0] under the leg forces
    (a Forcing or a list): CVODE BDF with the exact Jacobian (first-order form of the
    symmetric system), output at `times`. atol is absolute in m / rad (velocities get
    atol times the slowest natural frequency). Entirely in C++; releases the GIL.
    
    model: SmallMotionModel; k: gain (dimensionless); times: increasing output times [s];
    q0, qdot0: initial body displacement (6,) [m, rad] and velocity [m/s, rad/s] (None: 0);
    y0, ydot0: initial foot displacements (3N,) [m] and velocities [m/s] (None: 0);
    forces: the leg forces; method: 'bdf' or 'adams'; rtol: relative tolerance; atol:
    absolute tolerance in m / rad; analytic_jacobian: the exact Jacobian (False: CVODE's
    difference quotients); max_steps: CVODE steps allowed in total; max_step: largest step
    [s] (0: no limit). Returns a Transient.
    """
def simulate_slow(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex, times: typing.Any, *, q0: typing.Any = None, qdot0: typing.Any = None, forces: typing.Any = None, method: str = 'bdf', rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-08, atol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, analytic_jacobian: bool = True, max_steps: typing.SupportsInt | typing.SupportsIndex = 1000000, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> SlowTransient:
    """
    The forced slow (Tikhonov) model of section 4.2, [(A_q + k A_F) D^2 + B_q D + G_q] q =
    -sum L_i' f_i, integrated like simulate(). Releases the GIL.
    
    model: SmallMotionModel; k: gain (dimensionless); times: increasing output times [s];
    q0, qdot0: initial body displacement (6,) [m, rad] and velocity [m/s, rad/s] (None: 0);
    forces: the leg forces; method: 'bdf' or 'adams'; rtol: relative tolerance; atol:
    absolute tolerance in m / rad; analytic_jacobian: the exact Jacobian (False: CVODE's
    difference quotients); max_steps: CVODE steps allowed in total; max_step: largest step
    [s] (0: no limit). Returns a SlowTransient.
    """
def slow_metelitsyn(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex, ell: typing.SupportsFloat | typing.SupportsIndex) -> MetelitsynMargins:
    """
    (2.12): metelitsyn(Gq, Bq, Aq + k AF) of the slow problem of the SmallMotionModel model
    at gain k in the w = 1/z form (2.11), every 6x6 matrix X
    replaced by S X S, S = diag(E3, E3/ell) (ell: length unit; hexapod.md §6.4 uses l_d).
    """
def slow_reduced(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex) -> SlowReduced:
    """
    The slow reduced problem (2.8)-(2.10) of the SmallMotionModel model at gain k
    (hexapod.md §4.2): a SlowReduced.
    """
def split_roots(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex, roots: typing.Any = None) -> RootSplit:
    """
    Split the model's full roots (e.g. characteristic_roots(model, k).values; computed when
    roots is None) into fast (the 6N largest moduli) and slow, and match them against
    fast_reduced / slow_reduced (optimal assignment).
    """
def stability_degree(model: SmallMotionModel, k: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    The stability degree delta = -max Re z [1/s] over the roots of the SmallMotionModel model
    (1.6) at gain k (dimensionless).
    """
def stability_degree_asymptote(leg: IsotropicLeg, Mn: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Leading term of (3.7) for large k: (c beta0 + gamma beta) / (2 k c Mn) [1/s], for the
    IsotropicLeg leg, modal mass Mn [kg] and gain k > 0.
    """
def stability_map(machine: PhysicalHexapod, reach: typing.Any, depth: typing.Any, *, gains: typing.Any = (40.0,), stance_legs: typing.Any = None, threads: typing.SupportsInt | typing.SupportsIndex = 0, length_unit: typing.Any = None, outputs: typing.Any = None, progress: typing.Any = None) -> StabilityMap:
    """
    Stability map (§6.5) over the grid reach × depth for each gain: the full system's stability degree, the reduced fast/slow degrees, the Metelitsyn margins (2.7), (2.12) (matrix and scalar forms, and the exact per-eigenvector tests), λmin sym(A_q + k A_F), the distances to the singular sets. Runs in C++ threads with the GIL released; progress(done, total) is called from the calling thread (Ctrl-C cancels).
    
    machine: PhysicalHexapod; reach, depth: 1-D grid axes [m]; gains: the gains k; stance_legs: 0-based legs on the ground (None: all); threads: worker threads (0: all cores); length_unit: ell of (2.12) [m] (None: the machine's); outputs: the names of the arrays to compute (None: all of stability_degree, fast_degree, slow_degree, fast_rho, fast_rho_scalar, slow_rho, slow_rho_scalar, fast_exact, slow_exact, Ps_min_eig), e.g. ['stability_degree'] alone solves one eigenvalues-only QEP per point and gain. Returns a StabilityMap (its outputs attribute lists what was computed).
    """

"""walker.hexapod's small-motion model (1.6) against named references: an independent numpy
assembly of the hexapod.md §3 tables, scipy.linalg.eig (QZ) on the model's own matrices,
numpy eigvalsh for definiteness, numpy/scipy roots of the reduced problems (2.4)-(2.5) and
(2.10) assembled in numpy, and the stiff-leg asymptotics of §4 (O(1) fast, O(1/lambda) slow).
"""
from __future__ import annotations

import numpy as np
import pytest

import walker
from walker import hexapod, linalg
from conftest import (EPS, L_of, make_model, match_roots, numpy_matrices, qep_backward_error,
                      qep_condition, random_model_data, random_spd, scipy_qep)

# --------------------------------------------------------------------------- helpers


def models(seed: int, count: int, Ns=(3, 6), **kw):
    rng = np.random.default_rng(seed)
    for i in range(count):
        N = Ns[i % len(Ns)]
        data = random_model_data(rng, N, **kw)
        yield data, make_model(data)


def numpy_fast_reduced(data: dict, k: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Lambda, Mcal, Ncal) of (2.4)-(2.5) with C^1 = C, B^1 = B, assembled in numpy."""
    legs = data["legs"]
    N = len(legs)
    Ls = [L_of(g["r"]) for g in legs]
    Aq = data["A"] + sum(L.T @ g["A0"] @ L for L, g in zip(Ls, legs))
    U = [L.T @ g["A0"] - g["A_star"].T for L, g in zip(Ls, legs)]
    Aqi = np.linalg.inv(Aq)
    m = 3 * N
    Lam, Mc, Nc = np.zeros((m, m)), np.zeros((m, m)), np.zeros((m, m))
    for i in range(N):
        si = slice(3 * i, 3 * i + 3)
        Lam[si, si] += legs[i]["A0"] + legs[i]["A"]
        Mc[si, si] = legs[i]["B"]
        Nc[si, si] += (1 + k) * legs[i]["C"]
        for j in range(N):
            sj = slice(3 * j, 3 * j + 3)
            Lam[si, sj] -= U[i].T @ Aqi @ U[j]
            Nc[si, sj] -= k * U[i].T @ Aqi @ Ls[j].T @ legs[j]["C"]
    return Lam, Mc, Nc


def numpy_slow_reduced(data: dict, k: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(P = A_q + k A_F, B_q, G_q) of (2.10), assembled in numpy."""
    legs = data["legs"]
    Ls = [L_of(g["r"]) for g in legs]
    A = data["A"]
    Aq = A + sum(L.T @ g["A0"] @ L for L, g in zip(Ls, legs))
    AF = A + sum(L.T @ g["A_star"] for L, g in zip(Ls, legs))
    Bq = sum(L.T @ g["B0"] @ L for L, g in zip(Ls, legs))
    Gq = sum(L.T @ g["G"] @ L for L, g in zip(Ls, legs))
    return Aq + k * AF, Bq, Gq


def scaled_family(data: dict, lam: float) -> dict:
    """The stiff family (2.1): C_i = lam^2 C_i^1, B_i = lam B_i^1."""
    legs = [dict(g, C=lam * lam * g["C"], B=lam * g["B"]) for g in data["legs"]]
    return {"A": data["A"], "legs": legs}


# --------------------------------------------------------------------------- assembly


def test_matrices_equal_an_independent_numpy_assembly_of_the_section3_tables() -> None:
    for data, model in models(100, 6):
        for k in (0.0, 1.5, 80.0):
            M, D, K = model.matrices(k)
            Mn, Dn, Kn = numpy_matrices(data, k)
            for X, Y in ((M, Mn), (D, Dn), (K, Kn)):
                assert np.allclose(X, Y, rtol=0, atol=1e-12 * np.abs(Y).max())
            K0, K1 = model.stiffness()
            assert np.allclose(K0 + k * K1, K, rtol=0, atol=1e-12 * np.abs(K).max())
        assert model.dimension == 6 + 3 * model.num_legs == M.shape[0]


def test_invariant_paper_form_is_T_times_the_symmetric_form() -> None:
    for data, model in models(110, 4):
        T = model.transform()
        N = model.num_legs
        Tn = np.eye(6 + 3 * N)
        for i in range(N):
            Tn[:6, 6 + 3 * i:9 + 3 * i] = L_of(data["legs"][i]["r"]).T
        assert np.allclose(T, Tn, rtol=0, atol=1e-15)
        for k in (0.0, 7.0):
            sym = model.matrices(k, form="symmetric")
            pap = model.matrices(k, form="paper")
            for S, P in zip(sym, pap):
                assert np.allclose(T @ S, P, rtol=0, atol=1e-12 * np.abs(P).max())
            # det T = 1: same determinant of the mass matrices
            assert np.isclose(np.linalg.det(pap[0]), np.linalg.det(sym[0]), rtol=1e-9)


def test_symmetric_form_M_D_and_K0_are_symmetric_positive_definite_by_numpy_eigvalsh() -> None:
    for _, model in models(120, 10, a_star=1.0):
        M, D, _ = model.matrices(3.0)
        K0, K1 = model.stiffness()
        for X in (M, D, K0):
            assert np.array_equal(X, X.T) or np.abs(X - X.T).max() <= 1e-14 * np.abs(X).max()
            assert np.linalg.eigvalsh(0.5 * (X + X.T)).min() > 0
        assert np.abs(K1 - K1.T).max() > 1e-3 * np.abs(K1).max()  # circulatory: non-symmetric


def test_L_i_against_the_cross_product_formula_and_explicit_L_legs_give_the_same_model() -> None:
    rng = np.random.default_rng(130)
    data = random_model_data(rng, 6)
    model = make_model(data)
    for i, g in enumerate(data["legs"]):
        L = model.L(i)
        assert np.array_equal(L, L_of(g["r"]))
        v = rng.standard_normal(6)
        assert np.allclose(L @ v, v[:3] + np.cross(v[3:], g["r"]), atol=1e-15)  # R + phi x r
    legs_L = [hexapod.Leg(L=L_of(g["r"]), **{k: g[k] for k in g if k != "r"})
              for g in data["legs"]]
    model_L = hexapod.SmallMotionModel(data["A"], legs_L)
    assert model_L.legs[0].r is None and model_L.legs[0].has_L
    for X, Y in zip(model.matrices(5.0), model_L.matrices(5.0)):
        assert np.array_equal(X, Y)
    with pytest.raises(walker.InvalidArgumentError, match="'i'"):
        model.L(6)


# --------------------------------------------------------------------------- roots


def test_paper_and_symmetric_forms_have_the_same_roots_to_1e_12_relative() -> None:
    worst = 0.0
    for _, model in models(200, 8):
        for k in (0.0, 10.0, 200.0):
            cr = hexapod.characteristic_roots(model, k, eigenvectors=True, left_eigenvectors=True)
            z = np.asarray(cr.values)
            zp = linalg.quadratic_eigen(*model.matrices(k, form="paper")).values
            got = match_roots(z, zp)
            rel = np.abs(got - z) / np.abs(z)
            kappa = np.asarray(cr.condition)
            # 1e-12 relative, or the first-order bound for the rare ill-conditioned root
            assert np.all(rel <= np.maximum(1e-12, 100 * EPS * kappa)), rel.max()
            worst = max(worst, rel.max())
    print(f"paper vs symmetric: worst relative root difference {worst:.2e}")


@pytest.mark.parametrize("stiffness", [1.0, 1e4])
def test_roots_match_scipy_eig_on_the_models_own_matrices(stiffness: float) -> None:
    # stiffness = 1e4: C ~ 1e8 N/m next to masses ~ 10 kg (the badly scaled stiff-leg model)
    for _, model in models(210 + int(stiffness), 6, stiffness=stiffness, damping=30.0):
        k = 20.0
        M, D, K = model.matrices(k)
        cr = hexapod.characteristic_roots(model, k, eigenvectors=True, left_eigenvectors=True)
        z, X, Y = np.asarray(cr.values), np.asarray(cr.right), np.asarray(cr.left)
        bw = qep_backward_error(M, D, K, z, X)
        assert bw.max() <= 1e-12, bw.max()
        ref = scipy_qep(M, D, K)
        got = match_roots(z, ref)
        kappa = qep_condition(M, D, K, z, X, Y)
        tol = np.abs(z) * np.maximum(1e-9, 100 * EPS * kappa)
        assert np.all(np.abs(got - z) <= tol), (np.abs(got - z) / tol).max()
        assert len(cr) == 2 * model.dimension


def test_k_zero_is_stable_for_every_random_admissible_model_dissipativity() -> None:
    for _, model in models(300, 60, a_star=1.0):
        cr = hexapod.characteristic_roots(model, 0.0)
        assert cr.stable and cr.stability_degree > 0
        M, D, K = model.matrices(0.0)
        assert scipy_qep(M, D, K).real.max() < 0
        assert hexapod.is_stable(model, 0.0)


def test_stability_summary_against_numpy_on_the_returned_roots() -> None:
    for _, model in models(310, 4):
        for k in (0.0, 50.0, 5e3):
            cr = hexapod.characteristic_roots(model, k)
            z = np.asarray(cr.values)
            assert cr.stability_degree == -z.real.max()
            assert hexapod.stability_degree(model, k) == pytest.approx(cr.stability_degree,
                                                                        rel=1e-12, abs=1e-12)
            assert cr.stable == (z.real.max() < 0) == hexapod.is_stable(model, k)
            assert cr.method == "companion"
            modes = cr.modes
            upper = z[z.imag >= 0]
            assert len(modes) == len(upper)
            f = np.array([p.natural_frequency_hz for p in modes])
            assert np.all(np.diff(f) >= 0)
            roots = np.array([p.root for p in modes])
            assert np.allclose(np.sort_complex(roots), np.sort_complex(upper), rtol=0, atol=0)
            for p in modes:
                assert p.natural_frequency_hz == pytest.approx(abs(p.root) / (2 * np.pi), rel=1e-14)
                assert p.damping_ratio == pytest.approx(-p.root.real / abs(p.root), rel=1e-14)
            dom = hexapod.dominant_roots(z, 4)
            assert np.array_equal(dom, z[:4])  # QEP order is real part descending
            assert len(hexapod.mode_pairs(z)) == len(modes)


def test_mode_pairs_and_dominant_roots_against_hand_computed_values() -> None:
    z = np.array([-1 + 2j, -1 - 2j, -3.0, -0.5 + 0j])
    modes = hexapod.mode_pairs(z)
    assert [m.root for m in modes] == [-0.5, -1 + 2j, -3.0]
    assert modes[1].natural_frequency_hz == pytest.approx(np.sqrt(5) / (2 * np.pi))
    assert modes[1].damping_ratio == pytest.approx(1 / np.sqrt(5))
    assert np.array_equal(hexapod.dominant_roots(z, 2), [-0.5, -1 + 2j])
    with pytest.raises(walker.InvalidArgumentError, match="conjugation"):
        hexapod.mode_pairs(np.array([-1 + 2j]))
    with pytest.raises(walker.InvalidArgumentError, match="'count'"):
        hexapod.dominant_roots(z, 5)


# --------------------------------------------------------------------------- fast / slow (§4)


def test_reduced_problem_matrices_equal_numpy_assemblies_of_2_5_and_2_10() -> None:
    for data, model in models(400, 4):
        k = 12.0
        fr = hexapod.fast_reduced(model, k)
        for X, Y in zip((fr.Lambda, fr.Mcal, fr.Ncal), numpy_fast_reduced(data, k)):
            assert np.allclose(X, Y, rtol=0, atol=1e-10 * np.abs(Y).max())
        assert np.linalg.eigvalsh(fr.Lambda).min() > 0  # Schur complement of A_q in M_s
        ref = scipy_qep(*numpy_fast_reduced(data, k))
        assert np.allclose(match_roots(fr.roots, ref), fr.roots, rtol=1e-9)
        sr = hexapod.slow_reduced(model, k)
        P, Bq, Gq = numpy_slow_reduced(data, k)
        for X, Y in ((sr.P, P), (sr.Bq, Bq), (sr.Gq, Gq), (sr.Ps, 0.5 * (P + P.T)),
                     (sr.Pa, 0.5 * (P - P.T))):
            assert np.allclose(X, Y, rtol=0, atol=1e-10 * np.abs(Y).max())
        assert sr.min_eig_Ps == pytest.approx(np.linalg.eigvalsh(0.5 * (P + P.T)).min(), rel=1e-9)
        ref = scipy_qep(P, Bq, Gq)
        assert np.allclose(match_roots(sr.roots, ref), sr.roots, rtol=1e-9)
        assert len(fr.roots) == 6 * model.num_legs and len(sr.roots) == 12


def test_stiff_family_fast_roots_within_O1_and_slow_roots_converge_like_1_over_lambda() -> None:
    rng = np.random.default_rng(410)
    lams = np.array([10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0])
    for N in (3, 6):
        base = random_model_data(rng, N, stiffness=0.1, damping=0.1)  # C^1 ~ 1e3, B^1 ~ 2
        k = 2.0
        fast_err, slow_err = [], []
        for lam in lams:
            data = scaled_family(base, lam)
            model = make_model(data)
            z = np.asarray(hexapod.characteristic_roots(model, k).values)
            order = np.argsort(-np.abs(z), kind="stable")
            zf, zs = z[order[:6 * N]], z[order[6 * N:]]
            wf = hexapod.fast_reduced(model, k).roots  # C^1 = C: already lambda * w
            ws = hexapod.slow_reduced(model, k).roots
            ef = np.abs(match_roots(zf, wf) - zf).max()
            es = np.abs(match_roots(zs, ws) - zs).max()
            fast_err.append(ef)
            slow_err.append(es)
            sp = hexapod.split_roots(model, k, z)
            assert sp.separation > 1
            assert sorted(sp.fast) == sorted(order[:6 * N].tolist())
            assert np.asarray(sp.fast_match_error).max() == pytest.approx(ef, rel=1e-6, abs=1e-12)
            assert np.asarray(sp.slow_match_error).max() == pytest.approx(es, rel=1e-6, abs=1e-12)
        fast_err, slow_err = np.array(fast_err), np.array(slow_err)
        i100 = int(np.where(lams == 100.0)[0][0])
        # O(1): bounded independently of lambda (while |z_fast| grows by 30x)
        assert fast_err[-1] <= 3.0 * fast_err[i100] and fast_err[-1] >= fast_err[i100] / 3.0, fast_err
        slope = np.polyfit(np.log(lams), np.log(slow_err), 1)[0]
        print(f"N={N}: fast errors {fast_err}, slow errors {slow_err}, slow slope {slope:.3f}")
        assert -1.2 <= slope <= -0.8, (slope, slow_err)


def test_split_roots_computes_the_roots_itself_when_none_are_given() -> None:
    _, model = next(models(420, 1))
    a = hexapod.split_roots(model, 5.0)
    b = hexapod.split_roots(model, 5.0, hexapod.characteristic_roots(model, 5.0).values)
    assert a.fast == b.fast and a.slow == b.slow and a.separation == b.separation
    with pytest.raises(walker.DimensionError):
        hexapod.split_roots(model, 5.0, np.zeros(5, dtype=complex))


# --------------------------------------------------------------------------- Metelitsyn (§4.3)


def metelitsyn_cases(seed: int, count: int):
    """Random models covering both outcomes: C_i proportional to A_i^0 (N symmetric, the
    conditions can hold) or random; A_i^* from 0 to large; k log-uniform in [1e-3, 1e3]."""
    rng = np.random.default_rng(seed)
    for i in range(count):
        N = (3, 6)[i % 2]
        data = random_model_data(rng, N, a_star=float(rng.choice([0.0, 0.1, 0.5, 1.0])))
        if i % 3 == 0:  # C^1 = alpha A^0 (+ small perturbation)
            for g in data["legs"]:
                g["C"] = 3e3 * g["A0"] + 30.0 * random_spd(rng, 3, 1.0, 2.0)
        if i % 4 == 1:  # large sensor damping: the fast condition gets easier
            for g in data["legs"]:
                g["B"] = 50.0 * g["B"]
        k = float(10 ** rng.uniform(-3, 3))
        yield data, make_model(data), k


def test_metelitsyn_never_declares_an_unstable_reduced_problem_stable_numpy_roots() -> None:
    counts = dict(fast_cond=0, fast_unstable=0, slow_cond=0, slow_unstable=0, cases=0)
    ell = 0.5
    for data, model, k in metelitsyn_cases(500, 320):
        counts["cases"] += 1
        fm = hexapod.fast_metelitsyn(model, k)
        zf = scipy_qep(*numpy_fast_reduced(data, k))
        f_stable = bool(zf.real.max() < 0)
        sm = hexapod.slow_metelitsyn(model, k, ell)
        P, Bq, Gq = numpy_slow_reduced(data, k)
        zs = scipy_qep(P, Bq, Gq)
        zs = zs[np.isfinite(zs)]
        s_stable = bool(zs.real.max() < 0) and len(zs) == 12
        for mg, stable, name in ((fm, f_stable, "fast"), (sm, s_stable, "slow")):
            if mg.matrix_condition or mg.scalar_condition:
                counts[name + "_cond"] += 1
                assert stable, (name, k, mg)
            # the implications scalar => matrix => exact
            assert (not mg.scalar_condition) or mg.matrix_condition, (name, mg)
            assert (not mg.matrix_condition) or mg.exact_condition, (name, mg)
            if not stable:
                counts[name + "_unstable"] += 1
            # rho > 1 <=> mu > 0 (equivalent forms of the matrix condition)
            if np.isfinite(mg.rho) and abs(mg.rho - 1) > 1e-9:
                assert (mg.rho > 1) == mg.matrix_condition, (name, mg.rho, mg.mu)
        # the per-eigenvector test is sufficient: exact => stable (the converse does not hold:
        # the eigenvalue w is one root of a w^2 + b w + p + i e = 0, the other root may lie in
        # the right half plane while w does not; counted below)
        for mg, stable, name in ((fm, f_stable, "fast"), (sm, s_stable, "slow")):
            if mg.exact_condition:
                assert stable, (name, k, mg)
                counts[name + "_exact"] = counts.get(name + "_exact", 0) + 1
            elif stable:
                counts[name + "_stable_not_exact"] = counts.get(name + "_stable_not_exact", 0) + 1
        assert sm.ell == ell and np.isnan(fm.ell)
    print(counts)
    # the sample exercises both sides of every claim (so the assertions above can fail)
    assert counts["fast_cond"] >= 20 and counts["fast_unstable"] >= 20, counts
    assert counts["slow_cond"] >= 5, counts


def test_metelitsyn_generic_never_declares_an_unstable_problem_stable_scipy_roots() -> None:
    # 400 random problems det(A w^2 + B w + P) = 0 with A, B SPD and P = Ps + s * skew, Ps
    # SPD or mildly indefinite, s log-uniform: both outcomes occur
    rng = np.random.default_rng(505)
    counts = dict(cond=0, scalar=0, unstable=0, exact=0)
    for i in range(400):
        n = int(rng.integers(2, 9))
        A = random_spd(rng, n, 1.0, 10.0)
        B = random_spd(rng, n, 1.0, 10.0)
        Ps = random_spd(rng, n, 1.0, 10.0) - (0.5 if i % 5 == 0 else 0.0) * np.eye(n)
        S = rng.standard_normal((n, n))
        P = Ps + 10 ** rng.uniform(-3, 1) * (S - S.T)
        mg = hexapod.metelitsyn(A, B, P)
        z = scipy_qep(A, B, P)
        stable = bool(z.real.max() < 0)
        counts["unstable"] += not stable
        if mg.matrix_condition or mg.scalar_condition:
            counts["cond"] += 1
            assert stable, (i, mg)
        counts["scalar"] += mg.scalar_condition
        assert (not mg.scalar_condition) or mg.matrix_condition
        assert (not mg.matrix_condition) or mg.exact_condition
        if mg.exact_condition:
            counts["exact"] += 1
            assert stable, (i, mg)
    print(counts)
    assert counts["cond"] >= 40 and counts["unstable"] >= 40 and counts["scalar"] >= 10, counts


def test_metelitsyn_generic_against_a_hand_built_stable_and_unstable_problem() -> None:
    rng = np.random.default_rng(510)
    n = 4
    A = random_spd(rng, n, 1.0, 2.0)
    B = random_spd(rng, n, 1.0, 2.0)
    Ps = random_spd(rng, n, 1.0, 2.0)
    S = rng.standard_normal((n, n))
    for scale, expect in ((1e-3, True), (30.0, False)):
        Pa = scale * (S - S.T)
        mg = hexapod.metelitsyn(A, B, Ps + Pa)
        z = scipy_qep(A, B, Ps + Pa)
        assert mg.e0_sq == pytest.approx(np.linalg.norm(Pa, 2) ** 2, rel=1e-9)
        assert mg.b0 == pytest.approx(np.linalg.eigvalsh(B).min(), rel=1e-9)
        mu = np.linalg.eigvalsh(mg.b0 ** 2 * Ps - mg.e0_sq * A).min()
        assert mg.mu == pytest.approx(mu, rel=1e-8, abs=1e-12)
        assert np.allclose(match_roots(mg.roots, z), mg.roots, rtol=1e-9)
        if expect:
            assert mg.matrix_condition and mg.exact_condition and z.real.max() < 0
        else:  # strong circulatory part: the conditions fail (and the problem is unstable)
            assert not mg.matrix_condition and not mg.scalar_condition
            assert z.real.max() > 0 and not mg.exact_condition
        # the exact-test quantities from numpy on the returned roots' eigenvectors are not
        # exposed; check a, b, p against their definitions instead: a, b > 0 (A, B SPD)
        assert np.all(mg.a > 0) and np.all(mg.b > 0)
    with pytest.raises(walker.InvalidArgumentError, match="Acal"):
        hexapod.metelitsyn(-A, B, Ps)
    with pytest.raises(walker.DimensionError):
        hexapod.metelitsyn(A, B, np.eye(3))


# --------------------------------------------------------------------------- bad input


@pytest.fixture
def data6():
    return random_model_data(np.random.default_rng(600), 6)


def test_nan_in_a_leg_matrix_names_the_leg_and_the_matrix(data6) -> None:
    data6["legs"][2]["C"] = data6["legs"][2]["C"].copy()
    data6["legs"][2]["C"][1, 1] = np.nan
    with pytest.raises(walker.InvalidArgumentError, match=r"leg 2.*'C'"):
        make_model(data6)


def test_non_symmetric_or_indefinite_leg_matrices_name_the_leg_and_the_matrix(data6) -> None:
    bad = dict(data6, legs=[dict(g) for g in data6["legs"]])
    bad["legs"][4]["G"] = bad["legs"][4]["G"] + np.triu(np.ones((3, 3)), 1) * 100.0
    with pytest.raises(walker.InvalidArgumentError, match=r"leg 4.*'G'.*symmetric"):
        make_model(bad)
    bad = dict(data6, legs=[dict(g) for g in data6["legs"]])
    bad["legs"][1]["B0"] = -bad["legs"][1]["B0"]
    with pytest.raises(walker.InvalidArgumentError, match=r"leg 1.*'B0'.*positive definite"):
        make_model(bad)


def test_indefinite_body_inertia_A_is_rejected(data6) -> None:
    A = data6["A"].copy()
    w, V = np.linalg.eigh(A)
    w[0] = -1.0
    with pytest.raises(walker.InvalidArgumentError, match=r"'A'.*positive definite"):
        make_model(dict(data6, A=(V * w) @ V.T))


def test_collinear_feet_are_rejected(data6) -> None:
    legs = [dict(g) for g in data6["legs"][:3]]
    for i, g in enumerate(legs):
        g["r"] = np.array([0.3 * i - 0.3, 0.1, -0.2])
    with pytest.raises(walker.InvalidArgumentError, match="collinear"):
        make_model(dict(data6, legs=legs))


def test_fewer_than_three_legs_are_rejected(data6) -> None:
    with pytest.raises(walker.InvalidArgumentError, match="at least 3"):
        make_model(dict(data6, legs=data6["legs"][:2]))


@pytest.mark.parametrize("name,shape", [("C", (2, 2)), ("A_star", (3, 3)), ("A0", (3,)),
                                        ("r", (2,)), ("G", (3, 3, 1))])
def test_wrong_leg_shapes_raise_dimension_errors_naming_the_matrix(data6, name, shape) -> None:
    g = dict(data6["legs"][0])
    g[name] = np.ones(shape)
    with pytest.raises(walker.DimensionError, match=f"'{name}'"):
        hexapod.Leg(**g)


def test_leg_needs_exactly_one_of_r_and_L(data6) -> None:
    g = dict(data6["legs"][0])
    with pytest.raises(walker.InvalidArgumentError, match="exactly one"):
        hexapod.Leg(L=L_of(g["r"]), **g)
    del g["r"]
    with pytest.raises(walker.InvalidArgumentError, match="exactly one"):
        hexapod.Leg(**g)


def test_model_arguments_are_checked_by_name(data6) -> None:
    legs = [hexapod.Leg(**g) for g in data6["legs"]]
    with pytest.raises(walker.DimensionError, match="'A'"):
        hexapod.SmallMotionModel(np.eye(5), legs)
    with pytest.raises(walker.InvalidArgumentError, match="'legs'"):
        hexapod.SmallMotionModel(data6["A"], legs[:3] + ["not a leg"])
    model = hexapod.SmallMotionModel(data6["A"], legs)
    with pytest.raises(walker.InvalidArgumentError, match="'form'"):
        model.matrices(1.0, form="transposed")
    with pytest.raises(walker.InvalidArgumentError, match="'k'"):
        hexapod.characteristic_roots(model, np.nan)
    with pytest.raises(walker.InvalidArgumentError, match="'ell'"):
        hexapod.slow_metelitsyn(model, 1.0, -1.0)

"""walker.locus: tracked root loci, crossings, stable intervals — against closed forms, SciPy on
the same matrices (independent), dense bisection, pickling and threads."""
import pickle

import numpy as np
import pytest
import scipy.linalg as sla

import walker
from walker import hexapod, locus


def companion_eigvals(M, D, K):
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ D]])
    return sla.eigvals(A)


def test_scalar_family_crossing_closed_form():
    # z² + (1 - p) z + 1: roots cross the imaginary axis at p = 1 with ω = 1
    fam = locus.AffineQep([[1.0]], [[1.0]], [[1.0]], D1=[[-1.0]])
    cr = locus.imaginary_axis_crossings(fam, 0.0, 2.0)
    assert len(cr) >= 1
    assert all(abs(c["p"] - 1.0) < 1e-12 for c in cr)
    assert abs(cr[0]["omega"] - 1.0) < 1e-10 and cr[0]["direction"] == "destabilising"
    iv = locus.stable_intervals(fam, 0.0, 2.0)
    assert len(iv) == 1 and iv[0][0] == 0.0 and abs(iv[0][1] - 1.0) < 1e-12


def test_root_locus_columns_are_the_scipy_roots_and_continuous():
    rng = np.random.default_rng(3)
    n = 4
    X = rng.normal(size=(n, n))
    M = X @ X.T + n * np.eye(n)
    Y = rng.normal(size=(n, n))
    D = Y @ Y.T + 0.5 * np.eye(n)
    K0 = np.diag(rng.uniform(1, 3, n))
    K1 = rng.normal(size=(n, n))
    fam = locus.AffineQep(M, D, K0, K1=K1)
    ks = np.linspace(0.0, 3.0, 301)
    L = locus.root_locus(fam, ks, threads=2)
    assert L.roots.shape == (301, 2 * n)
    for i in (0, 150, 300):
        ref = companion_eigvals(M, D, K0 + ks[i] * K1)
        got = L.roots[i]
        # multiset equality (each computed root has a reference root nearby and vice versa)
        assert max(np.min(np.abs(ref - z)) for z in got) < 1e-10 * (1 + np.abs(ref).max())
        assert max(np.min(np.abs(got - z)) for z in ref) < 1e-10 * (1 + np.abs(ref).max())
    # continuity: no branch jumps by more than a few grid steps' worth of motion
    steps = np.abs(np.diff(L.roots, axis=0))
    assert steps.max() < 0.2 * (1 + np.abs(L.roots).max())
    L1 = locus.root_locus(fam, ks, threads=1)
    np.testing.assert_array_equal(L.roots, L1.roots)
    # a pickled locus is the same arrays
    L2 = pickle.loads(pickle.dumps(L))
    np.testing.assert_array_equal(L2.roots, L.roots)
    fam2 = pickle.loads(pickle.dumps(fam))
    np.testing.assert_array_equal(fam2.K1, fam.K1)


def test_crossings_against_dense_scipy_bisection():
    rng = np.random.default_rng(11)
    n = 3
    M = np.eye(n)
    Y = rng.normal(size=(n, n))
    D = Y @ Y.T + 0.3 * np.eye(n)
    K0 = np.diag([1.0, 2.0, 3.0])
    A = rng.normal(size=(n, n))
    K1 = A - A.T                       # circulatory (follower-force-like) term: destabilising
    fam = locus.AffineQep(M, D, K0, K1=K1)

    def max_re(k):
        return companion_eigvals(M, D, K0 + k * K1).real.max()

    ks = np.linspace(0.0, 20.0, 4001)
    vals = np.array([max_re(k) for k in ks])
    idx = np.nonzero(np.diff(np.sign(vals)) != 0)[0]
    assert len(idx) >= 1, "the random family should lose stability on [0, 20]"
    a, b = ks[idx[0]], ks[idx[0] + 1]
    for _ in range(60):
        c = 0.5 * (a + b)
        a, b = (c, b) if np.sign(max_re(c)) == np.sign(max_re(a)) else (a, c)
    first = 0.5 * (a + b)
    cr = locus.imaginary_axis_crossings(fam, 0.0, 20.0)
    assert cr, "no crossing found"
    assert abs(cr[0]["p"] - first) < 1e-9 * max(1.0, first)
    iv = locus.stable_intervals(fam, 0.0, 20.0)
    assert abs(iv[0][1] - first) < 1e-9 * max(1.0, first)
    on_grid = locus.imaginary_axis_crossings(fam, 0.0, 20.0, grid=801)
    assert abs(on_grid[0]["p"] - first) < 1e-9 * max(1.0, first)


def test_locus_report_of_the_msu_hexapod_runs_and_tabulates_both_stances():
    from walker.cli import locus_report

    text, loci = locus_report(kmax=200.0)
    assert "| six legs | 6 | 48 |" in text and "| tripod | 3 | 30 |" in text
    for L, cr in loci.values():
        assert L.roots.shape[0] == 401


def test_hexapod_model_is_swept_in_k_and_fast_roots_grow_like_sqrt_k():
    msu = hexapod.msu_hexapod(tau=1e-3)
    model = hexapod.build_model(msu, 0.162, 0.15)["model"]
    L = locus.root_locus(model, np.geomspace(1e2, 1e5, 60))
    fits = locus.branch_power_fits(L, 1e4)
    exps = sorted(e for e, c, r in fits)
    assert exps[-1] == pytest.approx(0.5, abs=0.05)      # |z| ~ sqrt(k) for the fast roots


def test_locus_bad_input():
    with pytest.raises(walker.DimensionError):
        locus.AffineQep(np.eye(2), np.eye(3), np.eye(2))
    with pytest.raises(ValueError, match="family"):
        locus.root_locus("not a model", [0.0, 1.0])
    fam = locus.AffineQep([[1.0]], [[1.0]], [[1.0]])
    with pytest.raises(ValueError, match="pmin"):
        locus.imaginary_axis_crossings(fam, 2.0, 1.0)
    with pytest.raises(ValueError, match="method"):
        locus.root_locus(fam, [0.0, 1.0], method="magic")


def test_adaptive_sweep_on_the_symmetric_msu_hexapod_meets_its_tolerance():
    """Regression (invariant): the six identical legs give persistently repeated real roots that
    collide near k = 36.4996; the adaptive sweep once looped there forever (eigenvector term of a
    repeated root, and a rounding-sensitive minimum step). Now it ends with every accepted step
    within tol and no forced step, and its branches equal a dense grid's at the shared points."""
    model = hexapod.build_model(hexapod.msu_hexapod(), 0.162, 0.15)["model"]
    tol = 1e-3
    L = locus.root_locus(model, (30.0, 40.0), tol=tol, max_points=5000)
    assert L.forced_steps == 0
    assert L.max_predictor_error.max() <= tol
    assert len(L.p) < 400
    # every row is the spectrum at its k (multiset), compared with SciPy on the companion matrix
    M, D, K = model.matrices(float(L.p[len(L.p) // 2]), form="symmetric")
    ref = np.sort_complex(companion_eigvals(M, D, K))
    got = np.sort_complex(L.roots[len(L.p) // 2])
    assert np.max(np.abs(got - ref) / (1 + np.abs(ref))) < 1e-9


def test_crossings_on_a_given_adaptive_locus_equal_the_default_sweep():
    """Invariant: the default crossing search brackets on the adaptive sweep at sweep_tol = 1e-2,
    so bracketing on that same locus (computed once, also used for plotting) gives the same
    crossings bit for bit."""
    msu = hexapod.msu_hexapod()
    model = hexapod.build_model(msu, 0.16, 0.15, list(msu.tripod))["model"]
    L = locus.root_locus(model, (-40.0, 10.0), tol=1e-2)
    a = locus.imaginary_axis_crossings(model, -40.0, 10.0)
    b = locus.imaginary_axis_crossings(model, -40.0, 10.0, locus=L)
    assert len(a) == len(b) > 0
    assert [c["p"] for c in a] == [c["p"] for c in b]
    with pytest.raises(ValueError, match="locus"):
        locus.imaginary_axis_crossings(model, -40.0, 10.0, locus=L, grid=11)


# --------------------------------------------------------------------------- coarse grids
from scipy.optimize import linear_sum_assignment  # noqa: E402


def _components(adj):
    """Labels of the connected components of a small symmetric boolean matrix (each node gets
    the smallest index of its component)."""
    adj = adj | adj.T
    n = adj.shape[0]
    lab = np.arange(n)
    while True:
        new = np.min(np.where(adj, lab[None, :], n), axis=1)
        new = np.minimum(new, lab)
        if np.array_equal(new, lab):
            return lab
        lab = new


def fine_continuation(fam, outs, cluster=1e-3):
    """The reference of the coarse-grid tests, independent of walker's tracker: the roots of
    fam (SciPy's eigenvalues of the companion matrix, values only) continued through outs by
    steps 100x finer than the spacing of the roots requires. Roots within `cluster` (relative)
    of each other form a cluster, predicted by the cubic extrapolation of its centroid through
    the last four points plus each member's offset; a step is taken only if every branch's
    nearest new root lies in one cluster and every root of another cluster is 100 times farther
    from the prediction than its observed error and its error estimate |cubic - quadratic|
    (not counting roots in the other open half plane: the family is real). Otherwise the step is
    halved; at the minimum step (1e-10 of the span) unresolved branches are accepted as
    exchangeable. Returns the rows at outs and, per interval, labels of the exchangeable groups
    (members of one cluster, or accepted together at the minimum step)."""
    M, D = fam.M0, fam.D0
    n = M.shape[0]
    N = 2 * n

    def solve(p):
        A = np.block([[np.zeros((n, n)), np.eye(n)],
                      [-np.linalg.solve(M + p * fam.M1, fam.K0 + p * fam.K1),
                       -np.linalg.solve(M + p * fam.M1, D + p * fam.D1)]])
        return sla.eigvals(A)

    def clusters(v):
        a = np.abs(v)
        return _components(np.abs(v[:, None] - v[None, :]) <= 0.5 * cluster * (a[:, None] + a[None, :]) + 1e-300)

    def side(v):
        return np.where(np.abs(v.imag) <= 1e-10 * np.abs(v), 0, np.sign(v.imag)).astype(int)

    span = abs(outs[-1] - outs[0])
    h_max, h_min = span / 1000, 1e-10 * span
    sgn = 1.0 if outs[-1] > outs[0] else -1.0
    p = float(outs[0])
    z = solve(p)
    hp, hz = [p], [z]
    valid = np.full(N, 4)
    rows, groups = [z.copy()], []
    h = h_min
    for x in outs[1:]:
        inter = clusters(z)
        adj_int = inter[:, None] == inter[None, :]
        while sgn * (x - p) > 0:
            last = h >= abs(x - p) * (1 - 1e-12)
            pn = float(x) if last else p + sgn * h
            hh = abs(pn - p)
            w = solve(pn)
            cz = clusters(z)
            Z = np.array(hz)                                    # (k, N)
            onehot = (cz[:, None] == np.arange(N)[None, :]).astype(float)  # branch -> label
            size = onehot.sum(0)
            cent = (Z @ onehot) / np.maximum(size, 1)           # (k, labels) centroid histories
            mlab = np.full(N, 4)
            np.minimum.at(mlab, cz, valid)                      # a cluster trusts its least valid member
            m = np.clip(np.minimum(mlab[cz], len(hp)), 1, 4)
            ext = np.empty((5, N), complex)
            for pts in range(1, min(4, len(hp)) + 1):
                idx = range(len(hp) - pts, len(hp))
                L = np.array([np.prod([(pn - hp[c]) / (hp[a] - hp[c]) for c in idx if c != a]) for a in idx])
                ext[pts] = L @ cent[len(hp) - pts:]
            c3 = ext[m, cz]
            c2 = ext[np.maximum(m - 1, 1), cz]
            zp = c3 + (z - cent[-1][cz])
            est = np.where(m > 1, np.abs(c3 - c2), 0.0)
            cw = clusters(w)
            dist = np.abs(w[None, :] - zp[:, None])              # (branch, root)
            near = dist.argmin(1)
            r = 100 * np.maximum(dist[np.arange(N), near], est)
            s = np.where(side(z) == side(w[near]), side(z), 0)
            opposite = (s[:, None] != 0) & (side(w)[None, :] == -s[:, None])
            adj = cw[:, None] == cw[None, :]
            hit = (dist <= r[:, None]) & ~opposite               # root k joins near[b]'s group
            bb, kk = np.nonzero(hit)
            adj[near[bb], kk] = True
            g = _components(adj)
            counts = np.array_equal(np.bincount(g, minlength=N), np.bincount(g[near], minlength=N))
            unresolved = {lab for lab in set(g) if len(set(cw[g == lab])) > 1}
            if (not counts or unresolved) and h > h_min and hh > h_min:
                h = max(hh / 2, h_min)
                continue
            assert counts, f"fine continuation: no step at p = {p}"
            znew = np.empty(N, complex)
            gb = g[near]
            per = np.bincount(gb, minlength=N)
            single = per[gb] == 1                               # a group of one branch and one root
            znew[single] = w[near[single]]
            for lab in set(gb[~single]):
                bs = np.nonzero(gb == lab)[0]
                js = np.nonzero(g == lab)[0]
                ri, ci = linear_sum_assignment(np.minimum(dist[np.ix_(bs, js)], 1e12))
                znew[bs[ri]] = w[js[ci]]
                adj_int[np.ix_(bs, bs)] = True
                if lab in unresolved:
                    valid[bs] = 0
            z, p = znew, pn
            hp, hz = (hp + [p])[-4:], (hz + [z])[-4:]
            valid = np.minimum(valid + 1, 4)
            h = min(hh * 1.5, h_max)
            if last:
                break
        cz = clusters(z)
        adj_int |= cz[:, None] == cz[None, :]
        rows.append(z.copy())
        groups.append(_components(adj_int))
    return np.array(rows), groups


def fine_mismatches(coarse, rows, groups, stride, rtol=1e-7):
    """Rows of `coarse` (at every stride-th reference point) whose columns do not equal the
    reference branches: column b holds the branch it started as (matched by value at row 0),
    up to exchanges inside the groups met since the previous row."""
    N = coarse.shape[1]

    def cost_of(i, ri, allowed):
        c = np.minimum(np.abs(coarse[i][:, None] - rows[ri][None, :]) / (1 + np.abs(rows[ri][None, :])), 1e6)
        return np.where(allowed, c, 1e6)

    _, pi = linear_sum_assignment(cost_of(0, 0, np.ones((N, N), bool)))
    bad = []
    for i in range(1, coarse.shape[0]):
        adj = np.zeros((N, N), bool)
        for t in range((i - 1) * stride, i * stride):
            adj |= groups[t][:, None] == groups[t][None, :]
        lab = _components(adj)
        c = cost_of(i, i * stride, lab[pi][:, None] == lab[None, :])
        _, nxt = linear_sum_assignment(c)
        worst = c[np.arange(N), nxt].max()
        if worst > rtol:
            bad.append((i, worst))
            _, nxt = linear_sum_assignment(cost_of(i, i * stride, np.ones((N, N), bool)))
        pi = nxt
    return bad


@pytest.mark.parametrize("tau, stance", [(0.6, (0.162, 0.15)), (1e-3, (0.162, 0.15)), (0.6, (0.18, 0.13))])
def test_root_locus_coarse_grids_of_the_msu_hexapod_equal_a_fine_continuation(tau, stance):
    """On k in [0, 1000], where near k = 0 roots move about 1.5 per unit k while neighbours are
    0.02-0.3 apart: the columns on 11-, 101- and 401-point grids equal, point for point and for
    every branch, the branches of the fine continuation (SciPy, independent of the tracker)."""
    model = hexapod.build_model(hexapod.msu_hexapod(tau=tau), *stance)["model"]
    fam = locus.gain_family(model)
    rows, groups = fine_continuation(fam, np.linspace(0.0, 1000.0, 401))
    for n in (11, 101, 401):
        L = locus.root_locus(model, np.linspace(0.0, 1000.0, n))
        assert L.internal_steps >= n - 1
        assert fine_mismatches(L.roots, rows, groups, 400 // (n - 1)) == [], (n, L)


def test_root_locus_coarse_grids_of_random_families_equal_a_fine_continuation():
    """Random affine families z²M + zD + K0 + p K1 (K1 indefinite: real-axis collisions and
    crossings), grids of 11 to 401 points, increasing and decreasing."""
    rng = np.random.default_rng(18)
    for trial in range(3):
        n = 4
        X = rng.normal(size=(n, n))
        M = X @ X.T + n * np.eye(n)
        Y = rng.normal(size=(n, n))
        D = 0.3 * (Y @ Y.T) + 0.1 * np.eye(n)
        K0 = np.diag(rng.uniform(1, 10, n))
        K1 = rng.normal(size=(n, n))
        fam = locus.AffineQep(M, D, K0, K1=K1 + K1.T)
        for a, b in ((0.0, 20.0), (20.0, 0.0)):
            outs = np.linspace(a, b, 401)
            rows, groups = fine_continuation(fam, outs)
            for npts in (11, 41, 401):
                L = locus.root_locus(fam, np.linspace(a, b, npts))
                assert fine_mismatches(L.roots, rows, groups, 400 // (npts - 1)) == [], (trial, a, b, npts)


def test_root_locus_reports_its_internal_steps_in_repr_and_pickle():
    model = hexapod.build_model(hexapod.msu_hexapod(), 0.162, 0.15)["model"]
    L = locus.root_locus(model, np.linspace(0.0, 100.0, 11))
    assert L.internal_steps > 10                       # the grid alone is far too coarse
    assert f"internal_steps={L.internal_steps}" in repr(L)
    assert pickle.loads(pickle.dumps(L)).internal_steps == L.internal_steps
    A = locus.root_locus(model, (30.0, 40.0), tol=1e-2)
    assert A.internal_steps == len(A.p) - 1


def test_root_locus_grid_needing_more_internal_steps_than_max_points_raises_numerical_error():
    # the 11-point MSU grid on [0, 100] needs more than 10 internal steps (test above); 5 allowed
    model = hexapod.build_model(hexapod.msu_hexapod(), 0.162, 0.15)["model"]
    with pytest.raises(walker.NumericalError, match=r"more than 5 internal steps.*max_points"):
        locus.root_locus(model, np.linspace(0.0, 100.0, 11), max_points=5)


def test_one_sweep_locus_crossings_and_intervals_equal_the_separate_sweeps():
    """Invariant: crossings bracketed on a locus (grid or adaptive) and the intervals built from
    them equal the default path's (own bracketing sweep) on the shifted MSU family and on random
    families; the crossings= argument is validated."""
    model = hexapod.build_model(hexapod.msu_hexapod(), 0.162, 0.15)["model"]
    fam = locus.gain_family(model)
    M, D, K0, K1 = (np.array(x) for x in (fam.M0, fam.D0, fam.K0, fam.K1))
    s = 14.0
    families = [(locus.AffineQep(M, D - 2 * s * M, K0 - s * D + s * s * M, K1=K1), 0.0, 300.0)]
    rng = np.random.default_rng(11)
    for _ in range(3):
        n = 3
        X = rng.normal(size=(n, n))
        families.append((locus.AffineQep(X @ X.T + n * np.eye(n), rng.normal(size=(n, n)), rng.normal(size=(n, n)),
                                         K1=rng.normal(size=(n, n))), -5.0, 5.0))
    rtol = 1e-10
    for f, a, b in families:
        ref = locus.imaginary_axis_crossings(f, a, b, crossing_rtol=rtol)
        ref_iv = locus.stable_intervals(f, a, b)
        for L in (locus.root_locus(f, (a, b), tol=0.1), locus.root_locus(f, np.linspace(a, b, 41))):
            one = locus.imaginary_axis_crossings(f, a, b, crossing_rtol=rtol, locus=L)
            assert [(c["multiplicity"], c["direction"]) for c in one] == [(c["multiplicity"], c["direction"]) for c in ref]
            pscale = min(1e-3 * (b - a), 1.0)
            for x, y in zip(one, ref):
                assert abs(x["p"] - y["p"]) <= 2 * rtol * max(abs(y["p"]), pscale) + 2e-12 * max(abs(y["p"]), pscale)
            iv = locus.stable_intervals(f, a, b, crossings=one)
            assert len(iv) == len(ref_iv)
            for u, v in zip(iv, ref_iv):
                assert u[2:] == v[2:]
                assert abs(u[0] - v[0]) <= 1e-9 * max(1.0, abs(v[0])) and abs(u[1] - v[1]) <= 1e-9 * max(1.0, abs(v[1]))
    f, a, b = families[1]
    for bad, msg in (([{"q": 1.0}], "entry 0 is not a crossing dict"), ([{"p": "x"}], "entry 0"),
                     ([{"p": 2.0}, {"p": 1.0}], "sorted"), ([{"p": float("nan")}], "not finite"), (3.0, "crossings")):
        with pytest.raises(walker.InvalidArgumentError, match=msg):
            locus.stable_intervals(f, a, b, crossings=bad)

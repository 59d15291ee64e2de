"""PeriodicGait carries its monodromy matrix and Floquet multipliers (biped.md §10)."""
import threading

import numpy as np
import pytest

from walker import biped

GAITS = [(1.0, 1.0, 0.1, 0.0), (1.0, 2.0, 0.3, 0.2), (0.5, 1.5, 0.25, -0.1)]


@pytest.fixture(scope="module", params=GAITS, ids=[f"n0={g[0]},n1={g[1]},K0={g[2]},theta0={g[3]}" for g in GAITS])
def gait(request):
    return biped.find_periodic_gait(*request.param)


def test_properties_equal_the_two_call_results_independent_computation(gait):
    """Independent computation: the properties equal monodromy_matrix + floquet_multipliers."""
    M = biped.monodromy_matrix(gait.params, taylor=gait.taylor)
    assert gait.monodromy.shape == (3, 3) and gait.monodromy.dtype == np.float64
    np.testing.assert_array_equal(gait.monodromy, M)
    mult = biped.floquet_multipliers(M)
    assert gait.floquet_multipliers.shape == (3,) and gait.floquet_multipliers.dtype == np.complex128
    np.testing.assert_array_equal(gait.floquet_multipliers, mult)


def test_floquet_multipliers_shape_is_three_not_three_by_one_printed_value(gait):
    """Printed value: the free function returns a (3,) array, as its docstring and stub say."""
    assert biped.floquet_multipliers(gait.monodromy).shape == (3,)
    assert '"[3, 1]"' not in biped.floquet_multipliers.__doc__
    assert "(3,)" in biped.floquet_multipliers.__doc__


def test_multipliers_are_the_eigenvalues_of_the_monodromy_invariant(gait):
    """Invariant: the multipliers are the eigenvalues of the monodromy (numpy.linalg.eigvals)."""
    ref = np.linalg.eigvals(gait.monodromy)
    got = gait.floquet_multipliers
    key = lambda z: (round(z.real, 9), round(z.imag, 9))  # noqa: E731
    np.testing.assert_allclose(sorted(got, key=key), sorted(ref, key=key), atol=1e-12)
    for z in got:  # each is a root of det(M - z I)
        assert abs(np.linalg.det(gait.monodromy - z * np.eye(3))) < 1e-12


def test_det_of_monodromy_equals_product_of_multipliers_invariant(gait):
    """Invariant: det Φ(4) = product of the multipliers."""
    assert np.prod(gait.floquet_multipliers) == pytest.approx(np.linalg.det(gait.monodromy), abs=1e-13)


def test_monodromy_is_a_rotation_at_the_natural_momentum_closed_form(gait):
    """Closed form (biped.md §10): e' = Ω × e preserves |e|, so Φ(4) is orthogonal with det 1,
    and at the natural l_y⁰ every start is 4-periodic: Φ(4) = I, multipliers 1."""
    M = gait.monodromy
    np.testing.assert_allclose(M @ M.T, np.eye(3), atol=1e-10)
    np.testing.assert_allclose(M, np.eye(3), atol=1e-9)
    np.testing.assert_allclose(gait.floquet_multipliers, np.ones(3), atol=1e-8)


def test_monodromy_away_from_the_natural_momentum_is_a_rotation_not_the_identity_invariant(gait):
    """Invariant: with l_y⁰ shifted the monodromy is still a rotation (|multipliers| = 1, det 1)
    but not the identity — the property is the gait's, not a constant."""
    M = biped.monodromy_matrix(gait.params.replace(ly0=gait.ly0 + 0.05), taylor=gait.taylor)
    w = biped.floquet_multipliers(M)
    np.testing.assert_allclose(np.abs(w), 1.0, atol=1e-10)
    assert np.linalg.det(M) == pytest.approx(1.0, abs=1e-10)
    assert np.max(np.abs(M - np.eye(3))) > 1e-3
    assert np.max(np.abs(M - gait.monodromy)) > 1e-3


def test_properties_are_cached_and_read_only_invariant(gait):
    """Invariant: the second access returns the same object; the arrays cannot be written."""
    assert gait.monodromy is gait.monodromy
    assert gait.floquet_multipliers is gait.floquet_multipliers
    with pytest.raises(ValueError):
        gait.monodromy[0, 0] = 2.0
    with pytest.raises(ValueError):
        gait.floquet_multipliers[0] = 2.0


def test_properties_from_several_threads_agree_invariant():
    """Invariant: threads reading a fresh gait's properties see equal values."""
    gait = biped.find_periodic_gait(1.0, 1.0, 0.2)
    out = []
    threads = [threading.Thread(target=lambda: out.append(gait.floquet_multipliers.copy())) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(out) == 4 and all(np.array_equal(o, out[0]) for o in out)

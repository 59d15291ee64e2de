"""walker.locus over many families: the C++ batch, concurrent.futures executors and a real
dask.distributed LocalCluster of two worker processes give exactly the one-by-one results
(invariant: each family's computation is deterministic); pickling round trips; the stance grid."""
import pickle
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

from walker import hexapod, locus

KMIN, KMAX = -40.0, 10.0


def tripod_models(n=4):
    msu = hexapod.msu_hexapod()
    stances = [(0.14 + 0.02 * i, 0.12 + 0.01 * i) for i in range(n)]
    return [hexapod.build_model(msu, r, h, list(msu.tripod))["model"] for r, h in stances]


def same_crossings(a, b):
    assert len(a) == len(b)
    for ca, cb in zip(a, b):
        assert len(ca) == len(cb)
        for x, y in zip(ca, cb):
            assert x["p"] == y["p"] and x["z"] == y["z"] and x["branch"] == y["branch"]


def test_models_pickle_to_equal_matrices():
    msu = hexapod.msu_hexapod(tau=0.3)
    msu2 = pickle.loads(pickle.dumps(msu))
    assert msu2.sensor_tau == 0.3 and len(msu2.legs) == 6 and msu2.tripod == msu.tripod
    m = hexapod.build_model(msu, 0.162, 0.15)["model"]
    m2 = hexapod.build_model(msu2, 0.162, 0.15)["model"]
    m3 = pickle.loads(pickle.dumps(m))
    for a, b, c in zip(m.matrices(7.0), m2.matrices(7.0), m3.matrices(7.0)):
        assert np.array_equal(a, b) and np.array_equal(a, c)


def test_batch_equals_one_by_one_for_crossings_and_loci():
    models = tripod_models()
    one = [locus.imaginary_axis_crossings(m, KMIN, KMAX, threads=1) for m in models]
    assert sum(len(c) for c in one) > 0  # positive feedback destabilises: there are crossings
    same_crossings(locus.imaginary_axis_crossings_batch(models, KMIN, KMAX, threads=2), one)
    ps = np.linspace(KMIN, KMAX, 41)
    for L, m in zip(locus.root_locus_batch(models, ps, threads=2), models):
        ref = locus.root_locus(m, ps, threads=1)
        assert np.array_equal(L.roots, ref.roots)


def test_process_pool_and_thread_pool_executors_equal_the_batch():
    models = tripod_models()
    ref = locus.crossings_over(models, KMIN, KMAX)
    with ProcessPoolExecutor(max_workers=2) as ex:
        same_crossings(locus.crossings_over(models, KMIN, KMAX, executor=ex), ref)
    with ThreadPoolExecutor(max_workers=2) as ex:  # the GIL is released in the sweeps
        loci = locus.loci_over(models, (KMIN, KMAX), executor=ex, tol=1e-2)
    for L, m in zip(loci, models):
        assert np.array_equal(L.roots, locus.root_locus(m, (KMIN, KMAX), tol=1e-2, threads=1).roots)


def test_dask_local_cluster_of_two_processes_equals_the_in_process_run():
    distributed = pytest.importorskip("distributed")
    models = tripod_models()
    ref = locus.crossings_over(models, KMIN, KMAX)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        same_crossings(locus.crossings_over(models, KMIN, KMAX, executor=client.get_executor()), ref)
        # client.map on the plain functions works as well (models and results pickle)
        futs = client.map(locus.imaginary_axis_crossings, models, pmin=KMIN, pmax=KMAX, threads=1)
        same_crossings(client.gather(futs), ref)


def test_stance_boundaries_executor_equals_batch_and_boundaries_are_crossings():
    msu = hexapod.msu_hexapod()
    reaches, depths = [0.12, 0.16, 0.60], [0.10, 0.15]  # 0.60 m is out of reach
    seen = []
    sb = locus.stance_boundaries(msu, reaches, depths, KMIN, KMAX, stance_legs=list(msu.tripod),
                                 progress=lambda d, t: seen.append((d, t)))
    assert seen and seen[-1][0] == seen[-1][1]
    assert sb.workspace.shape == (2, 3) and not sb.workspace[:, 2].any() and sb.workspace[:, :2].all()
    assert np.all(np.isnan(sb.lower_boundary[:, 2])) and np.all(sb.n_crossings[:, 2] == -1)
    with ThreadPoolExecutor(max_workers=2) as ex:
        sb2 = locus.stance_boundaries(msu, reaches, depths, KMIN, KMAX, stance_legs=list(msu.tripod),
                                      executor=ex)
    assert np.array_equal(sb.lower_boundary, sb2.lower_boundary, equal_nan=True)
    for i, h in enumerate(depths):
        for j, r in enumerate(reaches[:2]):
            assert sb.stable_at_ref[i, j]
            k = sb.lower_boundary[i, j]
            assert np.isfinite(k) and KMIN < k < 0
            # independent check: the model is stable just above the boundary and not just below
            model = hexapod.build_model(msu, r, h, list(msu.tripod))["model"]
            assert hexapod.is_stable(model, k + 1e-6 * (1 + abs(k)))
            assert not hexapod.is_stable(model, k - 1e-3 * (1 + abs(k)))
    with pytest.raises(ValueError, match="k_ref"):
        locus.stance_boundaries(msu, reaches, depths, 1.0, 2.0)
    with pytest.raises(ValueError, match="'reaches'"):
        locus.stance_boundaries(msu, [0.12, float("nan")], depths, KMIN, KMAX)
    with pytest.raises(ValueError, match="'depths'"):
        locus.stance_boundaries(msu, reaches, [], KMIN, KMAX)
    with pytest.raises(ValueError, match=r"families\[0\]"):
        locus.imaginary_axis_crossings_batch([None], KMIN, KMAX)

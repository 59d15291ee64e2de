"""Thread stress: the long computations called from 8 Python threads at once give
results bit-identical to serial calls (invariant: no shared mutable state, and the C++ pools'
results do not depend on their thread count), and the GIL is released inside them.

Each case computes serial references first (threads=1 where the function has a ``threads=``
option), then starts 8 threading.Threads that meet at a Barrier and call the same function
at once, on inputs that vary with the thread index (pairs of threads share an input, so the
same work also runs twice simultaneously), each with its own C++ pool (threads=2 or 3) where
there is one. Results are compared field by field: every array by dtype, shape and bytes
(np.array_equal(equal_nan=True) and the raw bits: NaN payloads and signed zeros included),
every scalar by == (and its bits for floats).

The GIL test does not time anything: with the switch interval raised to 30 s (so that no
thread is ever forced to give up the GIL), a Python thread counts while another thread is
inside the C++ call; the count can be nonzero only if the call released the GIL (a negative
control, a Python busy loop, leaves it at exactly 0).
"""
from __future__ import annotations

import math
import struct
import sys
import threading
import time

import numpy as np
import pytest

from walker import biped, hexapod, locus, models, poly

N_THREADS = 8


# ----------------------------------------------------------------------------- comparison
def _fields(obj):
    """Public data attributes of a result object (pybind11 classes, plain objects)."""
    out = {}
    for name in dir(obj):
        if name.startswith("_"):
            continue
        try:
            v = getattr(obj, name)
        except Exception as e:  # a property that raises must raise the same way for both
            v = ("raises", type(e).__name__, str(e))
        if callable(v) and not isinstance(v, (np.ndarray, list, tuple, dict)):
            continue
        out[name] = v
    return out


def assert_bit_identical(a, b, where="result", depth=0):
    """a and b equal bit for bit: arrays by dtype/shape/bytes, floats by bits, containers and
    result objects field by field. Returns the number of arrays and scalars compared."""
    assert type(a) is type(b), f"{where}: type {type(a).__name__} != {type(b).__name__}"
    if isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape, f"{where}: {a.dtype}{a.shape} != {b.dtype}{b.shape}"
        assert np.array_equal(a, b, equal_nan=a.dtype.kind in "fc"), f"{where}: arrays differ"
        assert np.ascontiguousarray(a).tobytes() == np.ascontiguousarray(b).tobytes(), f"{where}: bits differ"
        return 1
    if isinstance(a, float):
        assert a == b or (math.isnan(a) and math.isnan(b)), f"{where}: {a!r} != {b!r}"
        assert struct.pack("<d", a) == struct.pack("<d", b), f"{where}: bits of {a!r} and {b!r} differ"
        return 1
    if isinstance(a, complex):
        return assert_bit_identical(a.real, b.real, where + ".real") + assert_bit_identical(a.imag, b.imag, where + ".imag")
    if isinstance(a, (bool, int, str, bytes, type(None))) or hasattr(type(a), "__members__"):  # enums too
        assert a == b, f"{where}: {a!r} != {b!r}"
        return 1
    if isinstance(a, (list, tuple)):
        assert len(a) == len(b), f"{where}: length {len(a)} != {len(b)}"
        return sum(assert_bit_identical(x, y, f"{where}[{i}]", depth + 1) for i, (x, y) in enumerate(zip(a, b)))
    if isinstance(a, dict):
        assert a.keys() == b.keys(), f"{where}: keys {sorted(a)} != {sorted(b)}"
        return sum(assert_bit_identical(a[k], b[k], f"{where}[{k!r}]", depth + 1) for k in a)
    assert depth < 6, f"{where}: nested too deep"
    fa, fb = _fields(a), _fields(b)
    assert fa.keys() == fb.keys(), f"{where}: fields differ"
    assert fa, f"{where}: {type(a).__name__} has no data fields to compare"
    return sum(assert_bit_identical(fa[k], fb[k], f"{where}.{k}", depth + 1) for k in fa)


def run_concurrently(fn, n=N_THREADS):
    """fn(i) for i in range(n) on n threads released together by a Barrier; the results in
    order (an exception in a thread is re-raised here)."""
    barrier = threading.Barrier(n)
    results, errors = [None] * n, [None] * n

    def work(i):
        try:
            barrier.wait(timeout=60)
            results[i] = fn(i)
        except BaseException as e:  # noqa: BLE001 - re-raised in the main thread
            errors[i] = e

    threads = [threading.Thread(target=work, args=(i,), name=f"stress-{i}") for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
        assert not t.is_alive(), f"{t.name} did not finish (hang?)"
    for e in errors:
        if e is not None:
            raise e
    return results


def check_stress(call, variants=4):
    """call(v, threads) for v in range(variants): serial (threads=1) references, then 8
    concurrent calls (thread i: variant i % variants, threads 2 or 3), bit for bit."""
    serial = [call(v, 1) for v in range(variants)]
    got = run_concurrently(lambda i: call(i % variants, 2 + i % 2))
    compared = 0
    for i, r in enumerate(got):
        compared += assert_bit_identical(r, serial[i % variants], f"thread {i}")
    assert compared > 0
    return serial


# ----------------------------------------------------------------------------- fixtures
@pytest.fixture(scope="module")
def machine():
    return hexapod.msu_hexapod()


@pytest.fixture(scope="module")
def tripod_families(machine):
    """Gain families of the MSU tripod at four stances (each has real roots through 0 near
    k = -1.5, so the crossing searches find something)."""
    stances = [(0.2, 0.15), (0.18, 0.15), (0.2, 0.13), (0.16, 0.14)]
    return [locus.gain_family(hexapod.build_model(machine, r, d, [0, 3, 4])["model"]) for r, d in stances]


@pytest.fixture(scope="module")
def msu_model():
    return models.load("msu").small_motion_model()


# ----------------------------------------------------------------------------- the comparator
def test_comparator_detects_one_ulp_nan_payload_and_signed_zero_differences():
    """The comparison is not vacuous: one ulp, -0.0 vs 0.0, a NaN vs a number all fail."""
    a = np.array([1.0, 0.0, np.nan])
    assert assert_bit_identical(a, a.copy()) == 1
    for b in (np.array([np.nextafter(1.0, 2.0), 0.0, np.nan]), np.array([1.0, -0.0, np.nan]),
              np.array([1.0, 0.0, 1.0]), a.astype(np.float32)):
        with pytest.raises(AssertionError):
            assert_bit_identical(a, b)
    with pytest.raises(AssertionError):
        assert_bit_identical({"p": 0.1}, {"p": 0.1 + 1e-17 + 2**-56})


# ----------------------------------------------------------------------------- locus
def test_root_locus_grid_and_vectors_from_8_threads_are_bit_identical_to_serial(tripod_families):
    ps = np.linspace(-5.0, 60.0, 66)
    refs = check_stress(lambda v, t: locus.root_locus(tripod_families[v], ps, threads=t, vectors=v % 2 == 1))
    assert refs[0].roots.shape == (66, 30)
    assert np.isnan(refs[0].slope).any() and not np.isnan(refs[1].slope).any()  # both paths ran


def test_root_locus_adaptive_from_8_threads_is_bit_identical_to_serial(tripod_families):
    refs = check_stress(lambda v, t: locus.root_locus(tripod_families[v], (-5.0, 5.0), tol=5e-2, threads=t))
    assert all(r.p.size > 10 for r in refs)


def test_imaginary_axis_crossings_from_8_threads_are_bit_identical_to_serial(tripod_families):
    refs = check_stress(lambda v, t: locus.imaginary_axis_crossings(tripod_families[v], -5.0, 5.0, threads=t,
                                                                    sweep_tol=5e-2))
    assert all(len(c) > 0 for c in refs)  # the real roots through 0 near k = -1.5


def test_locus_batches_and_stable_intervals_from_8_threads_are_bit_identical_to_serial(tripod_families):
    ps = np.linspace(-5.0, 5.0, 21)

    def call(v, t):
        fams = tripod_families[v:] + tripod_families[:v]
        return (locus.root_locus_batch(fams[:3], ps, threads=t),
                locus.imaginary_axis_crossings_batch(fams[:2], -2.5, 0.5, threads=t, sweep_tol=5e-2),
                locus.stable_intervals(fams[0], -2.5, 0.5, threads=t))

    refs = check_stress(call, variants=2)
    assert len(refs[0][0]) == 3 and len(refs[0][1]) == 2 and all(len(c) > 0 for c in refs[0][1])
    assert len(refs[0][2]) > 0


# ----------------------------------------------------------------------------- hexapod
def test_stability_map_from_8_threads_with_progress_is_bit_identical_to_serial(machine):
    reach, depth = np.linspace(0.05, 0.3, 5), np.linspace(0.05, 0.25, 4)
    gains = [[40.0, 320.0], [40.0], [320.0], [10.0, 40.0]]
    calls = [0] * 4

    def progress(done, total):  # from the calling thread, with the GIL
        assert 0 <= done <= total == 20
        calls[0] += 1

    def call(v, t):
        stance = None if v < 2 else [0, 3, 4]
        return hexapod.stability_map(machine, reach, depth, gains=gains[v], stance_legs=stance, threads=t,
                                     progress=progress if v % 2 == 0 else None)

    refs = check_stress(call)
    assert refs[0].workspace.sum() > 5 and calls[0] > 0


def test_characteristic_roots_over_many_k_from_8_threads_are_bit_identical_to_serial(msu_model):
    ks = np.linspace(0.0, 400.0, 25)

    def call(v, _t):
        return [hexapod.characteristic_roots(msu_model, float(k) + v, eigenvectors=v % 2 == 1) for k in ks]

    refs = check_stress(call)
    assert refs[1][0].right.shape == (24, 48)


def test_simulate_from_8_threads_is_bit_identical_to_serial(msu_model):
    t = np.linspace(0.0, 1.0, 101)

    def call(v, _t):
        return hexapod.simulate(msu_model, 40.0 + 40.0 * v, t, q0=[1e-3 * (v + 1), 0, 2e-3, 0, 1e-3, 0],
                                forces=[hexapod.Forcing.step(v, [0.0, 0.0, -100.0], t0=0.1)],
                                method="bdf" if v < 3 else "adams")

    refs = check_stress(call)
    assert refs[0].q.shape == (101, 6)


# ----------------------------------------------------------------------------- biped
def test_find_periodic_gait_from_8_threads_is_bit_identical_to_serial():
    thetas = np.linspace(0.0, 0.2, 15)

    def call(v, _t):
        return [biped.find_periodic_gait(1.0 + 0.1 * v, 1.0, 2.0, float(th),
                                         method="newton" if v % 2 == 0 else "fixed_point") for th in thetas]

    refs = check_stress(call)
    assert all(g.residual < 1e-8 for r in refs for g in r)


def _balancer_case(v):
    M, G, V, T = 70.0, 9.81, 1.2, 1.2
    T0, P = T / 4, 70.0 * 9.81
    A = P * V * T0**3
    body = biped.Body.symmetric(M, G, A, A / 2.0)
    track = biped.comfortable_gait_track(V, T, A / (P * T0**2), steps=6)
    return body, biped.comfortable_line(0.0, 0.9, V), track, biped.BalancerState.from_euler(0.01 * v, 0.0, 0.0)


def test_simulate_balancer_from_8_threads_is_bit_identical_to_serial():
    cases = [_balancer_case(v) for v in range(4)]
    t = np.linspace(0.0, 2.4, 121)

    def call(v, _t):
        body, traj, track, x0 = cases[v]
        return biped.simulate_balancer(body, traj, track, x0, t, method="adams" if v < 2 else "bdf")

    refs = check_stress(call)
    assert refs[0].euler.shape == (121, 3)


# ----------------------------------------------------------------------------- poly
def test_poly_roots_batch_and_sweep_from_8_threads_are_bit_identical_to_serial():
    rng = np.random.default_rng(9)
    polys = [rng.standard_normal(rng.integers(2, 31)) for _ in range(150)]
    blocks = [rng.standard_normal((300, d + 1)) for d in (3, 8, 15, 24)]
    p0, p1 = np.poly(rng.standard_normal(10)), rng.standard_normal(6)

    def call(v, t):
        return ([poly.roots(p) for p in polys[v::4]],
                [poly.roots(p, return_error=True) for p in polys[v::8]],
                poly.roots_batch(blocks[v], threads=t),
                poly.roots_sweep(p0, p1, np.linspace(-2.0, 2.0, 200) + v, threads=t))

    check_stress(call)


# ----------------------------------------------------------------------------- the GIL
def _counts_inside(call):
    """How often this thread counts while another thread is inside call().

    The switch interval is raised to 30 s for the measurement, so a thread holding the GIL
    (a C++ call that does not release it, or Python bytecode) is never made to give it up:
    this thread can then count only while the other one has released the GIL. This thread
    sleeps 0.1 ms between counts (releasing the GIL, so that the worker gets it back at once
    when the call returns). The worker sets `inside` just before the call and `done` just
    after, holding the GIL in between unless the call releases it."""
    state = {"inside": False, "done": False}
    go = threading.Event()

    def worker():
        go.wait()
        state["inside"] = True
        call()
        state["done"] = True

    old = sys.getswitchinterval()
    sys.setswitchinterval(30.0)
    try:
        th = threading.Thread(target=worker)
        th.start()
        go.set()
        counts = 0
        while not state["done"]:
            if state["inside"]:
                counts += 1
            time.sleep(1e-4)
        th.join()
    finally:
        sys.setswitchinterval(old)
    return counts


def _python_busy_loop():
    deadline = time.perf_counter() + 0.2
    while time.perf_counter() < deadline:
        pass


def test_the_gil_probe_sees_nothing_inside_a_call_that_holds_the_gil():
    """Negative control: 0.2 s of Python bytecode holds the GIL; the counter stays at 0."""
    assert _counts_inside(_python_busy_loop) == 0


@pytest.mark.parametrize("name", ["root_locus", "crossings", "stability_map", "characteristic_roots", "simulate",
                                  "roots_batch", "find_periodic_gait", "simulate_balancer"])
def test_a_python_thread_keeps_running_while_another_is_inside_the_cpp_call_gil_released(
        name, machine, tripod_families, msu_model):
    X = np.random.default_rng(3).standard_normal((1500, 21))
    body, traj, track, x0 = _balancer_case(0)
    calls = {
        "root_locus": lambda: locus.root_locus(tripod_families[0], (0.0, 30.0), tol=1e-2, threads=1),
        "crossings": lambda: locus.imaginary_axis_crossings(tripod_families[1], -2.5, 0.5, threads=1),
        "stability_map": lambda: hexapod.stability_map(machine, np.linspace(0.05, 0.3, 6), np.linspace(0.05, 0.25, 5),
                                                       gains=[40.0, 320.0], threads=1),
        "characteristic_roots": lambda: [hexapod.characteristic_roots(msu_model, k, condition_numbers=True)
                                         for k in np.linspace(0.0, 400.0, 100)],
        "simulate": lambda: hexapod.simulate(msu_model, 40.0, np.linspace(0.0, 3.0, 301), q0=[1e-3, 0, 0, 0, 0, 0],
                                             rtol=1e-11, atol=1e-15),
        "roots_batch": lambda: poly.roots_batch(X, threads=1),
        "find_periodic_gait": lambda: [biped.find_periodic_gait(1.0, 1.0, 2.0, th) for th in np.linspace(0, 0.2, 300)],
        "simulate_balancer": lambda: biped.simulate_balancer(body, traj, track, x0, np.linspace(0.0, 3.6, 181),
                                                             rtol=1e-12, atol=1e-14),
    }
    # Holding the GIL, the call would leave the count at exactly 0 (the control above); a
    # released GIL lets this thread count while the call runs. The call is repeated for at least
    # 0.3 s (a single simulate_balancer takes 3 ms: with the other core busy, the OS may not wake
    # this thread within one call); between the repetitions the worker holds the GIL (bytecode),
    # so only the released intervals count.
    call = calls[name]

    def repeated():
        deadline = time.perf_counter() + 0.3
        call()
        while time.perf_counter() < deadline:
            call()

    assert _counts_inside(repeated) >= 1, f"{name}: no Python thread ran while the call was in C++"

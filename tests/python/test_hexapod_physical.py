"""walker.hexapod, the physical machine (hexapod.md §6–§7, §12): builder invariants from Python,
maps against per-point analyses (independent calls), threads, progress, the section-5 report
and the CLI figure, bad input."""
import subprocess
import sys

import numpy as np
import pytest

import walker
from walker import hexapod
from walker.cli import section5


def small_grid(n=7):
    return hexapod.workspace_grid(hexapod.msu_hexapod(), n, n)


def test_build_model_msu_paper_statements_section_12():
    m = hexapod.msu_hexapod()
    built = hexapod.build_model(m, 0.162, 0.1507)
    A = built["A"]
    assert 3 < A[0, 0] < 30                               # the paper's M ~ 10 kg
    assert np.allclose(A, A.T) and np.all(np.linalg.eigvalsh(A) > 0)
    slow = hexapod.slow_reduced(built["model"], 160.0)
    f = np.abs(slow.roots[slow.roots.imag > 0]) / (2 * np.pi)     # natural frequencies |z|/2pi
    assert len(f) == 6 and f.max() / f.min() < 2          # six slow frequencies within a factor 2
    assert m.length_unit == pytest.approx(0.075 + 0.1 + 0.35)


def test_stability_map_equals_per_point_analyses_and_threads_are_bitwise_equal():
    m = hexapod.msu_hexapod()
    reach, depth = small_grid(6)
    gains = [40.0, 320.0]
    a = hexapod.stability_map(m, reach, depth, gains=gains, threads=1)
    b = hexapod.stability_map(m, reach, depth, gains=gains, threads=2)
    assert a.stability_degree.shape == (2, 6, 6) and a.workspace.shape == (6, 6)
    for name in ("stability_degree", "fast_rho", "slow_rho", "slow_rho_scalar", "Ps_min_eig"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    ii, jj = np.nonzero(a.workspace == 1)
    assert len(ii) > 5
    for i, j in list(zip(ii, jj))[:4]:
        built = hexapod.build_model(m, reach[j], depth[i])
        for g, k in enumerate(gains):
            assert a.stability_degree[g, i, j] == pytest.approx(hexapod.stability_degree(built["model"], k), rel=1e-12)
            sm = hexapod.slow_metelitsyn(built["model"], k, m.length_unit)
            assert a.slow_rho_scalar[g, i, j] == pytest.approx(sm.rho_scalar, rel=1e-12)
    assert np.all(np.isnan(a.stability_degree[:, a.workspace == 0]))


def test_stability_map_progress_and_cancellation():
    m = hexapod.msu_hexapod()
    reach, depth = small_grid(5)
    seen = []
    hexapod.stability_map(m, reach, depth, gains=[40.0], threads=2, progress=lambda d, t: seen.append((d, t)))
    assert seen[-1] == (25, 25) and all(d1 <= d2 for (d1, _), (d2, _) in zip(seen, seen[1:]))

    def cancel(done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        hexapod.stability_map(m, reach, depth, gains=[40.0], threads=2, progress=cancel)


def test_physical_bad_input_raises_named_errors():
    m = hexapod.msu_hexapod()
    with pytest.raises(ValueError, match="knee"):
        hexapod.msu_hexapod(knee="sideways")
    with pytest.raises(ValueError, match="sensor"):
        hexapod.msu_hexapod(sensor="rubber")
    with pytest.raises(ValueError, match="unreachable"):
        hexapod.build_model(m, 1.0, 0.1)
    with pytest.raises(ValueError, match="near-singular"):
        hexapod.leg_stance(m, 0, 1e-12, 0.1)
    with pytest.raises(ValueError, match="stance_legs"):
        hexapod.stability_map(m, [0.1], [0.1], stance_legs=[0, 1, 7])
    with pytest.raises(walker.InvalidArgumentError, match="gains"):
        hexapod.stability_map(m, [0.1], [0.1], gains=[-1.0])


def test_section5_report_lists_the_five_claims_with_verdicts():
    text, maps = section5.report(n=8)
    for claim in ("(i) six legs, k = 40", "(ii) tripod, k = 240", "(iii) six legs", "(iv) tripod",
                  "(v) six legs"):
        assert claim in text
    assert text.count("reproduce") >= 5
    assert "(iii) six legs, k ≤ 1000" in maps


def test_cli_plot_maps_writes_a_png(tmp_path):
    out = tmp_path / "maps.png"
    r = subprocess.run([sys.executable, "-m", "walker", "plot", "maps", "--grid", "8", "--plot", str(out)],
                       capture_output=True, text=True, check=True)
    assert out.stat().st_size > 10_000
    assert "figure written" in r.stderr and "fast_degree from" in r.stdout   # (no progress bar off a terminal)


def test_stability_map_outputs_compute_only_what_is_asked_and_equal_the_full_map():
    """Invariant: an output computed alone (or with another) equals the full map's bit for bit;
    what was not asked for raises AttributeError naming the outputs argument."""
    names = ("stability_degree", "fast_degree", "slow_degree", "fast_rho", "fast_rho_scalar", "slow_rho",
             "slow_rho_scalar", "fast_exact", "slow_exact", "Ps_min_eig")
    for machine, stance in ((hexapod.msu_hexapod(), None),
                            (hexapod.msu_hexapod(knee="down", sensor="joints", tau=1e-3), [0, 3, 4])):
        reach, depth = small_grid(5)
        gains = [0.0, 200.0]
        full = hexapod.stability_map(machine, reach, depth, gains=gains, stance_legs=stance, threads=2)
        assert full.outputs == names
        for asked in (["stability_degree"], "fast_degree", ["fast_rho_scalar"], ["slow_exact", "Ps_min_eig"],
                      ("fast_exact", "slow_degree")):
            part = hexapod.stability_map(machine, reach, depth, gains=gains, stance_legs=stance, threads=1,
                                         outputs=asked)
            want = {asked} if isinstance(asked, str) else set(asked)
            want |= {"fast_rho", "fast_rho_scalar"} if want & {"fast_rho", "fast_rho_scalar"} else set()
            want |= {"slow_rho", "slow_rho_scalar"} if want & {"slow_rho", "slow_rho_scalar"} else set()
            assert set(part.outputs) == want
            np.testing.assert_array_equal(part.workspace, full.workspace)
            for n in names:
                if n in want:
                    np.testing.assert_array_equal(getattr(part, n), getattr(full, n))
                else:
                    assert not hasattr(part, n)
                    with pytest.raises(AttributeError, match=f"{n} was not computed.*outputs"):
                        getattr(part, n)


def test_stability_map_outputs_bad_names_raise_named_errors():
    m = hexapod.msu_hexapod()
    for bad, msg in ((["stability"], "unknown output 'stability'"), ([], "outputs.*empty"), ([1], "outputs.*names"),
                     (3, "outputs")):
        with pytest.raises(walker.InvalidArgumentError, match=msg):
            hexapod.stability_map(m, [0.1], [0.1], outputs=bad)

"""What the Python benchmark scripts share: timing, formatting, the environment header
(versions, load, BLAS threading) and reading google-benchmark JSON."""
from __future__ import annotations

import json
import os
import sys
import platform
import statistics
import timeit
from contextlib import nullcontext
from typing import Callable, ContextManager, Optional

import numpy as np

import walker

_SCALE = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
_NOT_COUNTERS = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
                 "iterations", "real_time", "cpu_time", "time_unit", "family_index",
                 "per_family_instance_index", "aggregate_name", "aggregate_unit", "label"}


def median_time(fn: Callable[[], object], *, repeat: int, min_time: float = 0.2) -> float:
    """Median seconds per call of fn over `repeat` timeit repeats, each at least ~min_time."""
    timer = timeit.Timer(fn)
    number, _ = timer.autorange()
    number = max(1, int(number * min_time / 0.2))
    return statistics.median(t / number for t in timer.repeat(repeat=repeat, number=number))


def fmt(t: float) -> str:
    """A duration in µs, ms or s."""
    if t < 1e-3:
        return f"{t * 1e6:.2f} µs"
    if t < 1.0:
        return f"{t * 1e3:.2f} ms"
    return f"{t:.2f} s"


def blas_limiter(choice: str) -> ContextManager[object]:
    """--blas-threads: "1" limits BLAS/LAPACK to one thread in-process (threadpoolctl)."""
    if choice == "1":
        from threadpoolctl import threadpool_limits
        return threadpool_limits(limits=1, user_api="blas")
    return nullcontext()


def blas_report() -> list[str]:
    lines = []
    env = os.environ.get("OPENBLAS_NUM_THREADS")
    lines.append("OPENBLAS_NUM_THREADS is " + (f"set to {env!r}" if env is not None else "not set"))
    try:
        from threadpoolctl import threadpool_info
    except ImportError:  # pragma: no cover - threadpoolctl is a bench extra
        lines.append("threadpoolctl not installed: BLAS thread pools unknown")
        return lines
    for info in threadpool_info():
        lines.append(
            f"threadpoolctl: {info.get('user_api')}/{info.get('internal_api')} "
            f"{info.get('version')} ({info.get('architecture', '?')}), "
            f"{info.get('num_threads')} threads, {os.path.basename(info.get('filepath', '?'))}")
    return lines


def environment(blas_threads: str, extra_versions: str = "") -> list[str]:
    """The report's header bullets: versions, CPUs, load average, BLAS threading."""
    out = [f"- walker {walker.__version__}, numpy {np.__version__}{extra_versions}, Python "
           f"{platform.python_version()}, {platform.machine()}, {os.cpu_count()} logical CPUs"]
    try:
        load = os.getloadavg()
        out.append(f"- load average at start: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    except OSError:
        pass
    out.append(f"- --blas-threads {blas_threads}")
    out.extend("- " + s for s in blas_report())
    return out


def load_google_benchmark(path: str, *, per_item: bool = False) -> list[tuple[str, float, dict]]:
    """(name, seconds per iteration, counters) of every google-benchmark entry in the JSON
    file (median aggregates preferred when the benchmark ran with repetitions). per_item: for
    a batch benchmark (items_per_second set) the time is per item instead."""
    with open(path) as f:
        data = json.load(f)
    entries = data.get("benchmarks", [])
    if any(b.get("aggregate_name") == "median" for b in entries):
        entries = [b for b in entries if b.get("aggregate_name") == "median"]
    out = []
    for b in entries:
        if "real_time" not in b:
            continue
        t = b["real_time"] * _SCALE[b.get("time_unit", "ns")]
        if per_item and b.get("items_per_second"):
            t = 1.0 / b["items_per_second"]
        counters = {k: v for k, v in b.items() if k not in _NOT_COUNTERS and isinstance(v, (int, float))}
        out.append((b.get("run_name", b["name"]), t, counters))
    return out


def emit(lines: list[str], out: Optional[str]) -> None:
    """Print the markdown report and also write it to `out` when given."""
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if out:
        with open(out, "w") as f:
            f.write(text)


def google_benchmark_table(path: str, heading: str) -> list[str]:
    """Markdown lines: `heading`, then one row per google-benchmark entry of the JSON file
    (time per iteration and the counters)."""
    import os

    out = ["", f"C++ (google-benchmark, `{os.path.basename(path)}`), {heading}:", "",
           "| C++ benchmark | time | counters |", "|---|---:|---|"]
    entries = load_google_benchmark(path)
    if not entries:
        out.append(f"| (no entries in {path}) | | |")
    for name, tc, extra in entries:
        ex = ", ".join(f"{k}={v:.3g}" for k, v in extra.items())
        out.append(f"| `{name}` | {fmt(tc)} | {ex} |")
    return out

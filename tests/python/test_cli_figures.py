"""The figure conventions of every `walker` command: --plot FILE (required by `walker plot`),
--xlim/--ylim reaching the saved figure's axes, no overwrite of a file walker did not write
unless --force, progress only on a terminal; and the printed root order, the help examples and
the missing-model-file message."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import walker.plot
from walker import cli, hexapod, models

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "models"
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture
def saved(monkeypatch):
    """The figures the CLI writes (walker.plot.save is what it calls), in order."""
    figs = []
    real = walker.plot.save

    def spy(fig, path, dpi=120):
        figs.append(fig.figure if hasattr(fig, "get_xlim") else fig)
        return real(fig, path, dpi=dpi)

    monkeypatch.setattr(walker.plot, "save", spy)
    return figs


def main_axes(fig):
    return [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]


@pytest.mark.parametrize("argv", [["plot", "maps", "--grid", "3"], ["plot", "transient"]])
def test_plot_subcommands_without_plot_exit_2_naming_plot_and_write_no_default_file(
        capsys, tmp_path, monkeypatch, argv):
    monkeypatch.chdir(tmp_path)
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert "bad input" in err and "--plot" in err
    assert list(tmp_path.iterdir()) == []            # no maps.png / transient.png appeared
    assert cli.main(argv + ["--out", "x.png"]) == 2
    assert "--out: renamed to --plot" in capsys.readouterr().err


def test_xlim_ylim_reach_the_saved_locus_figure(capsys, tmp_path, saved):
    out = tmp_path / "locus.png"
    assert cli.main(["hexapod", "locus", "--k", "0:100:11", "--plot", str(out),
                     "--xlim=-30:2", "--ylim=-40:40"]) == 0
    (ax,) = main_axes(saved[-1])
    assert ax.get_xlim() == (-30.0, 2.0) and ax.get_ylim() == (-40.0, 40.0)
    assert out.read_bytes()[:8] == PNG


def test_locus_default_frame_of_the_cli_figure_excludes_the_far_real_roots(capsys, tmp_path, saved):
    assert cli.main(["hexapod", "locus", "--k", "0:1000:21", "--plot", str(tmp_path / "l.png")]) == 0
    (ax,) = main_axes(saved[-1])
    far = hexapod.characteristic_roots(models.load("msu").small_motion_model(), 0.0).values.real.min()
    assert far < -1e4 and far < 100 * ax.get_xlim()[0] < 0 < ax.get_xlim()[1]


@pytest.mark.parametrize("argv", [["hexapod", "roots", "--k", "160"],
                                  ["hexapod", "simulate", "--t-end", "0.1", "--samples", "3"],
                                  ["biped", "periodic"]])
def test_xlim_ylim_reach_every_axes_of_ad_hoc_figures(capsys, tmp_path, saved, argv):
    assert cli.main(argv + ["--plot", str(tmp_path / "f.png"), "--xlim=-5:1", "--ylim", "0.5:2"]) == 0
    for ax in main_axes(saved[-1]):
        assert ax.get_xlim() == (-5.0, 1.0) and ax.get_ylim() == (0.5, 2.0)


def test_plot_maps_takes_a_model_file_and_limits(capsys, tmp_path, saved):
    out = tmp_path / "m.png"
    assert cli.main(["plot", "maps", "--model", str(EXAMPLES / "msu_hexapod.toml"), "--grid", "4",
                     "--threads", "1", "--plot", str(out), "--xlim", "0.6:1.2"]) == 0
    axes = main_axes(saved[-1])
    assert len(axes) == 1 and axes[0].get_xlim() == (0.6, 1.2)
    assert cli.main(["plot", "maps", "--model", str(EXAMPLES / "msu_hexapod.toml"), "--tau", "1",
                     "--plot", str(out)]) == 2
    assert "--tau" in capsys.readouterr().err


def test_an_existing_file_walker_did_not_write_is_kept_unless_force(capsys, tmp_path):
    f = tmp_path / "mine.png"
    f.write_bytes(b"my holiday photo")
    argv = ["hexapod", "roots", "--k", "160", "--plot", str(f)]
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert "--force" in err and "not written by walker" in err
    assert f.read_bytes() == b"my holiday photo"
    assert cli.main(argv + ["--force"]) == 0
    assert f.read_bytes()[:8] == PNG and walker.plot._written_by_walker(f)
    # walker's own figure is replaced without --force (a rerun)
    before = f.stat().st_mtime_ns
    assert cli.main(["hexapod", "roots", "--k", "100", "--plot", str(f)]) == 0
    assert f.stat().st_mtime_ns >= before and walker.plot._written_by_walker(f)
    # the same for `walker plot`
    g = tmp_path / "other.svg"
    g.write_text("<svg></svg>")
    assert cli.main(["plot", "maps", "--grid", "3", "--plot", str(g)]) == 2
    assert g.read_text() == "<svg></svg>"


def test_plot_transient_prints_no_progress_when_stderr_is_a_pipe(tmp_path):
    out = tmp_path / "tr.png"
    r = subprocess.run([sys.executable, "-m", "walker", "plot", "transient", "--t-end", "0.5",
                        "--plot", str(out)], capture_output=True, text=True, timeout=600,
                       env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    # stderr is a pipe: only the final "figure written" line, no progress lines
    assert r.stderr.strip().splitlines() == [f"figure written to {out}"]
    assert "Tikhonov error slope" in r.stdout


@pytest.mark.parametrize("model", ["msu", "msu-tripod"])
def test_roots_are_printed_in_the_api_order(capsys, model):
    code = cli.main(["hexapod", "roots", "--model", model, "--k", "160", "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    got = np.array([r[0] + 1j * r[1] for r in json.loads(out)["rows"]])
    api = hexapod.characteristic_roots(models.load(model).small_motion_model(), 160.0).values
    np.testing.assert_array_equal(got, api)
    pairs = np.flatnonzero(got.imag != 0)
    assert pairs.size and np.all(got[pairs[::2]].imag > 0)     # +imag first in every pair


def test_every_example_in_biped_periodic_help_runs(capsys):
    assert cli.main(["biped", "periodic", "--help"]) == 0
    text = " ".join(capsys.readouterr().out.split())
    examples = re.findall(r"e\.g\. (--\w+[ =]\S+)", text)
    assert len(examples) == 4, examples
    for ex in examples:
        argv = ["biped", "periodic"] + ex.replace(")", "").split(" ") + ["--json"]
        code = cli.main(argv)
        out, err = capsys.readouterr()
        assert code == 0, (ex, err)
        assert len(json.loads(out)["rows"]) >= 1


def test_a_missing_model_file_says_no_such_file(capsys):
    assert cli.main(["hexapod", "roots", "--model", "nosuch.toml"]) == 2
    err = capsys.readouterr().err
    assert "walker: bad input: nosuch.toml: no such file" in err and ": :" not in err

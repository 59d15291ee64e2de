"""`walker hexapod {roots,locus,map,freq,simulate}`: every subcommand on the built-in models and
model files, its --json/--csv output parsed and checked against the Python API called directly
(independent computation); bad options and bad model files exit 2 naming the option or key."""
from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

from walker import cli, hexapod, locus, models

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "models"
PNG = b"\x89PNG\r\n\x1a\n"


def run_json(capsys, *argv):
    code = cli.main(["hexapod", *argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def msu_model(name="msu"):
    return models.load(name).small_motion_model()


def test_roots_single_gain_equals_characteristic_roots(capsys):
    doc = run_json(capsys, "roots", "--k", "160")
    cr = hexapod.characteristic_roots(msu_model(), 160.0)
    got = np.array([r[0] + 1j * r[1] for r in doc["rows"]])
    assert len(got) == len(cr) == 48
    assert np.allclose(np.sort_complex(got), np.sort_complex(cr.values), rtol=1e-12, atol=1e-9)
    assert doc["meta"]["stability_degree_per_s"] == pytest.approx(cr.stability_degree, rel=1e-12)
    assert doc["meta"]["stable"] is bool(cr.stable)
    # derived columns: frequency |z|/2pi and damping -Re z/|z|
    for re, im, f, zeta, _ in doc["rows"]:
        assert f == pytest.approx(math.hypot(re, im) / (2 * math.pi), rel=1e-12)


def test_roots_gain_range_equals_stability_degree_per_k(capsys):
    doc = run_json(capsys, "roots", "--model", "msu-tripod", "--k", "0:300:4")
    model = msu_model("msu-tripod")
    assert [r[0] for r in doc["rows"]] == pytest.approx([0, 100, 200, 300])
    for k, stable, delta, *_ in doc["rows"]:
        assert delta == pytest.approx(hexapod.stability_degree(model, k), rel=1e-12)
        assert stable == hexapod.is_stable(model, k)


def test_roots_csv_parses_and_matrix_model_file(capsys):
    code = cli.main(["hexapod", "roots", "--model", str(EXAMPLES / "matrix_example.toml"), "--k", "10", "--csv"])
    out = capsys.readouterr().out
    assert code == 0
    rows = list(csv.DictReader(io.StringIO(out)))
    cr = hexapod.characteristic_roots(models.load(EXAMPLES / "matrix_example.toml").small_motion_model(), 10.0)
    assert len(rows) == len(cr)
    assert max(float(r["re"]) for r in rows) == pytest.approx(-cr.stability_degree, rel=1e-12)


def test_locus_crossings_and_branches_equal_walker_locus(capsys):
    model = msu_model()
    doc = run_json(capsys, "locus", "--k=-3:0:31")   # argparse: a negative value needs --k=
    cr = locus.imaginary_axis_crossings(model, -3.0, 0.0)
    assert len(doc["rows"]) == len(cr) > 0           # the MSU boundary at negative k (positive feedback)
    for row, c in zip(doc["rows"], cr):
        assert row[0] == pytest.approx(c["p"], rel=1e-12) and row[2] == c["direction"]
    doc = run_json(capsys, "locus", "--k", "0:100:11", "--branches")
    L = locus.root_locus(model, np.linspace(0, 100, 11))
    z = np.array([r[2] + 1j * r[3] for r in doc["rows"]]).reshape(L.roots.shape)
    assert np.array_equal(z, L.roots)


def test_map_equals_stability_map_on_a_non_square_grid(capsys):
    # 4 reaches x 3 depths (non-square, so a transposed index fails); every row is checked
    # against an independent per-stance analysis, not against the map's own array layout
    doc = run_json(capsys, "map", "--k", "40", "--reach-range", "0.12:0.21:4", "--depth-range", "0.1:0.18:3",
                   "--threads", "1")
    assert len(doc["rows"]) == 12
    machine = hexapod.msu_hexapod()
    for k, r, d, inside, delta, *_ in doc["rows"]:
        built = hexapod.build_model(machine, r, d)
        assert inside
        assert delta == pytest.approx(hexapod.stability_degree(built["model"], 40.0), rel=1e-9)
    assert sorted({(row[1], row[2]) for row in doc["rows"]}) == sorted(
        (float(r), float(d)) for r in np.linspace(0.12, 0.21, 4) for d in np.linspace(0.1, 0.18, 3))


def test_freq_equals_frequency_response(capsys):
    doc = run_json(capsys, "freq", "--k", "80,320", "--f", "log:1:100:5", "--input", "2:x", "--output", "ry")
    model = msu_model()
    f = np.geomspace(1, 100, 5)
    for g, k in enumerate((80.0, 320.0)):
        H = hexapod.frequency_response(model, k, 2 * np.pi * f).response[4, 3 * 2 + 0]
        rows = doc["rows"][5 * g:5 * (g + 1)]
        assert [r[2] for r in rows] == pytest.approx(np.abs(H), rel=1e-12)


def test_simulate_equals_hexapod_simulate(capsys):
    doc = run_json(capsys, "simulate", "--k", "160", "--t-end", "0.2", "--samples", "5", "--step-force", "-100")
    tr = hexapod.simulate(msu_model(), 160.0, np.linspace(0, 0.2, 5),
                          forces=[hexapod.Forcing.step(0, [0.0, 0.0, -100.0])], rtol=1e-8)
    got = np.array([r[1:] for r in doc["rows"]])
    assert np.allclose(got, np.asarray(tr.q)[:, :6], rtol=0, atol=1e-15)


@pytest.mark.parametrize("argv", [
    ["roots", "--k", "160"], ["roots", "--k", "0:100:3"], ["locus", "--k", "0:50:6"],
    ["map", "--reach-range", "0.12:0.2:3", "--depth-range", "0.1:0.18:3"],
    ["freq", "--k", "160", "--f", "log:1:10:4"], ["simulate", "--t-end", "0.1", "--samples", "3"]])
def test_every_subcommand_plots_a_png(tmp_path, capsys, argv):
    out = tmp_path / "f.png"
    assert cli.main(["hexapod", *argv, "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == PNG


@pytest.mark.parametrize("argv, needle", [
    (["roots", "--k", "1:2:x"], "--k"),
    (["roots", "--k", "nan"], "--k"),
    (["locus", "--k", "5"], "--k"),
    (["locus", "--k", "5,1"], "--k"),
    (["roots", "--model", "no-such-file.toml"], "no-such-file.toml"),
    (["roots", "--reach", "0.5"], "--reach"),
    (["map", "--model", str(EXAMPLES / "matrix_example.toml")], "--model"),
    (["freq", "--input", "9:z"], "--input"),
    (["freq", "--output", "w"], "--output"),
    (["freq", "--f=-1,2"], "--f"),
    (["simulate", "--t-end", "-1"], "--t-end"),
    (["simulate", "--k", "1,2"], "--k"),
    (["roots", "--plot", "out.gif"], "--plot"),
    (["roots", "--model", "beletsky"], "--model"),
    (["map", "--threads=-2"], "--threads"),
])
def test_bad_options_exit_2_naming_the_option(capsys, argv, needle):
    assert cli.main(["hexapod", *argv]) == 2
    err = capsys.readouterr().err
    assert "bad input" in err and needle in err


def _edited(tmp_path, name, old, new):
    text = (EXAMPLES / name).read_text()
    assert old in text
    p = tmp_path / "bad.toml"
    p.write_text(text.replace(old, new, 1))
    return p


@pytest.mark.parametrize("name, old, new, key", [
    ("msu_hexapod.toml", "reach = 0.162", "", "stance.reach"),                  # missing key
    ("msu_hexapod.toml", "reach = 0.162", 'reach = "far"', "stance.reach"),      # wrong type
    ("msu_hexapod.toml", "reach = 0.162", "reach = 0.6", "stance"),              # unreachable stance
    ("matrix_example.toml", "A = [10.0, 10.0, 10.0, 0.5, 0.8, 1.0]",
     "A = [10.0, 10.0, 10.0, 0.5, -0.8, 1.0]", "body.A"),                         # not SPD
    ("matrix_example.toml", 'kind = "matrix"', 'kind = "matrix"\nwheels = 4', "wheels"),   # unknown key
])
def test_bad_model_files_exit_2_naming_the_key(tmp_path, capsys, name, old, new, key):
    p = _edited(tmp_path, name, old, new)
    assert cli.main(["hexapod", "roots", "--model", str(p)]) == 2
    err = capsys.readouterr().err
    assert "bad input" in err and key in err and "bad.toml" in err

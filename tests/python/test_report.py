"""`walker reproduce --out DIR`: the reproduction report's verdicts (against the papers' printed
values and closed forms), its files, the stale-file rule, and report.html in headless Chromium
(every image decodes, no console message)."""
from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from walker import biped, cli, hexapod
from walker.cli import reproduce as R
from walker.cli import verdicts as V
from walker.cli.report import MANIFEST


# One `walker reproduce` run serves the module (it is the slowest thing the suite does): into a
# directory holding what an earlier run leaves — its manifest, a stale figure this run does not
# draw, stale copies of files it does write — and a file of the user's.
PREVIOUS = ["report.md", "report.html", "map_six_legs_k999.png", "fig2_momentum_parabola.png"]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    import contextlib
    import io

    out = tmp_path_factory.mktemp("report")
    for name in PREVIOUS:
        (out / name).write_bytes(b"stale")
    (out / MANIFEST).write_text(json.dumps({"walker": "0", "files": PREVIOUS}))
    (out / "mine.txt").write_text("the user's file")
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        code = cli.main(["reproduce", "--out", str(out), "--grid", "10", "--stance-grid", "3"])
    assert code == 0
    return out, buf.getvalue()


@pytest.fixture(scope="module")
def report(run):
    return run[0]


def test_reproduce_prints_the_summary_table_with_verdicts(run):
    text = run[1]
    assert "Values printed in the papers" in text
    assert re.search(r"hexapod\s+DOES NOT REPRODUCE\s+leg-contact stiffness", text)   # gamma = 1.5e8
    assert re.search(r"hexapod\s+ROUNDED\s+fast frequency at k = 160", text)
    assert re.search(r"biped\s+DOES NOT REPRODUCE\s+the coefficient of ψ2", text)     # 1748
    m = re.search(r"(\d+) printed values: (\d+) reproduce, (\d+) rounded, (\d+) do not reproduce", text)
    assert m and int(m.group(1)) == sum(map(int, m.groups()[1:])) >= 25


@pytest.fixture(scope="module")
def verdicts():
    leg = hexapod.IsotropicLeg(m=cli.DEFAULT_LEG_MASS, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
    out = {v.key: v for v in V.biped_verdicts() + V.hexapod_verdicts(leg, 10.0, V.stance_scan(3))}
    return out


def test_verdicts_printed_values_biped_against_closed_forms(verdicts):
    assert verdicts["parabola_ends"].verdict == V.REPRODUCES
    assert verdicts["parabola_min"].verdict == V.REPRODUCES
    assert verdicts["parabola_zeros"].verdict == V.REPRODUCES
    assert verdicts["max_psi1"].verdict == V.REPRODUCES
    assert verdicts["psi0"].verdict == V.REPRODUCES
    # 1/(9 sqrt 3) = 0.064150... is printed 0.0641: truncated, said so
    v = verdicts["max_theta1"]
    assert v.verdict == V.ROUNDED and "truncated" in v.why and f"{1 / (9 * math.sqrt(3)):.6f}" in v.computed
    # the 1748 misprint: quadrature of psi2's integral gives 1728 = 12^3
    v = verdicts["psi2_coefficient"]
    assert v.verdict == V.DOES_NOT and "C = 1728" in v.computed
    # the printed -0.136 is the exact solution's spin, not the formula's -2/15
    v = verdicts["delta_phi"]
    assert v.verdict == V.ROUNDED and "-0.135505" in v.computed and "-0.133333" in v.computed


def test_verdicts_printed_values_hexapod_section4_and_experiment(verdicts):
    assert verdicts["gamma"].verdict == V.DOES_NOT and "1.5·10⁵" in verdicts["gamma"].why
    assert verdicts["fast_hz"].verdict == V.ROUNDED and "14.2353" in verdicts["fast_hz"].computed
    assert verdicts["slow_hz"].verdict == V.ROUNDED and "1.2089" in verdicts["slow_hz"].computed
    assert verdicts["xi"].verdict == V.ROUNDED
    assert verdicts["fast_slow_ratio"].verdict == V.REPRODUCES
    assert verdicts["isotropic_all_k"].verdict == V.REPRODUCES
    assert verdicts["experiment_hf"].verdict == V.REPRODUCES
    assert verdicts["six_slow_freqs"].verdict == V.REPRODUCES
    assert verdicts["section2_slow"].verdict == V.REPRODUCES
    # tau = 0.6 s: no self-excitation at any k >= 0; the verdict says why
    v = verdicts["experiment_self_excitation"]
    assert v.verdict == V.DOES_NOT and "τ = 0.6 s: stable for all k" in v.computed


def test_hf_amplitudes_equal_frequency_response_peaks_independent_grid():
    leg = hexapod.IsotropicLeg(m=cli.DEFAULT_LEG_MASS, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
    a = V.hf_amplitudes(leg, 10.0)
    assert a[0] > a[1] > a[2] > 0
    import numpy as np

    feet = cli.section4_feet()
    L = hexapod.IsotropicModel(np.eye(6), feet, leg).Lsum
    model = hexapod.IsotropicModel(10.0 * L, feet, leg).to_small_motion_model()
    w = 2 * math.pi * np.geomspace(5.0, 100.0, 4000)   # a 10x finer grid: peaks agree to 1e-3
    fine = [float(np.max(np.abs(hexapod.frequency_response(model, k, w).response[2, 2]))) for k in (80.0, 160.0, 320.0)]
    assert np.allclose(a, fine, rtol=1e-3)


def test_report_files_tables_and_self_contained_html(report):
    md = (report / "report.md").read_text(encoding="utf-8")
    assert md.startswith("# walker")
    assert "| paper | quantity | printed | walker computes | equation | verdict | why |" in md
    figures = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)
    for name in ("fig2_momentum_parabola.png", "fig4_theta_psi.png", "fig5_spin.png", "fig6_periodic_vs_n0.png",
                 "fig7_periodic_vs_n1.png", "hexapod_frequency_responses.png", "root_locus_six_legs.png",
                 "map_six_legs_k40.png", "stance_boundary_six_legs.png"):
        assert name in figures
    for name in figures:
        assert (report / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    page = (report / "report.html").read_text(encoding="utf-8")
    srcs = re.findall(r'<img[^>]*src="([^"]*)"', page)
    assert len(srcs) == len(figures) and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert "<table>" in page and "does not reproduce" in page
    manifest = json.loads((report / MANIFEST).read_text(encoding="utf-8"))
    assert set(manifest["files"]) == {"report.md", "report.html", *figures}


def test_second_run_removes_stale_files_and_keeps_foreign_ones(report):
    # the previous run's manifest listed a figure this run does not draw: removed, not reused;
    # the files this run writes are written afresh; a file of the user's is kept
    assert not (report / "map_six_legs_k999.png").exists()
    for name in ("report.md", "report.html", "fig2_momentum_parabola.png"):
        assert (report / name).read_bytes() != b"stale"
    assert (report / "mine.txt").read_text() == "the user's file"
    files = json.loads((report / MANIFEST).read_text())["files"]
    assert "map_six_legs_k999.png" not in files and "mine.txt" not in files
    assert all((report / f).exists() for f in files)


def test_reproduce_bad_options_exit_2_naming_the_option(tmp_path, capsys):
    assert cli.main(["reproduce", "--grid", "1"]) == 2
    assert "--grid" in capsys.readouterr().err
    f = tmp_path / "file"
    f.write_text("x")
    assert cli.main(["reproduce", "--out", str(f)]) == 2
    assert "--out" in capsys.readouterr().err
    d = tmp_path / "d"
    d.mkdir()
    (d / MANIFEST).write_text("not json")
    assert cli.main(["reproduce", "--out", str(d), "--no-section5", "--stance-grid", "0"]) == 2
    assert "manifest" in capsys.readouterr().err


PROBE = """<script>
window.addEventListener('load', () => {
  // every image: loaded, drawn onto a canvas (a full decode) and not blank
  const out = [...document.images].map(i => {
    if (!i.complete || i.naturalWidth === 0) return 'not loaded';
    const c = document.createElement('canvas'); c.width = i.naturalWidth; c.height = i.naturalHeight;
    const g = c.getContext('2d');
    try { g.drawImage(i, 0, 0); } catch (e) { return 'error: ' + e; }
    const px = g.getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let k = 0; k < px.length; k += 4 * 97) if (px[k] < 250 || px[k + 1] < 250 || px[k + 2] < 250) ink++;
    return [i.naturalWidth, i.naturalHeight, ink];
  });
  const p = document.createElement('pre'); p.id = 'walker-probe'; p.textContent = JSON.stringify(out);
  document.body.appendChild(p);
});
</script></body>"""


def _chromium():
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        if os.environ.get("CI"):
            pytest.fail("chromium is not installed (scripts/setup.sh installs Debian's chromium)")
        pytest.skip("chromium is not installed (scripts/setup.sh installs it)")
    return exe


def _headless(exe: str, page: Path):
    r = subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", "--v=0",
                        "--virtual-time-budget=10000", "--dump-dom", page.as_uri()],
                       capture_output=True, text=True, timeout=120)
    return r


def test_report_html_in_headless_chromium_images_decode_and_no_console_messages(report, tmp_path):
    exe = _chromium()
    r = _headless(exe, report / "report.html")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "<table>" in r.stdout
    console = [line for line in r.stderr.splitlines() if ":CONSOLE" in line]
    assert console == []
    probe = tmp_path / "probe.html"
    probe.write_text((report / "report.html").read_text(encoding="utf-8").replace("</body>", PROBE), encoding="utf-8")
    r = _headless(exe, probe)
    m = re.search(r'<pre id="walker-probe">(.*?)</pre>', r.stdout, flags=re.S)
    assert m, r.stderr[-2000:]
    sizes = json.loads(m.group(1))
    n_img = len(re.findall(r"<img ", (report / "report.html").read_text(encoding="utf-8")))
    assert len(sizes) == n_img > 5
    assert all(isinstance(s, list) and s[0] > 100 and s[1] > 100 and s[2] > 10 for s in sizes), sizes


def test_readme_reproduction_table_matches_the_computed_verdicts(verdicts):
    from walker.cli import section5

    text = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    part = text.split("## What reproduces from the papers", 1)[1].split("\n## ", 1)[0]
    rows = [r for r in part.splitlines() if r.startswith("| biped |") or r.startswith("| hexapod |")]
    claims, _ = section5.claims(8)
    leg = hexapod.IsotropicLeg(m=cli.DEFAULT_LEG_MASS, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
    by_quantity = {v.quantity: v for v in verdicts.values()}
    by_quantity.update({v.quantity: v for v in V.hexapod_verdicts(leg, 10.0, None, claims) if v.key.startswith("section5")})
    assert len(rows) == len(by_quantity)
    for r in rows:
        cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", r)[1:-1]]
        v = by_quantity[cells[1]]
        assert (cells[0], cells[4]) == (v.paper, v.verdict), r


def test_reproduce_writes_the_biped_table_with_the_library_numbers(report) -> None:
    gait = biped.find_periodic_gait(1.0, 1.0, 2.0)
    out = (report / "report.md").read_text(encoding="utf-8")
    start = out.index("## Biped")
    assert out.index("## Hexapod") < start  # after the hexapod tables
    table = out[start:]
    rows = R.biped_rows()
    for row in rows:
        assert f"| {R._cell(row.quantity)} | {R._cell(row.printed)} |" in table
        assert f"| {R._num(row.exact)} | {R._cell(row.verdict)} |" in table
    by = {r.key: r for r in rows}
    t = R.biped_grid()
    exact = gait.sample(t)
    assert by["psi1"].first == pytest.approx(0.5, rel=1e-15)
    assert by["psi1"].exact == pytest.approx(np.max(np.abs(exact.psi)), rel=1e-12)
    assert by["theta1"].first == pytest.approx(1 / (9 * math.sqrt(3.0)), rel=1e-6)
    assert by["theta1"].second == pytest.approx(
        np.max(np.abs(biped.theta_second(t, 1.0, 1.0))), rel=1e-12)
    assert by["psi2"].second == pytest.approx(1 / 1728, rel=1e-9)
    assert by["psi2"].exact == pytest.approx(
        np.max(np.abs(exact.psi - biped.psi_first(t, 1.0))), rel=1e-12)
    assert by["theta2"].second == pytest.approx(
        np.max(np.abs(biped.theta_second_correction(t, 1.0, 1.0))), rel=1e-12)
    assert by["delta_phi"].first == pytest.approx(-2 / 15, rel=1e-15)
    assert by["delta_phi"].exact == pytest.approx(gait.delta_phi, rel=1e-12)
    assert by["ly0"].first == pytest.approx(biped.ly0_first(1.0), rel=1e-15)
    assert by["ly0"].exact == pytest.approx(gait.ly0, rel=1e-12)
    # the printed numbers are the library's, and the verdicts are there
    assert f"| {R._num(gait.delta_phi)} |" in table
    assert f"| {R._num(gait.ly0)} |" in table
    assert "reproduces (rounded to -0.136)" in table
    assert "does not reproduce (-0.133 vs -0.136)" in table

"""`make bench`'s script end to end in its quick configuration (figures meaningless; a smoke test
that the benchmark still runs: its in-process part, the fmpy part on every preset, the pole-count
sweep and the scipy reference). The benchmark itself is never a pass/fail test of speed."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BENCH_EXE = os.path.join(ROOT, "target", "release", "examples", "bench")
PRESETS = {"prototype", "prototype_tilting_pad", "paper_b", "paper_a_rig", "krangfors_g2", "krangfors_g2_shapes"}


def test_bench_quick_writes_every_section(fmu_dir, tmp_path):
    if not os.path.exists(BENCH_EXE):
        pytest.fail(f"{BENCH_EXE} missing: `make test-python` builds it (cargo build --release --example bench)")
    out = tmp_path / "bench"
    p = subprocess.run([sys.executable, os.path.join(ROOT, "python", "benchmarks", "bench.py"), "--quick",
                        "--runs", "1", "--out", str(out), "--fmu-dir", fmu_dir, "--bench-exe", BENCH_EXE],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    res = json.loads((out / "report.json").read_text())
    md = (out / "report.md").read_text()
    assert set(res["product"]["presets"]) == PRESETS
    assert set(res["fmpy"]["presets"]) == PRESETS
    for name in ("prototype", "prototype_tilting_pad"):
        assert "reduced" in res["fmpy"]["presets"][name], name
    for name, e in res["product"]["presets"].items():
        for variant in ("full",) + (("reduced",) if "reduced" in e else ()):
            for h in ("1ms", "10ms"):
                assert e[variant][h]["per_substep_s"]["min"] > 0, (name, variant, h)
    rows = res["product"]["poles"]["rows"]
    assert [r["poles"] for r in rows] == [14, 26]
    assert all("per_substep_s" in r and r["dofs"] == 3 + 3 * r["poles"] for r in rows), rows
    assert res["product"]["poles"]["pole_count_max"] >= 416
    assert res["reference"]["states"] > 0 and res["reference"]["sweep"], res["reference"]
    for section in ("Real-time factor through fmpy", "The model alone, in-process", "Initialisation",
                    "cost per sub-step against the pole count", "scipy BDF"):
        assert section in md, section

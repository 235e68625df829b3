"""The frequency-regulation system run by two independent FMI masters (fmpy's SSP loop and
libcosim) reproduces the Rust fixed-step co-simulation of the same models, and lies within the
coupling error against the monolithic reference."""
import json
import os
import subprocess

import numpy as np

from hydrogenerator import locate
from hydrogenerator.studies import frequency_regulation as fr
from hydrogenerator.studies.frequency_regulation import runners, system

ROOT = str(locate.repo_root())


def test_masters_reproduce_the_study(tmp_path, fmu_dir):
    stop, h = 8.0, 5e-3
    out = str(tmp_path)
    subprocess.run(["cargo", "run", "--release", "--quiet", "--example", "frequency_regulation", "--", out, str(stop)],
                   cwd=ROOT, check=True)
    ref = fr.read_csv(os.path.join(out, "reference.csv"))
    jac = fr.read_csv(os.path.join(out, "jacobi_5ms.csv"))
    params = json.load(open(os.path.join(out, "start_values.json")))
    # the Rust fixed-step loop holds its inputs (plain zero-order hold): the FMUs too, here
    # (their default extrapolates the inputs over the step, which the study measures apart)
    for comp in system.FMUS:
        params.setdefault(comp, {})["solver.extrapolate_inputs"] = False
    ssd_dir, ssp = system.build(os.path.join(out, "FrequencyRegulation"), fmu_dir, params, stop)
    fm = runners.run_fmpy(ssp, params, stop, h)
    lc = runners.run_libcosim(ssd_dir, system.OBSERVED, stop, h)
    # the load step at 5 s makes the frequency dip
    assert fm["grid.f"].min() < 49.9
    for run in (fm, lc):
        for name in fr.SIGNALS:
            same = fr.error(run, jac, name)
            assert same < 1e-6, (name, same)
            coupling = fr.error(jac, ref, name)
            assert fr.error(run, ref, name) <= coupling * (1 + 1e-3) + 1e-9, name
    # and without the initial connector values fmpy's first step feeds zeros (0 Hz, closed
    # gate) to every FMU: the run is wrecked or refused
    try:
        bad = runners.run_fmpy(ssp, params, 0.5, h, initial_values=False)
        wrecked = not np.all(np.isfinite(bad["grid.f"])) or np.abs(bad["grid.f"] - 50).max() > 0.1
    except Exception:
        wrecked = True
    assert wrecked

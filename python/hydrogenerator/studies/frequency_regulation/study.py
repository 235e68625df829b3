"""Frequency-regulation study: generator (flexible-rim prototype), turbine, governor and grid.

One command (`make study`) runs:
1. the Rust monolithic reference and the Rust fixed-step co-simulation of the same models
   (`cargo run --release --example frequency_regulation`), which also writes the FMU start
   values of the operating point;
2. the SSP system (hydrogenerator.studies.frequency_regulation.system) with fmpy.ssp.simulate_ssp and with libcosim at
   several communication steps;
3. the comparison against the reference, the checks, plots and a JSON of the figures for
   docs/studies/frequency-regulation.md.

usage: python -m hydrogenerator.studies.frequency_regulation [--out target/study] [--stop 60] [--steps 1,10,20,50]
(or python python/study/frequency_regulation.py, the same)
"""
import argparse
import json
import os
import subprocess

import numpy as np

from ... import locate
from . import runners, system

SIGNALS = ["grid.f", "generator.P_el", "generator.Q_el", "generator.V_t", "generator.speed", "generator.load_angle", "governor.gate", "turbine.T_hyd"]


def read_csv(path):
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return {n: data[:, i] for i, n in enumerate(names)}


def error(run, ref, name):
    """Largest deviation of `name` from the reference over the run, relative to the reference's
    largest excursion from its initial value (the size of the response)."""
    t = run["time"]
    r = np.interp(t, ref["time"], ref[name])
    scale = np.abs(ref[name] - ref[name][0]).max()
    return float(np.abs(run[name] - r).max() / scale)


def main(argv=None):
    root = str(locate.repo_root())
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(root, "target", "study"))
    ap.add_argument("--stop", type=float, default=60.0)
    ap.add_argument("--steps", default="1,10,20,50")
    ap.add_argument("--fmu-dir", default=str(locate.fmu_dir()))
    ap.add_argument("--no-rust", action="store_true", help="reuse the Rust CSVs in --out")
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    steps = [float(s) * 1e-3 for s in a.steps.split(",")]

    if not a.no_rust:
        subprocess.run(["cargo", "run", "--release", "--quiet", "--example", "frequency_regulation", "--",
                        a.out, str(a.stop)], cwd=root, check=True)
    ref = read_csv(os.path.join(a.out, "reference.csv"))
    with open(os.path.join(a.out, "start_values.json")) as f:
        params = json.load(f)
    ssd_dir, ssp = system.build(os.path.join(a.out, "FrequencyRegulation"), a.fmu_dir, params, a.stop)

    figures = {"steps_ms": [s * 1e3 for s in steps], "rust_jacobi": {}, "fmpy": {}, "libcosim": {}}
    runs = {}
    for h in steps:
        ms = f"{h * 1e3:g}"
        jac = read_csv(os.path.join(a.out, f"jacobi_{ms}ms.csv"))
        fm = runners.run_fmpy(ssp, params, a.stop, h)
        lc = runners.run_libcosim(ssd_dir, system.OBSERVED, a.stop, h)
        runs[ms] = {"rust_jacobi": jac, "fmpy": fm, "libcosim": lc}
        for master, run in runs[ms].items():
            figures[master][ms] = {n: error(run, ref, n) for n in SIGNALS}
        # the masters run the same algorithm as the Rust fixed-step loop: their difference
        for master, run in [("fmpy", fm), ("libcosim", lc)]:
            figures.setdefault(f"{master}_vs_rust_jacobi", {})[ms] = {n: error(run, jac, n) for n in SIGNALS}
    # each master against its own 1 ms run (what a user of a zero-order-hold master sees when
    # refining the step; no reference needed)
    if "1" in runs:
        for h in steps:
            ms = f"{h * 1e3:g}"
            for master in ("rust_jacobi", "fmpy", "libcosim"):
                figures.setdefault(f"{master}_vs_own_1ms", {})[ms] = {
                    n: error(runs[ms][master], runs["1"][master], n) for n in SIGNALS}
    for h in steps:
        ms = f"{h * 1e3:g}"
        print(f"h = {ms} ms: coupling error in f: Rust {figures['rust_jacobi'][ms]['grid.f']:.3e}, "
              f"fmpy {figures['fmpy'][ms]['grid.f']:.3e}, libcosim {figures['libcosim'][ms]['grid.f']:.3e}")

    # steady state and checks from the reference
    f0, f_end = ref["grid.f"][0], ref["grid.f"][-1]
    figures["reference"] = {
        "f_initial": f0, "f_min": float(ref["grid.f"].min()), "t_f_min": float(ref["time"][ref["grid.f"].argmin()]),
        "f_end": f_end, "load_angle_initial": float(ref["generator.load_angle"][0]),
        "load_angle_max": float(ref["generator.load_angle"].max()),
        "P_el_end": float(ref["generator.P_el"][-1]), "gate_end": float(ref["governor.gate"][-1]),
        "bearing_force_max": float(np.hypot(ref["generator.bearing.Fx"], ref["generator.bearing.Fy"]).max()),
        "airgap_min": float(ref["generator.airgap.min"].min()),
        "rim_expansion_range": [float(ref["generator.rim.expansion"].min()), float(ref["generator.rim.expansion"].max())],
    }
    with open(os.path.join(a.out, "figures.json"), "w") as f:
        json.dump(figures, f, indent=2)
    plot(a.out, ref, runs, steps)
    print(f"wrote {a.out}/figures.json and plots")


def plot(out, ref, runs, steps):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = ref["time"]
    fig, ax = plt.subplots(4, 2, figsize=(12, 13), sharex=True)
    ax[0, 0].plot(t, ref["grid.f"], label="reference")
    ms = f"{steps[-1] * 1e3:g}"
    for master, style in [("fmpy", "--"), ("libcosim", ":")]:
        r = runs[ms][master]
        ax[0, 0].plot(r["time"], r["grid.f"], style, label=f"{master}, {ms} ms")
    ax[0, 0].set_ylabel("grid frequency [Hz]")
    ax[0, 0].legend(fontsize="small")
    ax[0, 1].plot(t, ref["generator.P_el"] / 1e6, label="P_el (generator)")
    ax[0, 1].plot(t, ref["turbine.P_mech"] / 1e6, label="P_mech (turbine)")
    ax[0, 1].plot(t, ref["grid.P_load"] / 1e6, label="P_load (grid)")
    ax[0, 1].set_ylabel("power [MW]")
    ax[0, 1].legend(fontsize="small")
    ax[1, 0].plot(t, ref["governor.gate"])
    ax[1, 0].set_ylabel("gate opening [1]")
    ax[1, 1].plot(t, ref["generator.speed"] * 30 / np.pi)
    ax[1, 1].set_ylabel("generator speed [rpm]")
    ax[2, 0].plot(t, np.degrees(ref["generator.load_angle"]))
    ax[2, 0].set_ylabel("load angle [deg el.]")
    ax[2, 1].plot(t, np.hypot(ref["generator.bearing.Fx"], ref["generator.bearing.Fy"]) / 1e3, "C0")
    ax[2, 1].set_ylabel("|bearing force| [kN]", color="C0")
    ax2 = ax[2, 1].twinx()
    ax2.plot(t, ref["generator.rim.expansion"] * 1e3, "C1")
    ax2.plot(t, (ref["generator.airgap.min"][0] - ref["generator.airgap.min"]) * 1e3 + ref["generator.rim.expansion"][0] * 1e3, "C2")
    ax2.set_ylabel("rim expansion, gap closure [mm]")
    ax[2, 1].set_title("bearing force (blue), rim expansion (orange), air-gap closure (green)", fontsize="small")
    ax[3, 0].plot(t, ref["generator.Q_el"] / 1e6)
    ax[3, 0].set_ylabel("reactive power Q_el [Mvar]")
    ax[3, 1].plot(t, ref["generator.V_t"], "C0")
    ax[3, 1].set_ylabel("terminal voltage V_t [pu]", color="C0")
    ax3 = ax[3, 1].twinx()
    ax3.plot(t, ref["generator.E_fd"], "C1")
    ax3.set_ylabel("field voltage E_fd [pu]", color="C1")
    ax[3, 1].set_title("terminal voltage (blue), field voltage (orange; constant field)", fontsize="small")
    for a_ in ax[3]:
        a_.set_xlabel("time [s]")
    for a_ in ax.flat:
        a_.grid(True, alpha=0.3)
    fig.suptitle("10 % load step on an isolated grid: monolithic reference")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "frequency_regulation.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(6, 4.5))
    hs = np.array(steps) * 1e3
    for master, mk in [("rust_jacobi", "o-"), ("fmpy", "s--"), ("libcosim", "^:")]:
        e = [error(runs[f"{h:g}"][master], ref, "grid.f") for h in hs]
        ax.loglog(hs, e, mk, label=master)
    ax.set_xlabel("communication step [ms]")
    ax.set_ylabel("max |f − f_ref| / max |f_ref − f_0|")
    ax.set_title("coupling error against the monolithic reference")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "coupling_error.png"), dpi=110)


if __name__ == "__main__":
    main()

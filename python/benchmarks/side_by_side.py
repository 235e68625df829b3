"""Two builds of the HydroGenerator FMU measured side by side in one run (a benchmark, never a
test): real-time factor through fmpy (FMU extracted once, an FMU2Slave doStep + getReal loop)
for every preset at 1 and 10 ms communication steps, the trivial partner FMU's loop beside them
(fmpy's own cost), and the initialisation of the first instance in a process and of a second
one while the first is alive (the process-wide bearing-map cache). The runs of the two builds
alternate, so that the load of a shared machine falls on both alike.

    python python/benchmarks/side_by_side.py --before DIR --after DIR [--runs 5] [--out target/bench]

DIR holds HydroGenerator.fmu and PowerGrid.fmu (e.g. `target/fmu` of each build). Writes
side_by_side.md and side_by_side.json into --out.
"""
import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench import OUTPUTS, Fmu, cpu  # noqa: E402

PRESETS = ["prototype", "prototype_tilting_pad", "paper_a_rig", "krangfors_g2"]


def one_rtf(fmu, start, h, t_sim, outputs):
    return fmu.rtf(start, h, t_sim, 1, outputs)["min"]


def second_instance_init(fmu, start):
    """Seconds to initialise a second instance while a first one (initialised) is alive."""
    a = fmu.slave()
    fmu.start(a, start)
    b = fmu.slave()
    t = fmu.start(b, start)
    for s in (b, a):
        s.terminate()
        s.freeInstance()
    return t


def summary(x):
    return {"best": max(x), "median": statistics.median(x), "all": x}


def tsummary(x):
    return {"min": min(x), "median": statistics.median(x), "all": x}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--before", required=True)
    ap.add_argument("--after", required=True)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--t-sim", type=float, default=2.0)
    ap.add_argument("--presets", nargs="*", default=PRESETS)
    ap.add_argument("--out", default=os.path.join("target", "bench"))
    a = ap.parse_args(argv)
    tmp = tempfile.mkdtemp(prefix="hg-sbs-")
    try:
        builds = {}
        for label, d in (("before", a.before), ("after", a.after)):
            os.makedirs(os.path.join(tmp, label))
            builds[label] = {
                "gen": Fmu(os.path.join(d, "HydroGenerator.fmu"), os.path.join(tmp, label)),
                "grid": Fmu(os.path.join(d, "PowerGrid.fmu"), os.path.join(tmp, label)),
            }
        res = {"cpu": cpu(), "cores": os.cpu_count(), "runs": a.runs, "t_sim_s": a.t_sim,
               "date": time.strftime("%Y-%m-%d %H:%M"), "load_average_start": os.getloadavg(),
               "rtf": {}, "init_first_s": {}, "init_second_s": {}}
        grid = builds["after"]["grid"]
        grid_out = [v.name for v in grid.md.modelVariables if v.causality == "output"][:len(OUTPUTS)]
        res["rtf"]["trivial"] = {f"{int(h * 1e3)}ms": summary(
            [one_rtf(grid, {}, h, 5 * a.t_sim, grid_out) for _ in range(a.runs)]) for h in (1e-3, 1e-2)}
        for name in a.presets:
            start = {"machine": name}
            res["rtf"][name] = {}
            for h in (1e-3, 1e-2):
                runs = {"before": [], "after": []}
                for _ in range(a.runs):
                    for label in ("before", "after"):
                        runs[label].append(one_rtf(builds[label]["gen"], start, h, a.t_sim, OUTPUTS))
                res["rtf"][name][f"{int(h * 1e3)}ms"] = {k: summary(v) for k, v in runs.items()}
            first = {"before": [], "after": []}
            second = {"before": [], "after": []}
            for _ in range(a.runs):
                for label in ("before", "after"):
                    g = builds[label]["gen"]
                    first[label].append(g.init_time(start, 1)["min"])
                    second[label].append(second_instance_init(g, start))
            res["init_first_s"][name] = {k: tsummary(v) for k, v in first.items()}
            res["init_second_s"][name] = {k: tsummary(v) for k, v in second.items()}
            print(f"side_by_side: {name} done", file=sys.stderr)
        res["load_average_end"] = os.getloadavg()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    L = [f"# HydroGenerator FMU before / after, side by side in one run\n",
         f"Machine: {res['cpu']}, {res['cores']} cores (shared with other jobs; load average "
         f"{res['load_average_start'][0]:.1f} at the start, {res['load_average_end'][0]:.1f} at the end); "
         f"{a.runs} alternating runs per figure, {a.t_sim:g} s simulated; {res['date']}.\n",
         "## Real-time factor through fmpy (doStep + getReal of 8 outputs), internal step 1 ms: best / median\n",
         "| machine | 1 ms before | 1 ms after | ratio (best) | 10 ms before | 10 ms after | ratio (best) |",
         "| --- | --- | --- | --- | --- | --- | --- |"]
    tr = res["rtf"]["trivial"]
    L.append(f"| trivial FMU (PowerGrid): fmpy's own cost | {tr['1ms']['best']:.0f} / {tr['1ms']['median']:.0f} | | "
             f"| {tr['10ms']['best']:.0f} / {tr['10ms']['median']:.0f} | | |")
    for name in a.presets:
        row = f"| {name} |"
        for c in ("1ms", "10ms"):
            b, f = res["rtf"][name][c]["before"], res["rtf"][name][c]["after"]
            row += (f" {b['best']:.1f} / {b['median']:.1f} | {f['best']:.1f} / {f['median']:.1f} | "
                    f"{f['best'] / b['best']:.2f}× |")
        L.append(row)
    L += ["", "## Initialisation through fmpy (instantiate … exitInitializationMode) [ms]: min / median\n",
          "| machine | first in process, before | first, after | second instance, before | second, after |",
          "| --- | --- | --- | --- | --- |"]
    for name in a.presets:
        fi, se = res["init_first_s"][name], res["init_second_s"][name]
        cells = [f"{d['min'] * 1e3:.1f} / {d['median'] * 1e3:.1f}"
                 for d in (fi["before"], fi["after"], se["before"], se["after"])]
        L.append(f"| {name} | " + " | ".join(cells) + " |")
    md = "\n".join(L) + "\n"
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "side_by_side.json"), "w") as f:
        json.dump(res, f, indent=1)
    with open(os.path.join(a.out, "side_by_side.md"), "w") as f:
        f.write(md)
    print(md)


if __name__ == "__main__":
    main()

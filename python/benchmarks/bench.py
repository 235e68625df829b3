"""`make bench`: the product's speed, measured side by side in one run (a benchmark, not a test).

Writes ``target/bench/report.md`` and ``target/bench/report.json``:

1. Real-time factor through fmpy (FMU extracted once, an ``FMU2Slave`` doStep + getReal loop) for
   every preset at 1 and 10 ms communication steps, full and (flexible rim) reduced, beside the
   same loop on a trivial partner FMU (PowerGrid: a first-order swing equation), which is fmpy's
   own cost per step and so the ceiling of any FMU through this master.
2. The model alone, in-process (``examples/bench.rs``): cost per internal step and real-time
   factor; cost per sub-step of the flexible rim against the pole count, with its linear fit;
   initialisation of every preset (in-process, and through fmpy from instantiate to the end of
   initialisation, each the first in its process).
3. The approach of the papers as reference: scipy's ``solve_ivp`` BDF with the constant dense
   Jacobian (stand-in for MATLAB's ode15s) on the linear equations of the default machine
   (``hydrogenerator matrices --json``), started at rest with a 100 kg unbalance at 4 m, 2 s,
   at the accuracy of the product's run: the loosest BDF tolerance whose error (against the exact
   solution of its equations, by the matrix exponential) is no larger than the product's
   integration error (its run against the same run at 1/32 of the step). Ratio of the times.

Every figure is the min and median of ``--runs`` runs (default 5). ``--baseline FILE`` adds the
figures of an earlier report (a ``report.json``) as a "before" column. ``--quick`` runs a tiny
configuration (smoke test of the script, figures meaningless).

Usage: python python/benchmarks/bench.py [--runs 5] [--quick] [--baseline before.json] [--out target/bench]
"""
import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUTPUTS = ["shaft.x", "shaft.y", "speed", "airgap.min", "bearing.Fx", "bearing.Fy", "T_el", "P_el"]


def stats(x):
    x = sorted(x)
    return {"min": x[0], "median": statistics.median(x), "runs": len(x), "all": x}


def cpu():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


# ------------------------------------------------------------------------------------------ fmpy
class Fmu:
    """An FMU extracted once; instances through fmpy's FMU2Slave."""

    def __init__(self, path, tmp):
        from fmpy import extract, read_model_description
        self.md = read_model_description(path)
        self.dir = extract(path, unzipdir=os.path.join(tmp, os.path.basename(path)))
        self.vars = {v.name: v for v in self.md.modelVariables}

    def slave(self):
        from fmpy.fmi2 import FMU2Slave
        return FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                         modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="bench")

    def start(self, s, start):
        """instantiate, set the start values, initialise; returns the seconds it took."""
        t0 = time.perf_counter()
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        for name, value in start.items():
            v = self.vars[name]
            if v.type == "String":
                s.setString([v.valueReference], [value])
            elif v.type in ("Integer", "Enumeration"):
                s.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                s.setBoolean([v.valueReference], [bool(value)])
            else:
                s.setReal([v.valueReference], [float(value)])
        s.enterInitializationMode()
        s.exitInitializationMode()
        return time.perf_counter() - t0

    def rtf(self, start, h, t_sim, runs, outputs):
        """Real-time factor of the doStep + getReal loop (min, median of `runs`). Each run is a
        new FMU2Slave (fmpy's freeInstance also unloads the library)."""
        vrs = [self.vars[n].valueReference for n in outputs if n in self.vars]
        r = []
        for _ in range(runs):
            s = self.slave()
            self.start(s, start)
            n = int(round(t_sim / h))
            t = 0.0
            t0 = time.perf_counter()
            for _ in range(n):
                s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                s.getReal(vrs)
                t += h
            r.append(t_sim / (time.perf_counter() - t0))
            s.terminate()
            s.freeInstance()
        return stats(r)

    def init_time(self, start, runs):
        """instantiate … exitInitializationMode, the library freshly loaded each time (so the
        process-wide caches start empty, as for the first instance of a process)."""
        r = []
        for _ in range(runs):
            s = self.slave()
            r.append(self.start(s, start))
            s.terminate()
            s.freeInstance()
        return stats(r)


def fmpy_part(a, presets, tmp):
    gen = Fmu(os.path.join(a.fmu_dir, "HydroGenerator.fmu"), tmp)
    grid = Fmu(os.path.join(a.fmu_dir, "PowerGrid.fmu"), tmp)
    t_sim = 0.05 if a.quick else 2.0
    out = {"sim_time_s": t_sim, "outputs_read": OUTPUTS, "presets": {}}
    grid_outputs = [v.name for v in grid.md.modelVariables if v.causality == "output"][:len(OUTPUTS)]
    out["trivial"] = {"fmu": "PowerGrid", "outputs_read": grid_outputs,
                      **{f"{int(round(h * 1e3))}ms": grid.rtf({}, h, t_sim * 5, a.runs, grid_outputs)
                         for h in (1e-3, 1e-2)}}
    for name in presets:
        e = {"init_s": gen.init_time({"machine": name}, a.runs)}
        variants = [("full", {})]
        if "rim.reduction" in gen.vars and name.startswith("prototype"):
            variants.append(("reduced", {"rim.reduction": 1}))
        for label, extra in variants:
            e[label] = {f"{int(round(h * 1e3))}ms": gen.rtf({"machine": name, **extra}, h, t_sim, a.runs, OUTPUTS)
                        for h in (1e-3, 1e-2)}
        out["presets"][name] = e
        print(f"bench: fmpy {name} done", file=sys.stderr)
    return out


# ------------------------------------------------------------------------- scipy BDF reference
def reference_part(a, product):
    from scipy.integrate import solve_ivp
    from scipy.linalg import expm, lu_factor, lu_solve
    ref = product["reference"]
    sets = []
    for kv in ref["set"]:
        if kv.startswith("unbalance."):
            sets += ["--set", kv]

    def matrices(extra):
        txt = subprocess.run([a.cli, "matrices", "--json", "--machine", ref["machine"], *extra],
                             check=True, capture_output=True, text=True).stdout
        return json.loads(txt)

    m = matrices(sets)
    M, C, K, f = (np.array(m[k]) for k in ("M", "C", "K", "f"))
    f0 = np.array(matrices([])["f"])
    n = len(f)
    Minv_K = np.linalg.solve(M, K)
    Minv_C = np.linalg.solve(M, C)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv_K, -Minv_C]])
    b = np.concatenate([np.zeros(n), np.linalg.solve(M, f)])
    b0 = np.concatenate([np.zeros(n), np.linalg.solve(M, f0)])
    dt, t_end = ref["comm_step_s"], ref["t_end_s"]
    ts = np.linspace(0.0, t_end, int(round(t_end / dt)) + 1)
    # exact solution of x' = A x + b from the steady state x0 without the unbalance (A x0 + b0 = 0):
    # x = x_s + E^k (x0 - x_s), E = exp(A dt)
    lu = lu_factor(A)
    xs = -lu_solve(lu, b)
    x0 = -lu_solve(lu, b0)
    E = expm(A * dt)
    X = np.empty((len(ts), 2 * n))
    d = x0 - xs
    for k in range(len(ts)):
        X[k] = xs + d
        d = E @ d
    nr = (n - 3) // 3
    radial = [3 + 3 * j for j in range(nr)]

    def errors(Y):
        # the change from the initial state, hub and radial displacements, each against its largest change
        Yd, Xd = Y - Y[0], X - X[0]
        dh = np.hypot(Yd[:, 0] - Xd[:, 0], Yd[:, 1] - Xd[:, 1]).max() / np.hypot(Xd[:, 0], Xd[:, 1]).max()
        du = np.abs(Yd[:, radial] - Xd[:, radial]).max() / np.abs(Xd[:, radial]).max()
        return dh, du

    dx = np.abs(xs - x0)[:n]
    scale = dx + 1e-3 * dx.max()
    # velocity scale: displacement scale times the largest structural frequency of interest
    scale = np.concatenate([scale, scale * 2 * np.pi * 100.0])

    def bdf(rtol):
        t0 = time.perf_counter()
        s = solve_ivp(lambda t, x: A @ x + b, (0.0, t_end), x0, method="BDF", jac=A,
                      t_eval=ts, rtol=rtol, atol=rtol * scale)
        el = time.perf_counter() - t0
        if not s.success:
            raise RuntimeError(s.message)
        return el, s.y.T, s.nfev, s.njev, s.nlu

    sweep = []
    # from loose to tight, until every product variant's hub error is reached
    need = min(run["error_hub"] for run in ref["runs"].values())
    for rtol in ([1e-3, 1e-5] if a.quick else [1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7]):
        el, Y, nfev, njev, nlu = bdf(rtol)
        dh, du = errors(Y)
        sweep.append({"rtol": rtol, "time_s": el, "error_hub": dh, "error_radial": du, "nfev": nfev, "nlu": nlu})
        print(f"bench: BDF rtol {rtol:g}: {el:.2f} s, errors {dh:.2e} (hub) {du:.2e} (radial)", file=sys.stderr)
        if dh <= need:
            break
    out = {"machine": ref["machine"], "states": 2 * n, "sweep": sweep, "ratios": {}}
    for label, run in ref["runs"].items():
        # equal accuracy on the hub orbit, the quantity of an unbalance run
        ok = [s for s in sweep if s["error_hub"] <= run["error_hub"]]
        if not ok:
            out["ratios"][label] = {"note": "no BDF tolerance of the sweep reached the product's accuracy"}
            continue
        pick = max(ok, key=lambda s: s["rtol"])
        times = [pick["time_s"]] + [bdf(pick["rtol"])[0] for _ in range(max(0, a.runs - 1))]
        st = stats(times)
        out["ratios"][label] = {"rtol": pick["rtol"], "bdf_time_s": st, "product_time_s": run["time_s"],
                                "error_hub": [run["error_hub"], pick["error_hub"]],
                                "error_radial": [run["error_radial"], pick["error_radial"]],
                                "ratio_min": st["min"] / run["time_s"]["min"],
                                "ratio_median": st["median"] / run["time_s"]["median"]}
    return out


# ---------------------------------------------------------------------------------------- report
def linear_fit(rows):
    rows = [r for r in rows if "per_substep_s" in r]
    if len(rows) < 2:
        return None
    n = np.array([r["poles"] for r in rows], float)
    y = np.array([r["per_substep_s"]["min"] for r in rows])
    A = np.vstack([np.ones_like(n), n]).T
    (c0, c1), *_ = np.linalg.lstsq(A, y, rcond=None)
    fit = c0 + c1 * n
    r2 = 1 - ((y - fit) ** 2).sum() / ((y - y.mean()) ** 2).sum()
    return {"intercept_s": c0, "per_pole_s": c1, "r2": r2, "max_rel_residual": float(np.abs(y / fit - 1).max())}


def fmt_rtf(x):
    return f"{x:,.0f}" if x >= 100 else f"{x:.1f}"


def pair(d, key="min"):
    return d[key], d["median"]


def rtf_pair(d):
    """(best, median) real-time factor of a figure holding every run's factor."""
    return max(d["all"]), statistics.median(d["all"])


def report(res, base):
    L = []
    w = L.append
    w("# HydroGenerator benchmark\n")
    w(f"Machine: {res['cpu']}, {res['cores']} cores; {res['platform']}; runs per figure: {res['runs']} "
      f"(min / median).{' QUICK run: figures meaningless.' if res['quick'] else ''}\n")
    if base:
        w(f"Before: {base.get('label', 'baseline')} ({base['cpu']}, {base['date']}); after: "
          f"{res.get('label', 'this tree')} ({res['date']}).\n")
    fm = res["fmpy"]
    w("## Real-time factor through fmpy (doStep + getReal of 8 outputs), internal step 1 ms; best / median\n")
    hdr = "| machine | variant | 1 ms comm. steps | 10 ms comm. steps |"
    if base:
        hdr += " before 1 ms | before 10 ms |"
    w(hdr)
    w("|" + " --- |" * (hdr.count("|") - 1))

    def rtf_cell(d):
        a, b = rtf_pair(d)
        return f"{fmt_rtf(a)} / {fmt_rtf(b)}"

    tr = fm["trivial"]
    line = f"| trivial FMU (PowerGrid): fmpy's own cost | — | {rtf_cell(tr['1ms'])} | {rtf_cell(tr['10ms'])} |"
    if base:
        bt = base["fmpy"]["trivial"]
        line += f" {rtf_cell(bt['1ms'])} | {rtf_cell(bt['10ms'])} |"
    w(line)
    for name, e in fm["presets"].items():
        for variant in ("full", "reduced"):
            if variant not in e:
                continue
            line = f"| {name} | {variant} | {rtf_cell(e[variant]['1ms'])} | {rtf_cell(e[variant]['10ms'])} |"
            if base:
                be = base["fmpy"]["presets"].get(name, {}).get(variant)
                line += (f" {rtf_cell(be['1ms'])} | {rtf_cell(be['10ms'])} |" if be else " — | — |")
            w(line)
    w("")
    pr = res["product"]["presets"]
    w("## The model alone, in-process: cost per internal step [µs] (min / median) and real-time factor (best / median)\n")
    hdr = "| machine | variant | comm. step | sub-steps per comm. step | per internal step [µs] | real-time factor |"
    if base:
        hdr += " before per step [µs] | before RTF | speed-up (min) |"
    w(hdr)
    w("|" + " --- |" * (hdr.count("|") - 1))
    for name, e in pr.items():
        for variant in ("full", "reduced"):
            if variant not in e:
                continue
            for comm in ("1ms", "10ms"):
                d = e[variant][comm]
                ps, rt = d["per_substep_s"], d["real_time_factor"]
                rb, rm = rtf_pair(rt)
                line = (f"| {name} | {variant} | {comm} | {d['substeps_per_comm_step']:.0f} | "
                        f"{ps['min'] * 1e6:.2f} / {ps['median'] * 1e6:.2f} | {fmt_rtf(rb)} / {fmt_rtf(rm)} |")
                if base:
                    bd = base["product"]["presets"].get(name, {}).get(variant, {}).get(comm)
                    if bd:
                        bps = bd["per_substep_s"]
                        line += (f" {bps['min'] * 1e6:.2f} / {bps['median'] * 1e6:.2f} | "
                                 f"{fmt_rtf(rtf_pair(bd['real_time_factor'])[0])} | {bps['min'] / ps['min']:.1f}× |")
                    else:
                        line += " — | — | — |"
                w(line)
    w("")
    w("## Initialisation [ms], the first in its process (bearing maps: shipped or computed)\n")
    hdr = ("| machine | in-process | through fmpy (instantiate … exitInitializationMode) |"
           " second instance in the process, in-process |")
    if base:
        hdr += " before in-process | before fmpy |"
    w(hdr)
    w("|" + " --- |" * (hdr.count("|") - 1))
    for name, e in pr.items():
        a, b = pair(e["init_s"])
        fa, fb = pair(fm["presets"][name]["init_s"])
        line = f"| {name} | {a * 1e3:.2f} / {b * 1e3:.2f} | {fa * 1e3:.2f} / {fb * 1e3:.2f} |"
        if "init_second_s" in e:
            sa, sb = pair(e["init_second_s"])
            line += f" {sa * 1e3:.2f} / {sb * 1e3:.2f} |"
        else:
            line += " — |"
        if base:
            bi = base["product"]["presets"].get(name, {}).get("init_s")
            bf = base["fmpy"]["presets"].get(name, {}).get("init_s")
            line += f" {bi['min'] * 1e3:.1f} / {bi['median'] * 1e3:.1f} |" if bi else " — |"
            line += f" {bf['min'] * 1e3:.1f} / {bf['median'] * 1e3:.1f} |" if bf else " — |"
        w(line)
    w("")
    po = res["product"]["poles"]
    w(f"## Flexible rim: cost per sub-step against the pole count (10 ms comm. steps; pole.count ≤ {po['pole_count_max']:.0f})\n")
    hdr = "| poles | DOFs | per sub-step [µs] | per sub-step and pole [ns] |"
    if base:
        hdr += " before [µs] |"
    w(hdr)
    w("|" + " --- |" * (hdr.count("|") - 1))
    for r in po["rows"]:
        bline = ""
        if base:
            br = next((x for x in base["product"]["poles"]["rows"] if x["poles"] == r["poles"] and "per_substep_s" in x), None)
            bline = f" {br['per_substep_s']['min'] * 1e6:.2f} |" if br else " — |"
        if "per_substep_s" not in r:
            w(f"| {r['poles']} | — | {r['skipped']} | — |{bline}")
            continue
        ps = r["per_substep_s"]
        w(f"| {r['poles']} | {r['dofs']} | {ps['min'] * 1e6:.2f} / {ps['median'] * 1e6:.2f} | "
          f"{ps['min'] / r['poles'] * 1e9:.1f} |{bline}")
    fit = res["pole_fit"]
    if fit:
        w(f"\nLinear fit (min): {fit['intercept_s'] * 1e6:.2f} µs + {fit['per_pole_s'] * 1e9:.2f} ns × poles, "
          f"R² = {fit['r2']:.5f}, largest deviation from the fit {fit['max_rel_residual'] * 100:.1f} %.")
        if base and base.get("pole_fit"):
            bf = base["pole_fit"]
            w(f"Before: {bf['intercept_s'] * 1e6:.2f} µs + {bf['per_pole_s'] * 1e9:.2f} ns × poles, R² = {bf['r2']:.5f}.")
    w("")
    rf = res["reference"]
    pref = res["product"]["reference"]
    w(f"## Against the approach of the papers: scipy BDF (constant dense Jacobian) on the linear equations\n")
    w(f"The default machine in its steady state without unbalance, in which an unbalance ({', '.join(pref['set'])}) "
      f"appears at t = 0 (a step load on the hub on the axes turning with it), {pref['t_end_s']} s; the product "
      f"(its own variable-speed equations, internal step 1 ms, comm. steps 10 ms) against scipy `solve_ivp` "
      f"BDF on the constant-speed linear equations ({rf['states']} states) at the loosest tolerance of the "
      "sweep whose hub error is no larger than the product's (errors: largest deviation of the change of the hub "
      "displacement and of the radial displacements over the run, relative to their largest change; the radial one "
      "for information: the unbalance barely changes the radial displacements; the product against "
      "its run at 1/32 of the step, BDF against the exact solution of its equations).\n")
    w("| rtol | BDF time [s] | hub error | radial error | f evaluations | LU |")
    w("| --- | --- | --- | --- | --- | --- |")
    for s in rf["sweep"]:
        w(f"| {s['rtol']:g} | {s['time_s']:.3f} | {s['error_hub']:.2e} | {s['error_radial']:.2e} | {s['nfev']} | {s['nlu']} |")
    w("")
    hdr = "| product | hub error | radial error | product time [ms] | BDF at equal accuracy [s] | ratio (min / median) |"
    if base:
        hdr += " before ratio (min) |"
    w(hdr)
    w("|" + " --- |" * (hdr.count("|") - 1))
    for label, run in pref["runs"].items():
        r = rf["ratios"].get(label, {})
        if "ratio_min" not in r:
            w(f"| {label} | {run['error_hub']:.2e} | {run['error_radial']:.2e} | {run['time_s']['min'] * 1e3:.1f} | "
              f"{r.get('note', '—')} | — |")
            continue
        line = (f"| {label} | {run['error_hub']:.2e} | {run['error_radial']:.2e} | {run['time_s']['min'] * 1e3:.1f} / "
                f"{run['time_s']['median'] * 1e3:.1f} | {r['bdf_time_s']['min']:.3f} (rtol {r['rtol']:g}) | "
                f"{r['ratio_min']:,.0f}× / {r['ratio_median']:,.0f}× |")
        if base:
            br = base["reference"]["ratios"].get(label, {})
            line += f" {br['ratio_min']:,.0f}× |" if "ratio_min" in br else " — |"
        w(line)
    w("")
    return "\n".join(L) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "target", "bench"))
    ap.add_argument("--fmu-dir", default=os.path.join(ROOT, "target", "fmu"))
    ap.add_argument("--cli", default=os.path.join(ROOT, "target", "release", "hydrogenerator"))
    ap.add_argument("--bench-exe", default=os.path.join(ROOT, "target", "release", "examples", "bench"))
    ap.add_argument("--baseline", help="report.json of an earlier run (the 'before' column)")
    ap.add_argument("--label", default=None, help="name of this run in the report (e.g. a commit)")
    ap.add_argument("--product-json", help="reuse the in-process figures of an earlier run of examples/bench")
    a = ap.parse_args(argv)
    if a.quick:
        a.runs = min(a.runs, 2)
    os.makedirs(a.out, exist_ok=True)
    resources = os.path.join(a.fmu_dir, "HydroGenerator", "resources")
    cmd = [a.bench_exe, "--runs", str(a.runs)] + (["--quick"] if a.quick else [])
    if os.path.isdir(resources):
        cmd += ["--resources", resources]
    if a.product_json:
        with open(a.product_json) as f:
            product = json.load(f)
    else:
        print("bench: " + " ".join(cmd), file=sys.stderr)
        product = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        with open(os.path.join(a.out, "product.json"), "w") as f:
            json.dump(product, f, indent=1)
    presets = list(product["presets"])
    tmp = tempfile.mkdtemp(prefix="hg-bench-")
    try:
        fm = fmpy_part(a, presets, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    res = {"cpu": cpu(), "cores": os.cpu_count(), "platform": platform.platform(), "runs": a.runs,
           "quick": a.quick, "date": time.strftime("%Y-%m-%d %H:%M"), "label": a.label,
           "load_average": os.getloadavg(), "product": product, "fmpy": fm,
           "pole_fit": linear_fit(product["poles"]["rows"])}
    res["reference"] = reference_part(a, product)
    base = None
    if a.baseline:
        with open(a.baseline) as f:
            base = json.load(f)
    md = report(res, base)
    with open(os.path.join(a.out, "report.json"), "w") as f:
        json.dump(res, f, indent=1)
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write(md)
    print(md)
    print(f"wrote {a.out}/report.md and report.json", file=sys.stderr)


if __name__ == "__main__":
    main()

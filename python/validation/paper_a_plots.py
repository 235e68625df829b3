"""Paper A reproduction with the `paper_a_rig` preset: orbits and bearing forces at 1500,
1750 and 2000 rpm, and the model variants of Paper A Figs. 10-11 at 2000 rpm.

Runs `hydrogenerator simulate` (the same simulation the FMU runs), keeps the last
revolutions of each run, writes PNG plots and a JSON summary to docs/validation/.

Usage: python paper_a_plots.py [--cli PATH] [--outdir DIR]
"""
import argparse
import csv
import io
import json
import math
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CB = 0.13e-3  # radial bearing clearance of the preset [m]

VARIANTS = {
    "full": {},
    "max (angle-independent)": {"load_angle_model": 1},
    "min (angle-independent)": {"load_angle_model": 2},
    "no cross stiffness": {"cross_stiffness": "false"},
    "no cross damping": {"cross_damping": "false"},
    "no cross coupling": {"cross_stiffness": "false", "cross_damping": "false"},
}


def run(cli, rpm, variant, revs=2, per_rev=480):
    w = rpm * math.pi / 30.0
    period = 2 * math.pi / w
    cmd = [cli, "simulate", "--machine", "paper_a_rig", "--set", f"rig.speed={w!r}",
           "--stop", repr(revs * period), "--step", repr(period / per_rev)]
    for k, v in variant.items():
        for b in ("upper", "lower"):
            cmd += ["--set", f"bearing.{b}.{k}={v}"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    # header fields are "name [unit]"
    cols = {k.split(" [")[0]: [float(r[k]) for r in rows[1:]] for k in rows[0]}
    return cols


def stats(c):
    e = c["bearing.upper.eccentricity"]
    f = [math.hypot(a, b) for a, b in zip(c["bearing.upper.Fx"], c["bearing.upper.Fy"])]
    el = c["bearing.lower.eccentricity"]
    return {
        "eps_mean": sum(e) / len(e), "eps_max": max(e), "eps_min": min(e),
        "eps_lower_max": max(el),
        "F_mean": sum(f) / len(f), "F_max": max(f), "F_min": min(f),
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=os.environ.get("HG_CLI", os.path.join(ROOT, "target", "release", "hydrogenerator")))
    ap.add_argument("--outdir", default=os.path.join(ROOT, "docs", "validation"))
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(a.outdir, exist_ok=True)
    summary = {"speeds": {}, "variants_2000rpm": {}}
    runs = {}
    for rpm in (1500, 1750, 2000):
        runs[rpm] = run(a.cli, rpm, {})
        summary["speeds"][rpm] = stats(runs[rpm])
    fig, ax = plt.subplots(1, 2, figsize=(11, 5.2))
    pegs = [k * math.pi / 4 for k in range(8)]
    for rpm, c in runs.items():
        ax[0].plot([x / CB for x in c["shaft.x"]], [y / CB for y in c["shaft.y"]], label=f"{rpm} rpm")
        ax[1].plot(c["bearing.upper.Fx"], c["bearing.upper.Fy"], label=f"{rpm} rpm")
    t = [i * 2 * math.pi / 400 for i in range(401)]
    ax[0].plot([math.cos(x) for x in t], [math.sin(x) for x in t], "k:", lw=0.8, label="clearance c_b")
    for p in pegs:
        ax[0].plot([0, 1.08 * math.cos(p)], [0, 1.08 * math.sin(p)], color="0.8", lw=0.6)
        r = 1.15 * max(summary["speeds"][2000]["F_max"], 1.0)
        ax[1].plot([0, r * math.cos(p)], [0, r * math.sin(p)], color="0.8", lw=0.6)
    ax[0].set_title("Journal orbit (upper bearing), x/c_b, y/c_b; grey: pegs")
    ax[1].set_title("Upper bearing force on the shaft [N]; grey: peg directions")
    for x in ax:
        x.set_aspect("equal")
        x.legend(loc="upper right", fontsize=8)
        x.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.outdir, "paper-a-orbits.png"), dpi=110)

    # 2000 rpm variants (Figs. 10-11)
    var_runs = {}
    for name, v in VARIANTS.items():
        var_runs[name] = run(a.cli, 2000, v)
        summary["variants_2000rpm"][name] = stats(var_runs[name])
    full = summary["variants_2000rpm"]["full"]
    for name, s in summary["variants_2000rpm"].items():
        s["eps_mean_diff_pct"] = 100 * (s["eps_mean"] / full["eps_mean"] - 1)
        s["F_mean_diff_pct"] = 100 * (s["F_mean"] / full["F_mean"] - 1)
        s["F_max_diff_pct"] = 100 * (s["F_max"] / full["F_max"] - 1)
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    for name, c in var_runs.items():
        n = len(c["time"]) // 2
        ang = [math.degrees(math.atan2(y, x)) % 360 for x, y in zip(c["bearing.upper.Fx"][n:], c["bearing.upper.Fy"][n:])]
        f = [math.hypot(x, y) for x, y in zip(c["bearing.upper.Fx"][n:], c["bearing.upper.Fy"][n:])]
        e = c["bearing.upper.eccentricity"][n:]
        order = sorted(range(len(ang)), key=lambda i: ang[i])
        ax[0].plot([ang[i] for i in order], [e[i] for i in order], label=name)
        ax[1].plot([ang[i] for i in order], [f[i] for i in order], label=name)
    for x in ax:
        for p in range(0, 361, 45):
            x.axvline(p, color="0.85", lw=0.6)
        x.set_xlabel("direction of the bearing force on the shaft [deg]")
        x.grid(alpha=0.3)
        x.legend(fontsize=7)
    ax[0].set_ylabel("eccentricity ratio (upper)")
    ax[1].set_ylabel("|F| upper bearing [N]")
    ax[0].set_title("2000 rpm: orbit (Paper A Fig. 10)")
    ax[1].set_title("2000 rpm: bearing force (Paper A Fig. 11)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.outdir, "paper-a-variants.png"), dpi=110)
    with open(os.path.join(a.outdir, "paper-a-summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()

"""Simulate the default machine of the HydroGenerator FMU with fmpy; write a CSV and a plot
of the shaft orbit and the bearing force.

usage: python python/demo.py [--fmu target/fmu/HydroGenerator.fmu] [--out out]

Runs in the demo's small environment (python/requirements-demo.txt: fmpy, numpy, matplotlib)
through the package's `hydrogenerator.simulate`.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hydrogenerator as hg  # noqa: E402

OUTPUTS = ["shaft.x", "shaft.y", "speed", "bearing.Fx", "bearing.Fy", "ump.Fx", "ump.Fy", "airgap.min",
           "rim.expansion", "rim.ovality", "T_el"]

# The default machine (Paper B prototype) is centred and balanced, so its orbit is a point. The
# demo adds a residual unbalance of balance grade G 6.3 (ISO 21940-11, usual for hydro
# generator rotors): e = 6.3 mm/s / omega = 0.52 mm on the rotor mass (hub 154.9 t + rim 186.1 t
# + 52 poles of 1.6 t = 424 t), i.e. 221 kg m, placed as 50.2 kg at the rim radius 4.40 m.
DEMO_START = {"unbalance.mass": 50.2, "unbalance.radius": 4.40}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmu", default=None, help="FMU archive (default: the build's target/fmu/HydroGenerator.fmu)")
    ap.add_argument("--out", default="out")
    ap.add_argument("--stop", type=float, default=2.0)
    ap.add_argument("--interval", type=float, default=1e-3)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    machine = hg.read_model(a.fmu)["machine"].start
    res = hg.simulate(a.fmu, start_values=DEMO_START, outputs=OUTPUTS, stop_time=a.stop, output_interval=a.interval)
    csv = os.path.join(a.out, "demo.csv")
    res.to_csv(csv)

    t = res["time"]
    x, y = res["shaft.x"] * 1e6, res["shaft.y"] * 1e6
    fx, fy = res["bearing.Fx"] / 1e3, res["bearing.Fy"] / 1e3
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.8))
    ax[0].plot(x, y, lw=1)
    ax[0].set_aspect("equal")
    ax[0].set_xlabel("x [µm]")
    ax[0].set_ylabel("y [µm]")
    ax[0].set_title(f"hub orbit ({machine}, unbalance G 6.3)")
    ax[0].grid(True, alpha=0.3)
    ax[1].plot(t, fx, label="bearing.Fx", lw=1)
    ax[1].plot(t, fy, label="bearing.Fy", lw=1)
    ax[1].plot(t, np.hypot(fx, fy), label="|F|", lw=1.5)
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("force [kN]")
    ax[1].set_title("total guide-bearing reaction on the rotor")
    # below the axes: the curves fill the whole plot area, a legend inside would hide some
    ax[1].legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, fontsize="small")
    ax[1].grid(True, alpha=0.3)
    fig.tight_layout()
    png = os.path.join(a.out, "demo.png")
    fig.savefig(png, dpi=120)
    r = np.hypot(res["shaft.x"], res["shaft.y"])
    print(f"machine {machine}: {len(t)} samples to t = {t[-1]:.3f} s")
    print(f"orbit radius {r.min()*1e6:.3f} .. {r.max()*1e6:.3f} µm, "
          f"bearing force {np.hypot(res['bearing.Fx'], res['bearing.Fy']).max()/1e3:.3f} kN max, "
          f"min air gap {res['airgap.min'].min()*1e3:.4f} mm, rim expansion {res['rim.expansion'].mean()*1e3:.4f} mm")
    print(f"wrote {csv} and {png}")


if __name__ == "__main__":
    main()

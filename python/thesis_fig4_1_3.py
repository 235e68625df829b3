"""Figures 4.1-4.3 of the licentiate thesis ([Lic, ch. 4.3]; docs/references.md): pole forces and unbalanced magnetic pull of a
10-pole machine, 4000 integration points, rotor eccentric towards the pole at 0 deg,
eps = 0 ... 50 %, from `hydrogenerator ump` with the Maxwell-stress model.

The thesis does not give the example machine; this uses the krangfors_g2 gap geometry
(R = 2.76875 m, L = 1.18 m, delta0 = 12.5 mm, B0 = 0.5 T) with 10 poles.
Run: .venv/bin/python python/thesis_fig4_1_3.py [--out docs/studies/img]
"""
import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from hydrogenerator import cli as hgcli  # noqa: E402

MU0 = 4e-7 * math.pi


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(hgcli.ROOT() / "docs/studies/img"))
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    common = ["ump", "--machine", "krangfors_g2"] + hgcli.sets(
        pole__count=10, magnetic__model=1, magnetic__points_per_pole=400, magnetic__axial_points=1
    )
    eps = [i / 100 for i in range(0, 51, 2)]
    res = {e: hgcli.run(*common, "--eps", e) for e in eps}
    lin = {e: hgcli.run(*(common[:3] + hgcli.sets(pole__count=10)), "--eps", e) for e in eps}

    # Fig. 4.1: pole force against the pole's angular position
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for e in [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]:
        r = res[e]
        ang = [p["angle_deg"] for p in r["poles"]]
        f = [p["radial"] / 1e3 for p in r["poles"]]
        ax.plot(ang, f, "o-", label=f"ε = {e:.0%}")
    ax.set_xlabel("pole position [deg]")
    ax.set_ylabel("pole force (radial) [kN]")
    ax.set_title("Fig. 4.1: pole force vs position, rotor approaching the pole at 0°\n10 poles, 4000 points, Maxwell stress")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig4_1_pole_force_vs_angle.png", dpi=120)

    # Fig. 4.2: UMP against eccentricity, with the closed form and the linear (Behrend) law
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot([e * 100 for e in eps], [res[e]["Fx"] / 1e3 for e in eps], "ko", label="Maxwell stress, integrated")
    ax.plot([e * 100 for e in eps], [res[e]["closed_form_mean_pull_N"] / 1e3 for e in eps], "r-",
            label="closed form πRLB₀²/(2μ₀)·ε/(1−ε²)^{3/2}")
    ax.plot([e * 100 for e in eps], [lin[e]["Fx"] / 1e3 for e in eps], "b--", label="linear law k_m e (Behrend)")
    ax.set_xlabel("relative eccentricity ε [%]")
    ax.set_ylabel("UMP [kN]")
    ax.set_title("Fig. 4.2: unbalanced magnetic pull vs relative eccentricity")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig4_2_ump_vs_eps.png", dpi=120)

    # Fig. 4.3: force of the pole at 0 deg against eccentricity, with its linear trend
    fig, ax = plt.subplots(figsize=(7, 4.2))
    p0 = [res[e]["poles"][0]["radial"] / 1e3 for e in eps]
    h = 1e-4  # central difference: eccentric towards 0 deg and towards 180 deg
    slope = (hgcli.run(*common, "--eps", h)["poles"][0]["radial"]
             - hgcli.run(*common, "--eps", h, "--angle", 180)["poles"][0]["radial"]) / (2 * h)
    ax.plot([e * 100 for e in eps], p0, "ko", label="pole at 0°, Maxwell stress")
    ax.plot([e * 100 for e in eps], [(res[0.0]["poles"][0]["radial"] + slope * e) / 1e3 for e in eps], "r-",
            label="linear trend (tangent at ε = 0)")
    ax.set_xlabel("relative eccentricity ε [%]")
    ax.set_ylabel("pole force [kN]")
    ax.set_title("Fig. 4.3: pole force vs relative eccentricity")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig4_3_pole_force_vs_eps.png", dpi=120)
    # [G2, Fig. 2.5]: error of the linear approximation of the pull, F_nonlinear/F_linear - 1
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ee = [e for e in eps if e > 0]
    ax.plot(ee, [res[e]["Fx"] / lin[e]["Fx"] - 1 for e in ee], "ko", label="Maxwell stress / linear law − 1")
    ax.plot(ee, [(1 - e * e) ** -1.5 - 1 for e in ee], "r-", label="(1 − ε²)^{−3/2} − 1")
    ax.set_xlabel("relative eccentricity ε")
    ax.set_ylabel("error of the linear model")
    ax.set_title("[G2] Fig. 2.5: linear vs nonlinear magnetic pull")
    ax.set_xlim(0, 0.42)
    ax.set_ylim(0, 0.35)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig2_5_linear_error.png", dpi=120)
    for e in [0.1, 0.2, 0.3, 0.4]:
        print(f"eps {e:.1f}: linear-law error {res[e]['Fx'] / lin[e]['Fx'] - 1:.4f}")
    for e in [0.1, 0.2, 0.3, 0.5]:
        lin_p = res[0.0]["poles"][0]["radial"] + slope * e
        print(f"eps {e:.2f}: UMP {res[e]['Fx']:.4e} N (closed form {res[e]['closed_form_mean_pull_N']:.4e}, linear {lin[e]['Fx']:.4e}, "
              f"+{res[e]['Fx'] / lin[e]['Fx'] - 1:.1%}); pole 0 {res[e]['poles'][0]['radial']:.4e} N vs linear trend {lin_p:.4e} "
              f"(+{res[e]['poles'][0]['radial'] / lin_p - 1:.1%})")
    print("wrote", out)


if __name__ == "__main__":
    main()

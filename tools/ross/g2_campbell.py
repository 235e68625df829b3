"""Critical speeds of the Krangfors G2 rotor (krangfors_g2 preset, unmagnetised, undamped
bearings) computed with ROSS (ross-rotordynamics 2.3.0 from PyPI, plotly < 6), the reference of
tests/analysis_critical_speeds.rs (`critical_speeds_match_ross`).

The rigid 4-DOF machine as a ROSS rotor: a massless Euler-Bernoulli shaft (no shear, no rotary
inertia, no gyroscopics of its own; EI = 2e11 * 0.0045 N m^2) between the lower bearing b
(node 0, z = 0) and the upper bearing a (node 2, z = L = 4.7 m), the rotor as a disk at
z = (1 - alpha) L (alpha = 0.32) with m = 98165 kg, J_d = 226380 kg m^2, J_p = 430000 kg m^2,
bearings 165e6 N/m without damping. Run: python g2_campbell.py [out.json]
"""
import json, sys, numpy as np, ross as rs
L, alpha = 4.7, 0.32
beta = 1 - alpha
I = 0.0045
d = (64 * I / np.pi) ** 0.25
mat = rs.Material(name="shaft", rho=1e-6, E=2.0e11, Poisson=0.3)
sh = [rs.ShaftElement(L=beta * L, idl=0.0, odl=d, material=mat, n=0, shear_effects=False, rotary_inertia=False, gyroscopic=False),
      rs.ShaftElement(L=alpha * L, idl=0.0, odl=d, material=mat, n=1, shear_effects=False, rotary_inertia=False, gyroscopic=False)]
disk = [rs.DiskElement(n=1, m=98165.0, Id=226380.0, Ip=430000.0)]
brg = [rs.BearingElement(n=0, kxx=165e6, cxx=0.0), rs.BearingElement(n=2, kxx=165e6, cxx=0.0)]
rotor = rs.Rotor(sh, disk, brg)
rpm = np.linspace(0, 1500, 301)
speeds = rpm * np.pi / 30
camp = rotor.run_campbell(speeds, frequencies=8)
wd = np.array(camp.wd) / (2 * np.pi)  # Hz, speeds x modes
whirl = np.array(camp.whirl_values)
out = {"rpm": rpm.tolist(), "wd_hz": wd.tolist(), "whirl": whirl.tolist()}
# crossings of each mode column with k x: ROSS sorts by frequency, columns follow order
crit = []
for k in (1.0, 2.0):
    for j in range(wd.shape[1]):
        f = wd[:, j]
        if np.all(f < 1e-3):
            continue
        g = f - k * rpm / 60
        for i in range(len(rpm) - 1):
            if f[i] < 1e-3 or f[i + 1] < 1e-3:
                continue
            if g[i] > 0 and g[i + 1] <= 0 or g[i] < 0 and g[i + 1] >= 0:
                s = g[i] / (g[i] - g[i + 1])
                crit.append({"order": k, "rpm": rpm[i] + s * (rpm[i + 1] - rpm[i]), "mode_column": j, "whirl": str(whirl[i, j])})
out["critical"] = crit
for i in (0, 27, 100, 200, 300):
    print(f"{rpm[i]:7.1f} rpm ROSS wd [Hz]:", np.round(wd[i], 5), whirl[i])
print(json.dumps(crit, indent=0))
if len(sys.argv) > 1:
    json.dump(out, open(sys.argv[1], "w"))

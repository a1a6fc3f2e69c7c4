#!/usr/bin/python3
"""Check the smoke channel against plane Poiseuille flow.

Reference (analytic, any fluid-mechanics text, e.g. White, Viscous Fluid
Flow, sec. 3-3): fully developed laminar flow between plates a distance h
apart with mean velocity U has
    dp/dx (kinematic) = -12 nu U / h^2,   u_max = 1.5 U.
Tolerance 2 %: the 16-cell, second-order discretisation and the probe
sitting half a cell off the centreline (-0.4 %) stay well inside it.
"""
import sys, re, pathlib

case = pathlib.Path(sys.argv[1])
nu, U, h = 1e-4, 0.1, 0.01           # constant/transportProperties, 0/U, blockMeshDict
x1, x2 = 0.05, 0.09                  # system/controlDict probe stations
tol = 0.02

def last_row(name):
    files = sorted((case / "postProcessing" / "probes").glob("*/" + name))
    if not files:
        sys.exit(f"check_poiseuille: no probes file for {name} under {case}/postProcessing/probes")
    rows = [l for l in files[-1].read_text().splitlines() if l and not l.startswith("#")]
    return rows[-1]

p = [float(v) for v in last_row("p").split()[1:]]
u = [float(v) for v in re.findall(r"\(([^ )]+)", last_row("U"))]
dpdx_sim = (p[0] - p[1]) / (x2 - x1)
dpdx_ref = 12 * nu * U / h**2
umax_sim, umax_ref = u[2], 1.5 * U
ok = True
for name, sim, ref in (("-dp/dx", dpdx_sim, dpdx_ref), ("u_max", umax_sim, umax_ref)):
    err = (sim - ref) / ref
    status = "ok" if abs(err) <= tol else "FAIL"
    ok &= status == "ok"
    print(f"{name}: simulated {sim:.6g}, Poiseuille {ref:.6g}, error {100*err:+.2f} % (tolerance {100*tol:.0f} %) {status}")
sys.exit(0 if ok else 1)

"""Case test: one head-on impact with the voigt law (no gravity) against a
primitive wall, a mesh wall or an equal sphere; measured
restitution and contact duration against the exact solution of the linear
spring-dashpot (demcase.impact_exact, from the law of the spec, section 1.1).

usage: check_impact.py EXE SCRATCH --partner wall|mesh|sphere --e E --tension on|off
       [--K 100] [--steps-per-contact 200] [--tol-e 0.01] [--tol-t 0.02]
Tolerances are relative; the integrator's own error at 200 steps per contact
is well below them, at 20 steps it is reported (--report-only)."""
import argparse
import math

import demcase

p = argparse.ArgumentParser()
p.add_argument("exe")
p.add_argument("scratch")
p.add_argument("--partner", choices=["wall", "mesh", "sphere"], required=True)
p.add_argument("--e", type=float, required=True)
p.add_argument("--tension", choices=["on", "off"], required=True)
p.add_argument("--K", type=float, default=100.0)
p.add_argument("--steps-per-contact", type=float, default=200.0)
p.add_argument("--tol-e", type=float, default=0.01)
p.add_argument("--tol-t", type=float, default=0.02)
p.add_argument("--report-only", action="store_true")
a = p.parse_args()

d, rho, v0 = 0.0025, 2450.0, 1.0
m = demcase.sphere_mass(d, rho)
meff = m / 2.0 if a.partner == "sphere" else m
tension = a.tension == "on"
e_exact, tc_exact = demcase.impact_exact(a.K, a.e, meff, tension)
dt = tc_exact / a.steps_per_contact
gap = 0.0005 if a.partner == "sphere" else 0.00025   # surface gap at t = 0
v_rel = 2 * v0 if a.partner == "sphere" else v0
t_in = gap / v_rel
steps = int(math.ceil((t_in + 1.5 * tc_exact + 5e-5) / dt))

demcase.run_liggghts(a.exe, a.scratch, "impact.in", {
    "K": a.K, "e": a.e, "tension": a.tension, "dt": repr(dt), "partner": a.partner,
    "steps": steps, "model": "voigt", "gamman": 0.0,
    # on the mesh floor: well inside one facet, 6 mm from the shared edge
    "x0": 0.005 if a.partner == "mesh" else 0.0, "y0": -0.004 if a.partner == "mesh" else 0.0})
rows = demcase.read_table(a.scratch + "/impact.dat")
t = [r[0] for r in rows]
z = [r[1] for r in rows]
vz = [r[2] for r in rows]
fz = [r[3] for r in rows]

e_meas = abs(vz[-1]) / v0
# duration: with tension, from the free flights before and after the contact
# (overlap reaches zero again); without tension, the force-active time from
# the force samples (+-dt/2).
r = d / 2
if tension:
    t_out = t[-1] + (r - z[-1]) / vz[-1]
    tc_meas = t_out - t_in
else:
    active = [ti for ti, f in zip(t, fz) if abs(f) > 0]
    tc_meas = active[-1] + dt / 2 - t_in
overlap = r - min(z)
err_e = (e_meas - e_exact) / e_exact
err_t = (tc_meas - tc_exact) / tc_exact
print("voigt %s tension %s K %g e_set %g steps/contact %.0f: e %.6f exact %.6f (err %+.3f %%), "
      "t_c %.4e exact %.4e (err %+.3f %%), peak overlap %.3e m (%.1f %% of d)"
      % (a.partner, a.tension, a.K, a.e, a.steps_per_contact, e_meas, e_exact, 100 * err_e,
         tc_meas, tc_exact, 100 * err_t, overlap, 100 * overlap / d))
if a.report_only:
    raise SystemExit(0)
if abs(err_e) > a.tol_e or abs(err_t) > a.tol_t:
    raise SystemExit("FAIL: beyond tolerance (e %g, t_c %g)" % (a.tol_e, a.tol_t))
print("PASS")

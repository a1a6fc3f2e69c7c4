"""Case test: voigt against LIGGGHTS' own hooke/stiffness, an independent
implementation of the same linear law, given the same K and the damping
computed from e (gamman = 2 zeta(e) sqrt(K/m*), per unit effective mass, as
hooke/stiffness takes it with absolute_damping off; tangential kt = K and
gammat = gamman as voigt's defaults).

1. single impact (wall and sphere, tension on/off = limitForce off/on): the
   contact forces of every step agree to round-off (relative 1e-12 of the
   peak force);
2. 64 spheres colliding in a walled box under gravity: positions and
   velocities agree within 1e-9 relative (of the diameter / the largest speed);
3. the same with kt = 0.4 K given to both (voigt's use_kt on).

usage: check_hooke.py EXE SCRATCH"""
import math
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
d, rho, K, e = 0.0025, 2450.0, 100.0, 0.7
m = demcase.sphere_mass(d, rho)
zeta = demcase.damping_ratio(e)
failures = []

for partner, meff in (("wall", m), ("sphere", m / 2)):
    for tension, limit in (("on", "off"), ("off", "on")):
        dt = math.pi / math.sqrt(K / meff) / 200
        common = {"K": K, "e": e, "tension": tension, "limit": limit, "dt": repr(dt),
                  "partner": partner, "steps": 700}
        gn = 2 * zeta * math.sqrt(K / meff)
        demcase.run_liggghts(exe, scratch + "/v", "impact.in", dict(common, model="voigt", gamman=repr(gn)))
        demcase.run_liggghts(exe, scratch + "/h", "impact.in", dict(common, model="hooke_stiffness", gamman=repr(gn)))
        fv = [r[3] for r in demcase.read_table(scratch + "/v/impact.dat")]
        fh = [r[3] for r in demcase.read_table(scratch + "/h/impact.dat")]
        peak = max(abs(f) for f in fh)
        worst = max(abs(a - b) for a, b in zip(fv, fh)) / peak
        contact_steps = sum(1 for f in fh if f != 0)
        print("impact %s tension %s: %d contact steps, max |F_voigt - F_hooke| / F_peak = %.2e"
              % (partner, tension, contact_steps, worst))
        if len(fv) != len(fh) or contact_steps < 100 or worst > 1e-12:
            failures.append("impact %s tension %s" % (partner, tension))


def final_state(folder):
    rows = {}
    with open(folder + "/final.dump") as f:
        lines = f.read().splitlines()
    start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
    for l in lines[start:]:
        v = [float(x) for x in l.split()]
        rows[int(v[0])] = v[1:]
    return rows


dt = math.pi / math.sqrt(K / (m / 2)) / 50
common = {"K": K, "KT": K, "useKt": "off", "e": e, "dt": repr(dt), "steps": 3000,
          "gnpp": repr(2 * zeta * math.sqrt(K / (m / 2))), "gnpw": repr(2 * zeta * math.sqrt(K / m))}
outv = demcase.run_liggghts(exe, scratch + "/mv", "multi.in", dict(common, model="voigt"))
outh = demcase.run_liggghts(exe, scratch + "/mh", "multi.in", dict(common, model="hooke_stiffness"))
sv, sh = final_state(scratch + "/mv"), final_state(scratch + "/mh")
vmax = max(math.sqrt(r[3] ** 2 + r[4] ** 2 + r[5] ** 2) for r in sh.values())
dx = max(abs(sv[i][k] - sh[i][k]) for i in sh for k in range(3)) / d
dv = max(abs(sv[i][k] - sh[i][k]) for i in sh for k in range(3, 6)) / vmax
# sensitivity: the same run with e = 0.69 must differ visibly, or the
# comparison above would prove nothing (e.g. no contacts happened)
demcase.run_liggghts(exe, scratch + "/ms", "multi.in", dict(common, model="voigt", e=0.69))
ss = final_state(scratch + "/ms")
sens = max(abs(ss[i][k] - sh[i][k]) for i in sh for k in range(3)) / d
print("%d spheres, %d steps: max |dx|/d = %.2e, max |dv|/v_max = %.2e (v_max %.3g m/s); "
      "with e 0.69 instead of 0.7: max |dx|/d = %.2e" % (len(sh), common["steps"], dx, dv, vmax, sens))
if len(sv) != 64 or len(sh) != 64 or dx > 1e-9 or dv > 1e-9 or sens < 1e-4:
    failures.append("multi-particle trajectories")

# voigt's optional kt (use_kt on) against hooke/stiffness with the same kt = 0.4 K;
# without use_kt voigt keeps kt = K and must differ
soft = dict(common, KT=0.4 * K)
demcase.run_liggghts(exe, scratch + "/kv", "multi.in", dict(soft, model="voigt", useKt="on"))
demcase.run_liggghts(exe, scratch + "/kh", "multi.in", dict(soft, model="hooke_stiffness"))
demcase.run_liggghts(exe, scratch + "/ko", "multi.in", dict(soft, model="voigt", useKt="off"))
kv, kh, ko = final_state(scratch + "/kv"), final_state(scratch + "/kh"), final_state(scratch + "/ko")
dkt = max(abs(kv[i][k] - kh[i][k]) for i in kh for k in range(3)) / d
dko = max(abs(ko[i][k] - kh[i][k]) for i in kh for k in range(3)) / d
print("kt = 0.4 K: voigt use_kt on vs hooke/stiffness max |dx|/d = %.2e; voigt use_kt off: %.2e" % (dkt, dko))
if dkt > 1e-9 or dko < 1e-4:
    failures.append("use_kt")
if failures:
    raise SystemExit("FAIL: " + ", ".join(failures))
print("PASS")

"""Case test: fines injection and mass balance (inject.in).
References: the requested rate x time (injected count, or mass, within one
particle of it), exact conservation injected = present + escaped (counts
exactly, mass to 1e-12 relative), and the last hold-up row recomputed here
from the final positions with sphere-slice volumes (1e-9 relative).
usage: check_inject.py EXE SCRATCH --kind count_rate|mass_rate|mass_flux --rate R [--area A]
       --every T [--np N]   (mass_flux: R is the flux in kg/(m2 s) over area A)"""
import argparse
import math

import demcase

p = argparse.ArgumentParser()
p.add_argument("exe")
p.add_argument("scratch")
p.add_argument("--kind", required=True)
p.add_argument("--rate", type=float, required=True)
p.add_argument("--every", type=float, default=0.0)
p.add_argument("--steps", type=int, default=10000)
p.add_argument("--np", type=int, default=1)
p.add_argument("--area", type=float, default=0.0, help="inlet area [m2] for --kind mass_flux")
a = p.parse_args()
rate_words = "%r area %r" % (a.rate, a.area) if a.kind == "mass_flux" else a.rate
rate = a.rate * a.area if a.kind == "mass_flux" else a.rate  # kg/s or 1/s

demcase.run_liggghts(a.exe, a.scratch, "inject.in", {"rate": rate_words, "rateKind": a.kind, "every": a.every,
                                                      "steps": a.steps, "seed": 4711}, nprocs=a.np)
rows = demcase.read_table_csv(a.scratch + "/post/massbalance.csv")
t, injected, inbed, escaped, present, n_inj, n_bed, n_esc, n_present = rows[-1]
requested = rate * t
m_big = 2500 * math.pi / 6 * 0.0005 ** 3
failures = []
if a.kind == "count_rate":
    print("t %.5f s: injected %d particles, requested rate x t = %.3f" % (t, n_inj, requested))
    if not (0 <= requested - n_inj < 1):
        failures.append("injected count")
else:
    print("t %.5f s: injected %.6e kg, requested rate x t = %.6e kg (largest particle %.3e kg)"
          % (t, injected, requested, m_big))
    if not (0 <= requested - injected < m_big):
        failures.append("injected mass")
print("balance: injected %d = present %d + escaped %d; mass %.9e = %.9e + %.9e"
      % (n_inj, n_present, n_esc, injected, present, escaped))
if n_inj != n_present + n_esc or abs(injected - present - escaped) > 1e-12 * injected or n_esc == 0:
    failures.append("mass balance")

# hold-up recomputed from the final positions
atoms = []
with open(a.scratch + "/post/fines.dump") as f:
    lines = f.read().split("ITEM: ATOMS")[1].splitlines()[1:]
for l in lines:
    v = [float(x) for x in l.split()]
    atoms.append((v[3], v[4]))


def slice_volume(zc, r, lo, hi):
    a_, b_ = max(lo, zc - r) - zc, min(hi, zc + r) - zc
    return 0.0 if b_ <= a_ else math.pi * (r * r * (b_ - a_) - (b_ ** 3 - a_ ** 3) / 3)


hold = demcase.read_table_csv(a.scratch + "/post/holdup.csv")[-1]
for k, (lo, hi) in enumerate(((0, 0.02), (0.02, 0.04))):
    exact = 100 * sum(slice_volume(z, r, lo, hi) for z, r in atoms) / (1e-4 * (hi - lo))
    print("band %d: hold-up %.9g vol%%, from positions %.9g" % (k + 1, hold[k + 1], exact))
    if abs(hold[k + 1] - exact) > 1e-9 * max(exact, 1e-30) or exact == 0:
        failures.append("hold-up band %d" % (k + 1))
if len(atoms) != n_present:
    failures.append("dump count")
if failures:
    raise SystemExit("FAIL: " + ", ".join(failures))
print("PASS")

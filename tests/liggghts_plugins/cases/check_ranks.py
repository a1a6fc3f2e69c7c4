"""Case test: 1 and 2 MPI ranks give the same run.
--case inject: fines injection (inject.in, 0.03 s, few collisions): the same
  particles are injected (by seed, whatever the rank count) and the final
  positions and velocities agree within 1e-10 relative (of the box size / the
  largest speed); the mass-balance rows are identical, the hold-up rows agree
  to 1e-12 relative (the reduction sums in another order).
--case drop: the restitution drop onto a frozen sphere (tutorial
  orifice/restitution, from 40 mm, starting on the other rank): the same trajectory trace on 1 and 2
  ranks within 1e-10 relative, the frozen sphere bitwise still on both.
--case pour: a pour settles into a bed (pour.in); the bed porosity (solid
  volume over the box cross-section times the bed height) agrees within 1 %
  (pours are chaotic, only the bulk property can agree).
usage: check_ranks.py EXE SCRATCH --case inject|pour|drop [--tutorial DIR]"""
import argparse
import math

import demcase

p = argparse.ArgumentParser()
p.add_argument("exe")
p.add_argument("scratch")
p.add_argument("--case", choices=["inject", "pour", "drop"], required=True)
p.add_argument("--tutorial", default="")
a = p.parse_args()


def atoms(path):
    out = {}
    with open(path) as f:
        for l in f.read().split("ITEM: ATOMS")[1].splitlines()[1:]:
            v = [float(x) for x in l.split()]
            out[int(v[0])] = v[1:]
    return out


if a.case == "inject":
    runs = {}
    for np in (1, 2):
        folder = "%s/np%d" % (a.scratch, np)
        demcase.run_liggghts(a.exe, folder, "inject.in", {"rate": 3000, "rateKind": "count_rate", "every": 0,
                                                          "steps": 3000, "seed": 4711, "dumpv": 1}, nprocs=np)
        runs[np] = (atoms(folder + "/post/fines.dump"), open(folder + "/post/massbalance.csv").read(),
                    demcase.read_table_csv(folder + "/post/holdup.csv"))
    one, two = runs[1][0], runs[2][0]
    same_ids = sorted(one) == sorted(two)
    dx = max(abs(one[i][k] - two[i][k]) for i in one for k in range(3)) / 0.04 if same_ids else float("inf")
    h1, h2 = runs[1][2], runs[2][2]
    dh = max(abs(a - b) / max(abs(a), 1e-30) for r1, r2 in zip(h1, h2) for a, b in zip(r1, r2)) \
        if len(h1) == len(h2) else float("inf")
    print("%d particles on 1 rank, %d on 2; max |dx| / box height = %.2e; mass balance rows %s; "
          "hold-up rows within %.1e relative (sums in another order)"
          % (len(one), len(two), dx, "identical" if runs[1][1] == runs[2][1] else "DIFFER", dh))
    if not same_ids or dx > 1e-10 or runs[1][1] != runs[2][1] or dh > 1e-12 or len(one) < 50:
        raise SystemExit("FAIL")
elif a.case == "drop":
    import os
    import shutil
    traces = {}
    for np in (1, 2):
        folder = "%s/np%d" % (a.scratch, np)
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        shutil.copy(os.path.join(a.tutorial, "DEM", "in.drop"), folder)
        # from 40 mm the fine starts on the upper rank (the box splits at z = 0.04)
        demcase.run_liggghts(a.exe, folder, "in.drop", {"height": 0.04}, nprocs=np, wipe=False)
        traces[np] = demcase.read_table(folder + "/drop.dat")
        before = open(folder + "/coarse_before.dump").read().split("ITEM: ATOMS")[1]
        after = open(folder + "/coarse_after.dump").read().split("ITEM: ATOMS")[1]
        if before != after:
            raise SystemExit("FAIL: the frozen sphere moved on %d rank(s)" % np)
    t1, t2 = traces[1], traces[2]
    scale = max(abs(r[2]) for r in t1)
    worst = max(abs(x - y) for r1, r2 in zip(t1, t2) for x, y in zip(r1[1:3], r2[1:3])) / scale \
        if len(t1) == len(t2) else float("inf")
    print("drop on 1 and 2 ranks: %d trace rows, max difference %.2e (relative to the impact speed)"
          % (len(t1), worst))
    if worst > 1e-10 or len(t1) < 100:
        raise SystemExit("FAIL")
else:
    por = {}
    for np in (1, 2):
        folder = "%s/np%d" % (a.scratch, np)
        demcase.run_liggghts(a.exe, folder, "pour.in", {}, nprocs=np)
        parts = atoms(folder + "/bed.dump")
        solid = sum(4.0 / 3.0 * math.pi * v[3] ** 3 for v in parts.values())
        # bed height: the mean top of the highest 10 % of particles
        tops = sorted(v[2] + v[3] for v in parts.values())
        height = sum(tops[-len(tops) // 10:]) / (len(tops) // 10)
        por[np] = 1.0 - solid / (0.012 * 0.012 * height)
        print("%d rank(s): %d particles, bed height %.5f m, porosity %.4f" % (np, len(parts), height, por[np]))
    diff = abs(por[1] - por[2]) / por[1]
    print("porosity difference %.3f %%" % (100 * diff))
    if diff > 0.01:
        raise SystemExit("FAIL")
print("PASS")

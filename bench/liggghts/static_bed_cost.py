#!/usr/bin/python3
"""The DEM's cost per step with the restrained bed as frozen atoms
(bedflow/frozen) and as static beads (bedflow/staticbed), side by side in one
call, on beds of case 1's and case 2's bead count and alumina diameter with
the same number of fines in their pores.

The beds are synthetic, not poured (a full pour costs hours): an FCC
lattice scaled to the poured beds' solid fraction (0.58), jittered, filling
the 0.100 column from z = 0 until the bead count is reached: 263,806 beads of
2.6 mm (case 1) and 41,262 of 4.48 mm (case 2). The fines (case 1: 0.388 mm,
case 2: 0.596 mm, both 1369 kg/m3, their own spring and step as the packed
bed sets them) sit in the pores at random, not touching, moving at 0.5 m/s
in random directions under gravity, so that they meet beads and each other.
One core each run; the best of REPEAT runs is kept.

Prints per run `static_bed_cost CASE BED: beads=.. fines=.. steps=..
us_per_step=..`, then the ratios: case 1 / case 2 per bed model (goal for
the static bed: <= 1.3) and frozen / static per case.

usage: bench/liggghts/static_bed_cost.py [--fines N] [--steps S] [--repeat R] [--skin M]
"""
import argparse
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tutorials", "packedBed"))
import packedbed  # noqa: E402  (the cases' numbers and the fines' spring and step)

R_COL = 0.05
SOLID = 0.58
BEDS = {"case1": 263806, "case2": 41262}


def lattice_bed(n, d, seed):
    """n beads of diameter d on a jittered FCC lattice in the column."""
    rng = random.Random(seed)
    # FCC: 4 beads per cube of edge a, solid fraction 4 (pi/6) d^3 / a^3
    a = (4 * math.pi / 6 * d ** 3 / SOLID) ** (1 / 3)
    gap = a / math.sqrt(2) - d          # nearest-neighbour gap
    jitter = 0.4 * gap
    basis = ((0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5))
    beads, k = [], 0
    m = int(R_COL / a) + 1
    while len(beads) < n:
        for i in range(-m, m + 1):
            for j in range(-m, m + 1):
                for b in basis:
                    x, y, z = (i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a + d / 2
                    x += rng.uniform(-jitter, jitter)
                    y += rng.uniform(-jitter, jitter)
                    z += rng.uniform(-jitter, jitter)
                    if math.hypot(x, y) <= R_COL - d / 2 and z >= d / 2 and len(beads) < n:
                        beads.append((x, y, z, d / 2))
        k += 1
    return beads


def place_fines(beads, n, d, seed):
    rng = random.Random(seed)
    ztop = max(b[2] for b in beads)
    cell = 2 * max(b[3] for b in beads)
    grid = {}
    for (x, y, z, r) in beads:
        grid.setdefault((math.floor(x / cell), math.floor(y / cell), math.floor(z / cell)), []).append((x, y, z, r))
    fines, near = [], {}
    r = d / 2
    while len(fines) < n:
        rr = (R_COL - r) * math.sqrt(rng.random())
        t = 2 * math.pi * rng.random()
        p = (rr * math.cos(t), rr * math.sin(t), r + (ztop - r) * rng.random())
        kx, ky, kz = (math.floor(c / cell) for c in p)
        clash = any((p[0] - x) ** 2 + (p[1] - y) ** 2 + (p[2] - z) ** 2 < (r + s) ** 2
                    for i in (kx - 1, kx, kx + 1) for j in (ky - 1, ky, ky + 1) for k in (kz - 1, kz, kz + 1)
                    for (x, y, z, s) in grid.get((i, j, k), ()))
        key = (math.floor(p[0] / (4 * r)), math.floor(p[1] / (4 * r)), math.floor(p[2] / (4 * r)))
        clash = clash or any((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 + (p[2] - q[2]) ** 2 < (2 * r) ** 2
                             for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1)
                             for q in near.get((key[0] + i, key[1] + j, key[2] + k), ()))
        if not clash:
            fines.append(p)
            near.setdefault(key, []).append(p)
    return fines


def data_file(path, atoms, ztop):
    lines = ["LIGGGHTS data file (bench/liggghts/static_bed_cost.py)", "", "%d atoms" % len(atoms), "4 atom types", "",
             "%.6f %.6f xlo xhi" % (-R_COL - 0.001, R_COL + 0.001), "%.6f %.6f ylo yhi" % (-R_COL - 0.001, R_COL + 0.001),
             "%.6f %.6f zlo zhi" % (-0.001, ztop + 0.01), "", "Atoms", ""]
    lines += ["%d %d %.10g %g %.10g %.10g %.10g" % (k + 1, t, dia, rho, x, y, z)
              for k, (t, dia, rho, x, y, z) in enumerate(atoms)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


INPUT = """atom_style      granular
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si
read_data       {data}
neighbor        {skin} bin
neigh_modify    delay 0 every 10 check yes
fix             kn all property/global kn peratomtypepair 4 {kn}
fix             cor all property/global coefficientRestitution peratomtypepair 4 {e}
fix             mu all property/global coefficientFriction peratomtypepair 4 {mu}
pair_style      gran model voigt tangential history
pair_coeff      * *
timestep        {dt}
group           bed type 1
group           fines type 4
atom_modify     first fines
{bedfix}
fix             walls fines wall/gran model voigt tangential history primitive type 4 zcylinder {rwall} 0 0
fix             floor fines wall/gran model voigt tangential history primitive type 4 zplane 0
fix             gravity fines gravity 9.81 vector 0 0 -1
fix             integrate fines nve/sphere
variable        vx atom 0.5*sin(PI*(id%97)/48.5)*cos(2*PI*(id%89)/89)
variable        vy atom 0.5*sin(PI*(id%97)/48.5)*sin(2*PI*(id%89)/89)
variable        vz atom 0.5*cos(PI*(id%97)/48.5)
velocity        fines set v_vx v_vy v_vz
run             {steps}
"""


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--fines", type=int, default=5000)
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--repeat", type=int, default=2)
    p.add_argument("--keep", action="store_true", help="keep the runs' folder (printed)")
    p.add_argument("--skin", type=float, default=0.001,
                   help="LIGGGHTS' neighbour skin [m] (the packed-bed cases': 0.001); the static bed's candidate "
                        "beads lie within it too")
    a = p.parse_args()
    exe = os.environ.get("LIGGGHTS_BEDFLOW", os.path.join(HERE, "..", "..", "platforms", "bin", "liggghts-bedflow"))
    work = tempfile.mkdtemp()
    times = {}
    try:
        for case, nbeads in BEDS.items():
            c = packedbed.CASES[case]
            kf, dt = packedbed.fines_contact(c, 1e-4)
            beads = lattice_bed(nbeads, c["D"], 1)
            fines = place_fines(beads, a.fines, c["d"], 2)
            ztop = max(b[2] + b[3] for b in beads)
            bead_atoms = [(1, 2 * r, c["rhoD"], x, y, z) for (x, y, z, r) in beads]
            fine_atoms = [(4, c["d"], c["rhod"], x, y, z) for (x, y, z) in fines]
            folder = os.path.join(work, case)
            os.makedirs(folder)
            data_file(os.path.join(folder, "frozen.data"), fine_atoms + bead_atoms, ztop)
            data_file(os.path.join(folder, "fines.data"), fine_atoms, ztop)
            data_file(os.path.join(folder, "bed.data"), bead_atoms, ztop)
            for bed in ("frozen", "static"):
                text = INPUT.format(
                    data="frozen.data" if bed == "frozen" else "fines.data",
                    kn=" ".join([repr(kf)] * 16), e=" ".join(["0.5"] * 16), mu=" ".join(["0.7"] * 16),
                    dt=repr(dt), rwall=R_COL, steps=a.steps, skin=repr(a.skin),
                    bedfix="fix bed bed bedflow/frozen" if bed == "frozen" else
                    "fix bed fines bedflow/staticbed file bed.data model voigt tangential history")
                with open(os.path.join(folder, "in.%s" % bed), "w") as f:
                    f.write(text)
                best = None
                for _ in range(a.repeat):
                    subprocess.run([exe, "-in", "in.%s" % bed, "-log", "log.%s" % bed, "-screen", "/dev/null"],
                                   cwd=folder, check=True)
                    log = open(os.path.join(folder, "log.%s" % bed)).read()
                    loops = re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", log)
                    t = float(loops[-1][0]) / int(loops[-1][1]) * 1e6
                    best = t if best is None else min(best, t)
                times[(case, bed)] = best
                print("static_bed_cost %s %s: beads=%d fines=%d steps=%d dt=%.3g us_per_step=%.1f"
                      % (case, bed, nbeads, a.fines, a.steps, dt, best), flush=True)
    finally:
        if a.keep:
            print("runs kept in", work)
        else:
            shutil.rmtree(work, ignore_errors=True)
    for bed in ("frozen", "static"):
        print("static_bed_cost ratio case1/case2 %s: %.2f%s" % (
            bed, times[("case1", bed)] / times[("case2", bed)], " (goal <= 1.3)" if bed == "static" else ""))
    for case in BEDS:
        print("static_bed_cost speedup frozen/static %s: %.2f" % (case, times[(case, "frozen")] / times[(case, "static")]))


if __name__ == "__main__":
    main()

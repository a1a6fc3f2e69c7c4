#!/usr/bin/python3
"""The blockage detector's test scene: fines blown up into a poured bed.

  blockage.py bed                  bed/: the pour's inputs (in.pour from template/)
  blockage.py make RUN RATIO [smoke]  runs/RUN from template/ and the poured bed,
                                   with fines of RATIO x the bed beads' diameter
                                   (smoke: 5 ms)
  blockage.py results RUN          runs/RUN/postProcessing/pressureDrop.csv,
                                   fines.csv; setup.env, geometry.in and the bed's
                                   porosity for ../detector.py
  blockage.py check RUN EXPECTED   the detector's verdict on RUN is EXPECTED
                                   (blocks | passes); exit 1 if not

Scene (z up): a box 24 x 24 mm, 80 mm tall, slip side walls for the gas
(planes for the DEM), gas at 1.5 m/s from the bottom, 4 mm cells. The bed:
3 mm glass beads (2500 kg/m3) poured onto a grid at z = 16 mm and cut at
46 mm (ten bead diameters), frozen. Fines (1369 kg/m3, e 0.5, mu 0.7 as in
the study's decks) enter just below the bed at 2 m/s upwards, 25,000 per
second for the whole 0.12 s. Two settings:
  - d_p/D_p = 0.2 (0.6 mm): above the 0.155 D_p window of a tetrahedral
    pore, so it is strained in the first layers: it surely blocks;
  - d_p/D_p = 0.06 (0.18 mm): below every window of the packing and below
    the gas's speed: it surely passes.
Sections for the detector: P1 z 16-26 mm, P2 26-36, P3 36-46 (the bed's
thirds; areas 2-4 the same, area 1 below the bed, area 5 above it).
Python 3 standard library only.
"""
import csv
import math
import os
import pathlib
import random
import sys

here = pathlib.Path(__file__).resolve().parent
root = pathlib.Path(os.environ["BEDFLOW_DIR"]) if "BEDFLOW_DIR" in os.environ else here.parents[2]
sys.path.insert(0, str(root / "bin" / "tools"))
sys.path.insert(0, str(root / "tutorials" / "packedBed"))
from caseTemplate import box_block_mesh, instantiate  # noqa: E402
from packedbed import contact_time, read_dump, read_of_table  # noqa: E402

HALF, Z_TOP, DX = 0.012, 0.080, 0.004          # box half width, height, cell [m]
Z_BED0, Z_BED1 = 0.016, 0.046                  # the bed's grid and top [m]
D_BED, RHO_BED = 0.003, 2500.0
RHO_FINE, UF, V_INJECT, IMPACT = 1369.0, 1.5, 2.0, 2.5
RATE, INJECT_STOP, END, CFD_DT = 25000.0, 0.115, 0.12, 1e-4
AREAS = [0.0, Z_BED0, 0.026, 0.036, Z_BED1, Z_TOP]
TAPS = [Z_BED0, 0.026, 0.036, Z_BED1]


def contact(d, rho, v=IMPACT, overlap=0.05, steps=21):
    """Spring K [N/m] for a peak overlap of `overlap` d at impact speed v
    against a fixed partner (reduced mass m), and the DEM step that
    resolves the fine-fine contact (m/2) in `steps` steps, as a whole
    fraction of the CFD step."""
    m = rho * math.pi / 6 * d ** 3
    K = 1.2 * m * v * v / (overlap * d) ** 2
    K = float(f"{K:.2g}")
    tc = contact_time(m / 2, K)
    n = math.ceil(CFD_DT / (tc / steps))
    return K, n


def bed():
    dst = here / "bed"
    dst.mkdir(exist_ok=True)
    vol = (2 * HALF) ** 2 * (Z_BED1 - Z_BED0)
    n = math.ceil(1.15 * 0.6 * vol / (math.pi / 6 * D_BED ** 3))
    subs = {"@HALF@": f"{HALF:g}", "@Z_TOP@": f"{Z_TOP:g}", "@Z_BED0@": f"{Z_BED0:g}",
            "@HALF_BOX@": f"{HALF + 0.002:g}", "@Z_TOP_BOX@": f"{Z_TOP + 0.01:g}",
            "@Z_BED1@": f"{Z_BED1:g}", "@D_BED@": f"{D_BED:g}", "@RHO_BED@": f"{RHO_BED:g}",
            "@K_POUR@": "5000", "@DT_POUR@": "9e-6", "@SKIN_POUR@": "0.001",
            "@FEED_POUR@": f"{HALF - D_BED / 2 - 1e-4:.6g}", "@Z_BED0_FEED@": "0.05",
            "@Z_TOP_FEED@": f"{Z_TOP - D_BED:.6g}", "@N_POUR_RATE@": f"{n / 0.2:.6g}",
            "@POUR_STOP@": "0.2", "@POUR_STEPS@": "50000"}
    text = (here / "template" / "in.pour").read_text()
    for k, v in subs.items():
        text = text.replace(k, v)
    (dst / "in.pour").write_text(text)
    print(f"bed: {n} beads of {D_BED * 1000:g} mm to pour into z {Z_BED0}-{Z_BED1} m")


def bed_beads():
    """The poured bed's beads (x, y, z, radius) from bed/bed.dump."""
    return [b[1:] for b in read_dump(here / "bed" / "bed.dump")]


def porosity(beads, z0, z1, samples=40000, seed=3):
    rng = random.Random(seed)
    solid = 0
    for _ in range(samples):
        p = (rng.uniform(-HALF, HALF), rng.uniform(-HALF, HALF), rng.uniform(z0, z1))
        if any((p[0] - x) ** 2 + (p[1] - y) ** 2 + (p[2] - z) ** 2 < r * r
               for (x, y, z, r) in beads if abs(p[2] - z) < r):
            solid += 1
    return 1 - solid / samples


def make(run, ratio, mode="quick"):
    ratio = float(ratio)
    end = END if mode != "smoke" else 0.005
    d = ratio * D_BED
    K, n = contact(d, RHO_FINE)
    beads = bed_beads()
    subs = {"@UF@": f"{UF:g}", "@END_TIME@": f"{end:g}", "@CFD_DT@": f"{CFD_DT:g}", "@N_DEM@": str(n),
            "@DEM_DT@": f"{CFD_DT / n:.12g}", "@WRITE@": "0.01" if mode != "smoke" else "0.005", "@SAMPLE@": "1",
            "@TAP0@": f"{TAPS[0]:g}", "@TAP1@": f"{TAPS[1]:g}", "@TAP2@": f"{TAPS[2]:g}", "@TAP3@": f"{TAPS[3]:g}",
            "@SKIN@": f"{max(2 * d, 0.0004):.6g}", "@K_BED@": f"{K:g}", "@K_FINE@": f"{K:g}",
            "@HALF@": f"{HALF:g}", "@FEED@": f"{HALF - d:.6g}", "@FEED_Z0@": "0.011", "@FEED_Z1@": "0.015",
            "@RHO_FINE@": f"{RHO_FINE:g}", "@RATE@": f"{RATE:g}", "@D_FINE@": f"{d:.6g}",
            "@V_INJECT@": f"{V_INJECT:g}", "@INJECT_STOP@": f"{INJECT_STOP:g}", "@IMPACT@": f"{IMPACT:g}",
            "@Z_BED0@": f"{Z_BED0:g}", "@Z_BED1@": f"{Z_BED1:g}", "@Z_TOP@": f"{Z_TOP:g}",
            "@EVERY@": str(10 * n)}
    dst = here / "runs" / run
    instantiate(here / "template", dst, subs)
    (dst / "in.pour").unlink()
    header = (here / "template" / "system" / "controlDict").read_text().split("application")[0]
    nxy, nz = round(2 * HALF / DX), round(Z_TOP / DX)
    (dst / "system" / "blockMeshDict").write_text(box_block_mesh(
        header.replace("controlDict", "blockMeshDict"), (-HALF, -HALF, 0), (HALF, HALF, Z_TOP), (nxy, nxy, nz),
        ("inlet", "patch"), ("outlet", "patch"), ("sides", "patch"),
        f"The box: {nxy} x {nxy} x {nz} cubic cells of {DX * 1000:g} mm"))
    (dst / "constant" / "bed.csv").write_text(
        "x,y,z,d\n" + "".join(f"{x:.10g},{y:.10g},{z:.10g},{2 * r:.10g}\n" for (x, y, z, r) in beads))
    lines = ["LIGGGHTS data file: the frozen bed (blockage.py make)", "", f"{len(beads)} atoms", "3 atom types", "",
             # the box reaches past the side walls and the outlet plane: a fine
             # is never lost through a box face unseen (the outlet deletes and
             # counts it; LIGGGHTS would drop it silently once the outlet fix
             # resets the atom count)
             f"-{HALF + 0.002:g} {HALF + 0.002:g} xlo xhi", f"-{HALF + 0.002:g} {HALF + 0.002:g} ylo yhi",
             f"-0.002 {Z_TOP + 0.01:g} zlo zhi", "", "Atoms", ""]
    lines += [f"{k + 1} 1 {2 * r:.10g} {RHO_BED:g} {x:.10g} {y:.10g} {z:.10g}" for k, (x, y, z, r) in enumerate(beads)]
    (dst / "bed.data").write_text("\n".join(lines) + "\n")
    (dst / "geometry.in").write_text(
        "# numbers of this run for ../../../detector.py (blockage.py make)\n"
        f"variable        dFine equal {d:.6g}\nvariable        dAlu equal {D_BED:g}\n"
        f"variable        zBed equal {Z_BED1:g}\nvariable        rhoFine equal {RHO_FINE:g}\n")
    (dst / "setup.env").write_text(f'CASE="blockage/{run} (d_p/D_p = {ratio:g})"\n'
                                   f'AREAS="{" ".join(f"{z:g}" for z in AREAS)}"\n'
                                   f'TAPS="{" ".join(f"{z:g}" for z in TAPS)}"\n')
    (dst / "postProcessing").mkdir(exist_ok=True)
    print(f"{run}: fines {d * 1000:g} mm (d_p/D_p {ratio:g}), K {K:g} N/m, {n} DEM steps of "
          f"{CFD_DT / n:.4g} s per CFD step, {len(beads)} bed beads")


def results(run):
    dst = here / "runs" / run
    pp = dst / "postProcessing"
    taps = []
    for k in range(4):
        folder = pp / f"tap{k}"
        times = sorted(folder.iterdir(), key=lambda p: float(p.name))
        taps.append(read_of_table(times[0] / "surfaceFieldValue.dat"))
    n = min(len(t) for t in taps)
    out = ["time,P1_mean,P2_mean,P3_mean"]
    for i in range(n):
        out.append(f"{taps[0][i][0]:.6g}," + ",".join(f"{1.2 * (taps[k][i][1] - taps[k + 1][i][1]):.6g}" for k in range(3)))
    (pp / "pressureDrop.csv").write_text("\n".join(out) + "\n")
    mb = list(csv.DictReader((pp / "massbalance.raw.csv").open()))
    key = lambda r, name: next(v for k, v in r.items() if k.startswith(name))
    out = ["time,injected,inBed,escaped,present"]
    for r in mb:
        out.append(f"{float(key(r, 'time')):.6g},{key(r, 'injectedCount')},{key(r, 'inBedCount')},"
                   f"{key(r, 'escapedCount')},{int(key(r, 'presentCount')) - int(key(r, 'inBedCount'))}")
    (pp / "fines.csv").write_text("\n".join(out) + "\n")
    beads = bed_beads()
    eps = porosity(beads, Z_BED0 + D_BED, Z_BED1 - D_BED)
    (dst / "constant" / "porosity.csv").write_text(f"layer,z0,z1,porosity\nalumina,{Z_BED0 + D_BED:g},"
                                                    f"{Z_BED1 - D_BED:g},{eps:.4f}\n")
    last = out[-1].split(",")
    print(f"{run}: bed porosity {eps:.4f} (z {Z_BED0 + D_BED:g}-{Z_BED1 - D_BED:g}); at t = {last[0]} s: "
          f"{last[1]} fines injected = {last[2]} in the bed + {last[3]} escaped + {last[4]} elsewhere")
    if int(last[1]) != int(last[2]) + int(last[3]) + int(last[4]):
        sys.exit(f"{run}: the fines' mass balance does not close")


def check(run, expected):
    sys.path.insert(0, str(root / "tutorials" / "packedBed"))
    from detector import detect
    r = detect(here / "runs" / run)
    if r is None:
        sys.exit(f"check {run}: the detector found no outputs")
    got = "blocks" if r["blocks"] else "passes"
    print(f"check {run}: the detector says {got}, expected {expected}: {'ok' if got == expected else 'FAIL'}")
    return 0 if got == expected else 1


if __name__ == "__main__":
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "bed":
        bed()
    elif cmd == "make" and len(sys.argv) in (4, 5):
        make(*sys.argv[2:])
    elif cmd == "results" and len(sys.argv) == 3:
        results(sys.argv[2])
    elif cmd == "check" and len(sys.argv) == 4 and sys.argv[3] in ("blocks", "passes"):
        sys.exit(check(sys.argv[2], sys.argv[3]))
    else:
        sys.exit(__doc__)

#!/usr/bin/python3
"""bench/peer helpers: particles for both codes, errors against the analytic
references, the table. Called by bench/peer/run-bench.

  peer.py ergun-bed <dpmCase>               lattice bed as DPMFoam positions
  peer.py settling-beads <dpmCase> <bedflowCase>
                                            suspension lattice for both codes
  peer.py ergun <case>                      dp/dz from the probes vs Ergun
  peer.py settling-bedflow <case>           mean bead velocity (settling.dat)
  peer.py settling-dpm <case>               the same from DPMFoam's writes
  peer.py dpm-displacement <case>           largest bead displacement [m]
  peer.py table <results.csv> <out.md>      markdown table with time ratios

Each error command prints one line "error <value %> sim <v> ref <v> [...]".
"""
import math
import pathlib
import re
import sys

# --- fixed bed (tutorials/validation/fixedBedErgun): 4.48 mm beads on a
# simple-cubic lattice, one per cell, 10 x 10 x 20 layers (z 0.0448-0.1344),
# air at 0.88 m/s superficial velocity
ERGUN = dict(rho=1.2, mu=1.8e-5, d=4.48e-3, U=0.88, z1=0.0672, z2=0.1120)

# --- hindered settling (tutorials/validation/hinderedSettling): glass beads
# of 0.2 mm, density 2500, in water, box 4 x 4 x 20 mm periodic sideways.
# The tutorial's lattice (sc 0.34729 mm) puts 12 beads across a 4 mm periodic
# side, so the first and last beads of a row are 0.18 mm apart across the
# periodic boundary: they overlap by 10 % of d at t = 0, and the lattice's
# solid fraction is 0.1086, not 0.10. Here both codes get one lattice that is
# periodic: 11 x 11 beads across (spacing 4/11 mm), layers 0.31678 mm apart
# from z = 2 mm, so that the solid fraction is 0.1000 exactly, and no bead
# touches another.
SETTLING = dict(rho_f=1000.0, mu=1e-3, g=9.81, rho_p=2500.0, d=2e-4,
                box=4e-3, n_side=11, z0=2e-3, z_top=14e-3, phi=0.10,
                z_lo=0.005, z_hi=0.009, t_lo=0.06, t_hi=0.16)


def foam_vector_field(path, points, name):
    with open(path, "w") as f:
        f.write("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                f"    class       vectorField;\n    object      {name};\n}}\n\n"
                f"{len(points)}\n(\n")
        for p in points:
            f.write("(%.10g %.10g %.10g)\n" % p)
        f.write(")\n")


def ergun_bed(dpm_case):
    d = ERGUN["d"]
    pts = [((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d)
           for k in range(10, 30) for j in range(10) for i in range(10)]
    foam_vector_field(pathlib.Path(dpm_case) / "constant/kinematicCloudPositions", pts,
                      "kinematicCloudPositions")
    print(f"{len(pts)} beads")


def settling_lattice():
    s = SETTLING
    vp = math.pi / 6 * s["d"] ** 3
    ax = s["box"] / s["n_side"]
    az = vp / (s["phi"] * ax * ax)
    nz = int((s["z_top"] - s["z0"]) / az)
    pts = [(s["z0"] + (k + 0.5) * az, (j + 0.5) * ax, (i + 0.5) * ax)
           for k in range(nz) for j in range(s["n_side"]) for i in range(s["n_side"])]
    return [(x, y, z) for z, y, x in pts], ax, az


def settling_beads(dpm_case, bedflow_case):
    pts, ax, az = settling_lattice()
    foam_vector_field(pathlib.Path(dpm_case) / "constant/kinematicCloudPositions", pts,
                      "kinematicCloudPositions")
    with open(pathlib.Path(bedflow_case) / "beads.liggghts", "w") as f:
        f.write(f"# {len(pts)} beads written by bench/peer/peer.py: the lattice of the peer bench\n")
        for p in pts:
            f.write("create_atoms 1 single %.10g %.10g %.10g units box\n" % p)
    print(f"{len(pts)} beads, spacing {ax*1e3:.5f} mm across, {az*1e3:.5f} mm up, "
          f"solid fraction {math.pi/6*SETTLING['d']**3/(ax*ax*az):.5f}")


def richardson_zaki():
    """v = v_t eps^n (Richardson & Zaki 1954), v_t from Schiller-Naumann with
    buoyancy, n = 4.4 Re_t^-0.1 (1 < Re_t < 500); as checkRichardsonZaki."""
    s = SETTLING
    v = 0.02
    for _ in range(300):
        re = s["rho_f"] * v * s["d"] / s["mu"]
        cd = 24 / re * (1 + 0.15 * re ** 0.687)
        v *= ((s["rho_p"] - s["rho_f"]) * math.pi / 6 * s["d"] ** 3 * s["g"]
              / (0.5 * cd * s["rho_f"] * math.pi * s["d"] ** 2 / 4 * v * v)) ** 0.3
    re_t = s["rho_f"] * v * s["d"] / s["mu"]
    n = 4.4 * re_t ** -0.1
    eps = 1 - s["phi"]
    return v * eps ** n, v, n, eps


def report(sim, ref, extra=""):
    print(f"error {100 * (sim - ref) / ref:+.3f} sim {sim:.6g} ref {ref:.6g} {extra}".rstrip())


def ergun(case):
    e = ERGUN
    eps = 1 - math.pi / 6          # the lattice bed, one bead per cell: exact
    rows = [l.split() for l in sorted(pathlib.Path(case).glob("postProcessing/probes/*/p"))[-1]
            .read_text().splitlines() if l.strip() and not l.startswith("#")]
    p1, p2 = float(rows[-1][1]) * e["rho"], float(rows[-1][2]) * e["rho"]
    sim = (p1 - p2) / (e["z2"] - e["z1"])
    ref = (150 * e["mu"] * (1 - eps) ** 2 * e["U"] / (eps ** 3 * e["d"] ** 2)
           + 1.75 * e["rho"] * (1 - eps) * e["U"] ** 2 / (eps ** 3 * e["d"]))
    report(sim, ref, f"Pa/m t_end {float(rows[-1][0]):.6g}")


def mean_window(samples):
    s = SETTLING
    w = [v for t, v in samples if s["t_lo"] - 1e-9 <= t <= s["t_hi"] + 1e-9 and v == v]
    if len(w) < 5:
        sys.exit(f"peer.py: only {len(w)} samples in t = {s['t_lo']}-{s['t_hi']} s")
    return sum(w) / len(w), len(w)


def settling_bedflow(case):
    rows = [l.split() for l in (pathlib.Path(case) / "settling.dat").read_text().splitlines()
            if l and l[0].isdigit()]
    v, n = mean_window([(float(r[0]), -float(r[1])) for r in rows])
    report(v, richardson_zaki()[0], f"m/s samples {n}")


def read_lagrangian(path, width):
    """Values of an ASCII lagrangian field: 'N ( (a b c) ... )' or legacy
    positions '(x y z) celli'."""
    text = path.read_text()
    body = text[text.index("(", text.index("}")):]
    out = []
    for m in re.finditer(r"\(([-+0-9.eE]+) ([-+0-9.eE]+) ([-+0-9.eE]+)\)", body):
        out.append(tuple(float(x) for x in m.groups()))
    return out


def dpm_times(case):
    ts = []
    for d in pathlib.Path(case).iterdir():
        try:
            t = float(d.name)
        except ValueError:
            continue
        if (d / "lagrangian/kinematicCloud/positions").exists():
            ts.append((t, d))
    return sorted(ts)


def settling_dpm_samples(case):
    s = SETTLING
    samples = []
    for t, d in dpm_times(case):
        pos = read_lagrangian(d / "lagrangian/kinematicCloud/positions", 3)
        u = read_lagrangian(d / "lagrangian/kinematicCloud/U", 3)
        if len(pos) != len(u):
            sys.exit(f"peer.py: {d}: {len(pos)} positions but {len(u)} velocities")
        vz = [-uu[2] for p, uu in zip(pos, u) if s["z_lo"] < p[2] < s["z_hi"]]
        samples.append((t, sum(vz) / len(vz) if vz else float("nan")))
    return samples


def settling_dpm(case):
    v, n = mean_window(settling_dpm_samples(case))
    report(v, richardson_zaki()[0], f"m/s samples {n}")


def dpm_displacement(case):
    ts = dpm_times(case)
    first = read_lagrangian(ts[0][1] / "lagrangian/kinematicCloud/positions", 3)
    last = read_lagrangian(ts[-1][1] / "lagrangian/kinematicCloud/positions", 3)
    ergun_pts = [((i + 0.5) * ERGUN["d"], (j + 0.5) * ERGUN["d"], (k + 0.5) * ERGUN["d"])
                 for k in range(10, 30) for j in range(10) for i in range(10)]
    ref = ergun_pts if len(ergun_pts) == len(last) else first
    print(f"{max(math.dist(a, b) for a, b in zip(ref, last)):.3g}")


def table(csv, md):
    rows = [l.split(",") for l in pathlib.Path(csv).read_text().splitlines()[1:] if l]
    # columns: scene,code,setup,wall_s,sim_time_s,sim,ref,unit,error_pct
    base = {r[0]: float(r[3]) for r in rows if r[1] == "bedflow" and r[2] == "tutorial"}
    out = ["| scene | code | setup | wall time [s] | simulated time [s] | simulated | reference | error | wall time / bedflow's |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        ratio = float(r[3]) / base[r[0]] if r[0] in base and r[3] not in ("", "nan") else float("nan")
        out.append(f"| {r[0]} | {r[1]} | {r[2]} | {float(r[3]):.2f} | {r[4]} | {float(r[5]):.5g} {r[7]} | "
                   f"{float(r[6]):.5g} {r[7]} | {float(r[8]):+.2f} % | {ratio:.2f} |")
    pathlib.Path(md).write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    {"ergun-bed": ergun_bed, "settling-beads": settling_beads, "ergun": ergun,
     "settling-bedflow": settling_bedflow, "settling-dpm": settling_dpm,
     "dpm-displacement": dpm_displacement, "table": table}[cmd](*args)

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
  peer.py bedflow-script <in.liggghts> [noContacts]
                                            the tutorial's DEM script on these beads
  peer.py goldschmidt-solvers <fvSolution>  bedflow's case with the solver
                                            settings of DPMFoam's tutorial
  peer.py row <csv> <scene> <code> <setup> <times> <sim_time> <error line> <note>
                                            appends a result (median of times)
  peer.py dpm-project <log> <steps> <times> projects a short DPMFoam run
  peer.py table <results.csv> <out.md> [<stamp>]
                                            markdown table with time ratios,
                                            under the stamp line if given

Each error command prints one line "error <value %> sim <v> ref <v> [...]".
"""
import math
import os
import pathlib
import re
import sys

# --- fixed bed (tutorials/validation/fixedBedErgun): 4.48 mm beads on a
# simple-cubic lattice, one per cell, 10 x 10 x 20 layers (z 0.0448-0.1344),
# air at 0.88 m/s superficial velocity
ERGUN = dict(rho=1.2, mu=1.8e-5, d=4.48e-3, U=0.88, z1=0.0672, z2=0.1120)

# --- hindered settling (tutorials/validation/hinderedSettling): glass beads
# of 0.2 mm, density 2500, in water, box 4.16748 x 4.16748 x 20 mm periodic
# sideways (the tutorial's blockMeshDict and in.liggghts). The lattice is the
# tutorial's: simple cubic of spacing 4.16748/12 mm = 0.34729 mm, 12 beads
# across, so it closes across the periodic boundaries, from z = 2 mm; solid
# fraction 0.1000 and no bead touches another. The box side is read from the
# tutorial's blockMeshDict and checked against it, so the two cannot drift.
SETTLING = dict(rho_f=1000.0, mu=1e-3, g=9.81, rho_p=2500.0, d=2e-4,
                box=4.16748e-3, n_side=12, z0=2e-3, z_top=14e-3, phi=0.10,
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


def check_settling_box():
    bmd = pathlib.Path(__file__).resolve().parents[2] / "tutorials/validation/hinderedSettling/system/blockMeshDict"
    text = bmd.read_text()
    scale = float(re.search(r"^scale\s+([^;]+);", text, re.M).group(1))
    xs = [float(x) for x in re.findall(r"\(([-0-9.eE+]+) [-0-9.eE+]+ [-0-9.eE+]+\)", text)]
    side = (max(xs) - min(xs)) * scale
    if abs(side - SETTLING["box"]) > 1e-9:
        sys.exit(f"peer.py: {bmd}: box side {side:.8g} m, the peer bench's lattice is for "
                 f"{SETTLING['box']:.8g} m: update SETTLING in {__file__}")


def settling_beads(dpm_case, bedflow_case):
    check_settling_box()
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


def uniform_balance(reynolds_factor):
    """Lab-frame bead velocity of a uniform suspension in a closed box under
    the Gidaspow/Wen-Yu law, 0.75 C_D(f Re) rho_f u^2 / d alpha_f^-2.65 =
    g (rho_p - rho_f), v = alpha_f u (both forms of the equations give this
    balance). f = 1: bedflow's WenYu (C_D of the interstitial Re); f =
    alpha_f: OpenFOAM's WenYu/ErgunWenYu and Gidaspow (1994), C_D(alpha_f Re)."""
    s = SETTLING
    a = 1 - s["phi"]
    f = a if reynolds_factor == "alpha" else 1.0
    u = 0.02
    for _ in range(300):
        re = f * s["rho_f"] * u * s["d"] / s["mu"]
        cd = 24 / re * (1 + 0.15 * re ** 0.687)
        u = math.sqrt(s["g"] * (s["rho_p"] - s["rho_f"]) * s["d"] / (0.75 * cd * s["rho_f"]) * a ** 2.65)
    return a * u


MODELS = {"bedflow-Gidaspow": "one", "DPMFoam-ErgunWenYu": "alpha"}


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


def mean_window(samples, blocks=5):
    """Mean over t = 0.06-0.16 s, its sample count, and the standard error
    of the mean in % from <blocks> consecutive blocks (the samples are
    correlated in time, so the plain standard error would be too small)."""
    s = SETTLING
    w = [v for t, v in samples if s["t_lo"] - 1e-9 <= t <= s["t_hi"] + 1e-9 and v == v]
    if len(w) < 5:
        sys.exit(f"peer.py: only {len(w)} samples in t = {s['t_lo']}-{s['t_hi']} s")
    m = sum(w) / len(w)
    n = len(w) // blocks
    bm = [sum(w[i * n:(i + 1) * n]) / n for i in range(blocks)]
    se = math.sqrt(sum((b - m) ** 2 for b in bm) / (blocks - 1) / blocks)
    return m, len(w), 100 * se / abs(m)


def model_extra(sim, law):
    if law not in MODELS:
        return ""
    m = uniform_balance(MODELS[law])
    return f" model {m:.6g} model_error {100 * (sim - m) / m:+.3f}"


def settling_bedflow(case, law=""):
    rows = [l.split() for l in (pathlib.Path(case) / "settling.dat").read_text().splitlines()
            if l and l[0].isdigit()]
    v, n, se = mean_window([(float(r[0]), -float(r[1])) for r in rows])
    report(v, richardson_zaki()[0], f"m/s samples {n} se {se:.3f}" + model_extra(v, law))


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


def settling_dpm(case, law="DPMFoam-ErgunWenYu"):
    v, n, se = mean_window(settling_dpm_samples(case))
    report(v, richardson_zaki()[0], f"m/s samples {n} se {se:.3f}" + model_extra(v, law))


def dpm_displacement(case):
    ts = dpm_times(case)
    first = read_lagrangian(ts[0][1] / "lagrangian/kinematicCloud/positions", 3)
    last = read_lagrangian(ts[-1][1] / "lagrangian/kinematicCloud/positions", 3)
    ergun_pts = [((i + 0.5) * ERGUN["d"], (j + 0.5) * ERGUN["d"], (k + 0.5) * ERGUN["d"])
                 for k in range(10, 30) for j in range(10) for i in range(10)]
    ref = ergun_pts if len(ergun_pts) == len(last) else first
    print(f"{max(math.dist(a, b) for a, b in zip(ref, last)):.3g}")


def bedflow_script(path, variant=""):
    """The tutorial's in.liggghts with the bench's beads (beads.liggghts)
    instead of its lattice; variant noContacts: no bead-bead contacts."""
    s = pathlib.Path(path).read_text()
    t = re.sub(r"^lattice .*\n(region\s+suspension .*\n)?create_atoms\s+1 region suspension\n",
               "include         beads.liggghts\n", s, flags=re.M)
    if t == s:
        sys.exit(f"peer.py: {path}: the tutorial's lattice lines changed")
    if variant == "noContacts":
        t, n = re.subn(r"^pair_style .*\npair_coeff .*\n", "pair_style      none\n", t, flags=re.M)
        # LIGGGHTS sorts atoms with the pair cut-off: none without a pair style
        t, m = re.subn(r"^atom_modify\s+map array\s*$", "atom_modify     map array sort 0 0", t, flags=re.M)
        if not (n and m):
            sys.exit(f"peer.py: {path}: the tutorial's pair_style/atom_modify lines changed")
    pathlib.Path(path).write_text(t)


def goldschmidt_solvers(path):
    """One outer corrector; p 1e-6 (relTol 0.01, 0 final); U 1e-5 (relTol
    0.1, 0 final): the Goldschmidt tutorial's fvSolution."""
    s = pathlib.Path(path).read_text()
    s, n1 = re.subn(r"nOuterCorrectors\s+\d+;", "nOuterCorrectors 1;", s)
    s, n2 = re.subn(r"(\n    p\n    \{[^}]*?tolerance\s+)[0-9.eE+-]+;", r"\g<1>1e-6;", s)
    u = re.search(r'\n    "\(U\|UFinal\)"\n    \{[^}]*\}', s)
    if not (n1 and n2 and u):
        sys.exit(f"peer.py: {path}: not the fvSolution layout expected (p, \"(U|UFinal)\", PIMPLE)")
    block = re.sub(r"tolerance\s+[0-9.eE+-]+;", "tolerance       1e-5;", u.group(0))
    uu = re.sub(r"relTol\s+[0-9.eE+-]+;", "relTol          0.1;", block.replace('"(U|UFinal)"', "U"))
    uf = re.sub(r"relTol\s+[0-9.eE+-]+;", "relTol          0;", block.replace('"(U|UFinal)"', "UFinal"))
    pathlib.Path(path).write_text(s.replace(u.group(0), uu + uf))


def median(values):
    v = sorted(values)
    return v[(len(v) - 1) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])


def row(csv, scene, code, setup, times, sim_time, error_line, note):
    t = [tuple(float(x) for x in l.split()) for l in pathlib.Path(times).read_text().splitlines() if l.strip()]
    wall, cpu = median([a for a, _ in t]), median([b for _, b in t])
    e = error_line.split()
    if len(e) < 7 or e[0] != "error" or e[2] != "sim" or e[4] != "ref":
        sys.exit(f"peer.py row: cannot read the error line '{error_line}'")
    pct, sim, ref, unit = e[1], e[3], e[5], e[6]
    kv = dict(zip(e[7::2], e[8::2]))
    with open(csv, "a") as f:
        f.write(",".join([scene, code, setup.replace(",", ";"), f"{wall:.3f}", f"{cpu:.3f}", f"{float(sim_time):.6g}", sim, ref, unit, pct,
                          kv.get("model", ""), kv.get("model_error", ""), kv.get("se", ""),
                          note.replace(",", ";")]) + "\n")
    print(f"  {scene:<8} {code:<8} {setup:<40} wall {wall:8.2f} s  cpu {cpu:8.2f} s  error {float(pct):+8.3f} %"
          + (f" +- {float(kv['se']):.2f}" if "se" in kv else "")
          + (f"  (of {len(t)} runs: median)" if len(t) > 1 else ""))


def dpm_project(log, n_total, times):
    """Projects a DPMFoam run measured over its first steps to n_total steps:
    the first step (which builds the collision interaction lists) as
    measured, then the later steps' mean CPU time per step (ExecutionTime
    differences). Wall time scaled by the run's wall/CPU ratio. Rewrites
    <times> as one "wall cpu" line; prints steps and sub-cycles."""
    text = pathlib.Path(log).read_text()
    et = [float(x) for x in re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)]
    sub = [int(x) for x in re.findall(r"(\d+) move-collide subCycles", text)]
    if len(et) < 2:
        sys.exit(f"peer.py dpm-project: {log} has {len(et)} steps; need 2 or more")
    per_step = (et[-1] - et[0]) / (len(et) - 1)
    cpu = et[0] + (int(n_total) - 1) * per_step
    w, c = (float(x) for x in pathlib.Path(times).read_text().split()[:2])
    pathlib.Path(times).write_text(f"{cpu * w / c:.1f} {cpu:.1f}\n")
    print(f"{len(et)} steps measured ({w:.1f} s wall, {c:.1f} s CPU; first step {et[0]:.1f} s CPU, "
          f"then {per_step:.1f} s CPU per step; collision sub-cycles per step {'/'.join(map(str, sub))})")


def table(csv, md, stamp=""):
    """Markdown table; the time ratios are against the scene's first bedflow
    row (the tutorial's set-up, or for settling the same drag law as
    DPMFoam's). The stamp line (where the table comes from) goes on top.
    Written through a temporary file renamed over <md>, so that an
    interrupted run never leaves half a table."""
    rows = [l.split(",") for l in pathlib.Path(csv).read_text().splitlines()[1:] if l]
    base = {}
    for r in rows:
        if r[1] == "bedflow" and r[0] not in base:
            base[r[0]] = (float(r[3]), float(r[4]), r[2])
    out = ["| scene | code | setup | wall [s] | CPU [s] | simulated time [s] | simulated | reference | error "
           "| wall / bedflow | CPU / bedflow | error vs own drag law | note |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        w, c = float(r[3]), float(r[4])
        bw, bc, _ = base.get(r[0], (float("nan"),) * 2 + ("",))
        err = float(r[9])
        out.append(f"| {r[0]} | {r[1]} | {r[2]} | {w:.2f} | {c:.2f} | {r[5]} | "
                   + (f"{float(r[6]):.5g} {r[8]} | {float(r[7]):.5g} {r[8]} | {err:+.3f} %"
                      + (f" ± {float(r[12]):.2f}" if r[12] else "") + " | " if err == err
                      else f"not run | {float(r[7]) if r[7] != 'nan' else richardson_zaki()[0]:.5g} {r[8]} | not run | ")
                   + f"{w / bw:.2f} | {c / bc:.2f} | "
                   + (f"{float(r[11]):+.2f} % (of {float(r[10]):.5g})" if r[11] else "") + f" | {r[13]} |")
    out.append("")
    out.append("Ratios: this row's time over the scene's first bedflow row ("
               + "; ".join(f"{k}: {v[2]}" for k, v in base.items()) + "). Above 1: slower than bedflow. "
               "Error vs own drag law: against the uniform-suspension balance of the drag law the code "
               "implements (bench/peer/peer.py uniform_balance), which separates the numerics from the law. "
               "± : standard error of the time average (5 blocks of 20 ms), in percentage points.")
    out += [""] + equal_error(rows)
    if stamp:
        out = [stamp, ""] + out
    md = pathlib.Path(md)
    tmp = md.with_name(f".{md.name}.{os.getpid()}.tmp")
    try:
        tmp.write_text("\n".join(out) + "\n")
        os.replace(tmp, md)
    finally:
        tmp.unlink(missing_ok=True)
    print("\n".join(out))


def equal_error(rows):
    """Per scene: each code's cheapest run (CPU time) among those within the
    error level both codes reach, E = the larger of the two codes' smallest
    |error| (plus 0.01 percentage points for rounding), and the ratio."""
    out = ["| scene | error level E | bedflow: cheapest run within E | DPMFoam: cheapest run within E "
           "| DPMFoam CPU / bedflow CPU | goal (bedflow >= 3x faster) |",
           "|---|---|---|---|---|---|"]
    for scene in dict.fromkeys(r[0] for r in rows):
        runs = {c: [r for r in rows if r[0] == scene and r[1] == c and float(r[9]) == float(r[9])]
                for c in ("bedflow", "DPMFoam")}
        if not all(runs.values()):
            continue
        level = max(min(abs(float(r[9])) for r in v) for v in runs.values()) + 0.01
        best = {c: min((r for r in v if abs(float(r[9])) <= level), key=lambda r: float(r[4]))
                for c, v in runs.items()}
        b, d = best["bedflow"], best["DPMFoam"]
        ratio = float(d[4]) / float(b[4])
        def pm(r):
            return f" ± {float(r[12]):.2f}" if r[12] else ""
        out.append(f"| {scene} | {level:.2f} % | {b[2]}: {float(b[4]):.2f} s, {float(b[9]):+.3f} %{pm(b)} "
                   f"| {d[2]}: {float(d[4]):.2f} s, {float(d[9]):+.3f} %{pm(d)} | {ratio:.2f} "
                   f"| {'met' if ratio >= 3 else 'not met'} |")
    return out


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    {"ergun-bed": ergun_bed, "settling-beads": settling_beads, "ergun": ergun,
     "settling-bedflow": settling_bedflow, "settling-dpm": settling_dpm,
     "dpm-displacement": dpm_displacement, "goldschmidt-solvers": goldschmidt_solvers,
     "bedflow-script": bedflow_script, "dpm-project": dpm_project,
     "row": row, "table": table}[cmd](*args)

#!/usr/bin/python3
"""Mesh inputs and results of the orifice tutorials with gas.

  orifice.py setup MODE [H]    system/meshParameters, system/runParameters and
                               constant/triSurface/prism.stl for MODE
                               (smoke | quick | full; prism height H, default
                               0.070 m), and what the case does
                               not have of common/ (mesh, schemes, solvers,
                               air); prints what differs from the study
  orifice.py results           postProcessing/pressureDrop.csv (time,dp [Pa])
                               from the surfaceFieldValue outputs, the time to
                               steady state, the mesh's open areas
                               (postProcessing/orifice.csv) and the check
                               against the Borda-Carnot expansion loss
  orifice.py check             exit 1 if the results fail their checks
  orifice.py drops MODE        singleParticle: runs/NAME, one coupled case a
                               drop (positions A-F at e 0.92 in still air,
                               member 0 and perturbed members; F at e 0.95 in
                               still air and in the 1 m/s updraft)
  orifice.py passage           singleParticle: postProcessing/passage.csv,
                               passage_summary.csv, drops.csv, F_still.csv,
                               F_updraft.csv (trajectory, contact force) and
                               their prism pressure drops
  orifice.py arch MODE         multiParticle: runs/still and runs/updraft
  orifice.py plots CASE        PNG plots of the case's CSV files (gnuplot)
  orifice.py archResults       multiParticle: postProcessing/arch_still.csv,
                               arch_updraft.csv (counts and contact force vs
                               time) and arch.csv (arch formed, collapsed)

Geometry: three spheres of 0.025 m touching in a horizontal equilateral
triangle, centres at z = 0.035 m; the domain is the vertical prism whose
cross-section is the triangle of the centres (side 0.025 m, height
0.070 m). Python 3 standard library only.
"""
import csv
import math
import pathlib
import shutil
import sys
import xml.etree.ElementTree as ET

here = pathlib.Path.cwd()
COMMON = pathlib.Path(__file__).resolve().parent / "common"

SIDE, HEIGHT, Z_CENTRES, R_SPHERE = 0.025, 0.070, 0.035, 0.0125
RHO, MU = 1.205, 1.822e-5            # air (study's deck)
U_IN = 1.0                           # updraft at the bottom [m/s]
G = 9.81
A_PRISM = math.sqrt(3) / 4 * SIDE ** 2
# the orifice: the triangle less three 60-degree sectors of the spheres
A_GAP = A_PRISM - 0.5 * math.pi * R_SPHERE ** 2

MODES = {
    # base cell [m], refinement level at the spheres and in the orifice
    # region, end time [s], write interval [s]
    "smoke": dict(dx=0.001, sphereLevel=1, gapLevel=1, end=0.005, write=0.005),
    "quick": dict(dx=0.001, sphereLevel=1, gapLevel=1, end=0.06, write=0.03),
    "full": dict(dx=0.0005, sphereLevel=1, gapLevel=2, end=0.3, write=0.05),
}
# The laminar jet through the orifice sways, so the prism pressure drop
# swings by a few per cent: it is judged on means over windows of
# STEADY_WINDOW; steady from the first window after which every window's mean
# stays within STEADY_TOL of the last one's; the steady value is the mean
# over the last END_WINDOW of the run
STEADY_WINDOW, STEADY_TOL, END_WINDOW = 0.005, 0.02, 0.02


def copy_common(case):
    """The mesh, schemes, solvers and air of tutorials/orifice/common, into
    the case where it has none of its own (a case's own file wins)."""
    for src in COMMON.rglob("*"):
        dst = case / src.relative_to(COMMON)
        if src.is_file() and not dst.exists():
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(src, dst)


def setup(mode, height=HEIGHT):
    m = MODES[mode]
    copy_common(here)
    (here / "constant" / "triSurface").mkdir(parents=True, exist_ok=True)
    nx = round(0.027 / m["dx"])
    ny = round(0.024 / m["dx"])
    nz = round(height / m["dx"])
    (here / "system" / "meshParameters").write_text(
        "// written by orifice.py setup %s\n"
        "nx %d; ny %d; nz %d;\nzTop %.6g;\nsphereLevel %d;\ngapLevel %d;\n"
        % (mode, nx, ny, nz, height, m["sphereLevel"], m["gapLevel"]))
    (here / "system" / "runParameters").write_text(
        "// written by orifice.py setup %s\nendTime %g;\nwriteInterval %g;\n"
        "deltaT 1e-05;     // the first step; adjusted to maxCo\n"
        % (mode, m["end"], m["write"]))
    # beyond the box's bottom and top, so that it cuts only its sides
    write_prism_stl(here / "constant" / "triSurface" / "prism.stl", -0.01, height + 0.01,
                    caps=True, solid="sides")
    gapCell = m["dx"] / 2 ** m["gapLevel"]
    print(f"orifice ({mode}): cells of {m['dx'] * 1e3:g} mm, "
          f"{m['dx'] / 2 ** m['sphereLevel'] * 1e3:g} mm at the spheres, "
          f"{gapCell * 1e3:g} mm in the orifice "
          f"({2 * 0.0019352 / gapCell:.0f} cells across its inscribed circle); "
          f"{m['end']} s of gas")
    print("  differs from the study: the mesh is castellated (stair-stepped prism "
          "sides and spheres, areas below), laminar gas")


def write_prism_stl(path, z0, z1, caps, solid):
    """The prism's three side walls from z0 to z1 as an STL, outward normals;
    with caps also its bottom and top (a closed surface, for snappyHexMesh;
    LIGGGHTS takes the open one)."""
    v = [(0.0, 0.0), (SIDE, 0.0), (SIDE / 2, SIDE * math.sqrt(3) / 2)]
    facets = []
    for i in range(3):
        (x0, y0), (x1, y1) = v[i], v[(i + 1) % 3]
        n = (y1 - y0, -(x1 - x0), 0.0)
        a, b, c, d = (x0, y0, z0), (x1, y1, z0), (x1, y1, z1), (x0, y0, z1)
        facets += [(n, (a, b, c)), (n, (a, c, d))]
    if caps:
        facets.append(((0, 0, -1), tuple((x, y, z0) for x, y in reversed(v))))
        facets.append(((0, 0, 1), tuple((x, y, z1) for x, y in v)))
    with open(path, "w") as f:
        f.write(f"solid {solid}\n")
        for n, tri in facets:
            ln = math.sqrt(sum(c * c for c in n))
            f.write("  facet normal %g %g %g\n    outer loop\n" % tuple(c / ln for c in n))
            for p in tri:
                f.write("      vertex %.9g %.9g %.9g\n" % p)
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {solid}\n")


def mesh_height(case):
    """The prism's height, from the case's system/meshParameters."""
    for line in (case / "system" / "meshParameters").read_text().splitlines():
        if line.startswith("zTop"):
            return float(line.split()[1].rstrip(";"))
    sys.exit(f"orifice.py: no zTop in {case}/system/meshParameters")


def read_fo(name):
    """Time series of a surfaceFieldValue output (all restarts, in order)."""
    return read_fo_in(here, name)


def read_fo_in(case, name):
    rows = {}
    for d in sorted((case / "postProcessing" / name).glob("*"), key=lambda p: float(p.name)):
        for f in d.glob("*.dat"):
            for line in f.read_text().splitlines():
                if line.startswith("#") or not line.strip():
                    continue
                cols = line.replace("(", " ").replace(")", " ").split()
                if len(cols) > 1:
                    rows[float(cols[0])] = [float(c) for c in cols[1:]]
    return sorted(rows.items())


def window_means(series, width):
    """(window start, mean dp) over consecutive windows of the given width,
    from the end of the run backwards (the first, partial one dropped)."""
    tEnd = series[-1][0]
    out = []
    k = 0
    while tEnd - (k + 1) * width >= series[0][0]:
        t0, t1 = tEnd - (k + 1) * width, tEnd - k * width
        vals = [dp for t, dp in series if t0 < t <= t1]
        if vals:
            out.append((t0, sum(vals) / len(vals)))
        k += 1
    return out[::-1]


def steady_time(series):
    """Start of the first window after which all window means stay within
    STEADY_TOL of the last window's, or None if only the last one does."""
    means = window_means(series, STEADY_WINDOW)
    if len(means) < 2:
        return None
    last = means[-1][1]
    tSteady = None
    for t0, m in means:
        if abs(m - last) > STEADY_TOL * abs(last):
            tSteady = None
        elif tSteady is None:
            tSteady = t0
    return tSteady if tSteady is not None and tSteady < means[-1][0] else None


def read_vtp(path):
    """(area, u_z) of each face of a horizontal sampled plane (VTK XML
    PolyData, ascii, as the surfaces function object writes it)."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")

    def array(parent, name=None):
        for da in parent.iter("DataArray"):
            if name is None or da.get("Name") == name:
                return [float(v) for v in da.text.split()]
        sys.exit(f"orifice.py: no array {name} in {path}")
    pts = array(piece.find("Points"))
    conn = [int(v) for v in array(piece.find("Polys"), "connectivity")]
    offsets = [int(v) for v in array(piece.find("Polys"), "offsets")]
    U = array(piece.find("CellData"), "U")
    faces, start = [], 0
    for k, end in enumerate(offsets):
        xy = [(pts[3 * i], pts[3 * i + 1]) for i in conn[start:end]]
        start = end
        area = 0.5 * abs(sum(x0 * y1 - x1 * y0
                             for (x0, y0), (x1, y1) in zip(xy, xy[1:] + xy[:1])))
        faces.append((area, U[3 * k + 2]))
    return faces


def jet_coefficients():
    """Orifice area, mean velocity and the momentum and energy coefficients
    M = int u^2 dA / (A w^2), N = int u^3 dA / (A w^3) of the jet in the
    orifice plane, at the last write time."""
    planes = sorted((here / "postProcessing" / "gapPlane").glob("*/gap.vtp"),
                    key=lambda p: float(p.parent.name))
    if not planes:
        sys.exit("orifice.py results: no postProcessing/gapPlane/*/gap.vtp")
    faces = read_vtp(planes[-1])
    A = sum(a for a, u in faces)
    w = sum(a * u for a, u in faces) / A
    M = sum(a * u * u for a, u in faces) / (A * w * w)
    N = sum(a * u ** 3 for a, u in faces) / (A * w ** 3)
    return A, w, M, N


def results():
    pin, pout = dict(read_fo("inletP")), dict(read_fo("outletP"))
    times = sorted(set(pin) & set(pout))
    if not times:
        sys.exit("orifice.py results: no inletP/outletP output in postProcessing")
    # p is kinematic and holds the gas's hydrostatic part: the prism
    # pressure drop is what the flow adds to rho g H
    series = [(t, RHO * (pin[t][0] - pout[t][0]) - RHO * G * mesh_height(here)) for t in times]
    with open(here / "postProcessing" / "pressureDrop.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "dp"])
        for t, dp in series:
            w.writerow([f"{t:.8g}", f"{dp:.8g}"])

    qin, qout = read_fo("inletFlow"), read_fo("outletFlow")
    tEnd = series[-1][0]
    window = [dp for t, dp in series if t > tEnd - END_WINDOW]
    dpEnd = sum(window) / len(window)
    Qin = -qin[-1][1][0]
    Qout = qout[-1][1][0]
    aIn = Qin / U_IN
    aGap, uGap, M, N = jet_coefficients()
    swing = (max(window) - min(window)) / abs(dpEnd)
    # The jet leaving the orifice expands to the prism's section: a
    # momentum balance between the orifice plane (jet of mean speed w,
    # momentum and energy coefficients M, N) and a mixed-out section
    # downstream gives the loss (Borda-Carnot for a non-uniform jet,
    # Idelchik, Handbook of Hydraulic Resistance, ch. 4)
    #     dp = rho w^2 / 2 (N - 2 M a + a^2),  a = A_orifice / A_prism;
    # uniform jet: (1 - a)^2. The contraction upstream, the walls' friction
    # and the mixing left unfinished at the outlet add to it
    a = aGap / aIn
    dpExpansion = 0.5 * RHO * uGap ** 2 * (N - 2 * M * a + a * a)
    dpExact = 0.5 * RHO * (U_IN * A_PRISM / A_GAP) ** 2 * (1 - A_GAP / A_PRISM) ** 2
    tSteady = steady_time(series)
    Re = RHO * uGap * 2 * 0.0019352 / MU
    summary = dict(
        A_prism_exact=A_PRISM, A_prism_mesh=aIn, A_gap_exact=A_GAP, A_gap_mesh=aGap,
        Q_in=Qin, Q_out=Qout, dp_end=dpEnd, dp_swing_last=swing,
        t_steady=tSteady if tSteady is not None else float("nan"),
        jet_M=M, jet_N=N, dp_expansion=dpExpansion, dp_bordaCarnot_exact=dpExact,
        Re_gap=Re)
    with open(here / "postProcessing" / "orifice.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(summary))
        w.writerow([f"{v:.8g}" for v in summary.values()])
    print(f"orifice: prism area {aIn:.5g} m2 (exact {A_PRISM:.5g}), orifice area "
          f"{aGap:.5g} m2 (exact {A_GAP:.5g}; open share {aGap / aIn:.4f}, exact "
          f"{A_GAP / A_PRISM:.4f})")
    print(f"  flow in {Qin:.6g} m3/s, out {Qout:.6g} m3/s; orifice Reynolds number "
          f"{Re:.0f} (inscribed diameter)")
    print(f"  prism pressure drop, mean over the last {END_WINDOW:g} s: {dpEnd:.4g} Pa "
          f"(swing {100 * swing:.1f} % of it); steady ({STEADY_WINDOW * 1e3:g} ms means "
          f"within {100 * STEADY_TOL:g} %) from "
          + (f"{tSteady:.4g} s" if tSteady is not None else "- (not steady by the end)"))
    print(f"  expansion loss of the jet (Borda-Carnot, the jet's M = {M:.3f}, N = {N:.3f}): "
          f"{dpExpansion:.4g} Pa; a uniform jet through the exact orifice: {dpExact:.4g} Pa")


class Checklist:
    """Prints each check as ok or FAIL and remembers whether all passed."""

    def __init__(self):
        self.ok = True

    def need(self, cond, msg):
        print(("  ok    " if cond else "  FAIL  ") + msg)
        self.ok = self.ok and bool(cond)


def check():
    checks = Checklist()
    need = checks.need
    with open(here / "postProcessing" / "orifice.csv") as f:
        s = {k: float(v) for k, v in next(csv.DictReader(f)).items()}
    with open(here / "postProcessing" / "pressureDrop.csv") as f:
        header = next(csv.reader(f))
    need(header == ["time", "dp"], f"pressureDrop.csv header {header}")
    # incompressible: in = out to the pressure solver's tolerance (1e-7
    # on p, a few 1e-6 of the flow on the quick mesh)
    need(abs(s["Q_in"] - s["Q_out"]) <= 1e-5 * s["Q_in"],
         f"volume flow in {s['Q_in']:.8g} = out {s['Q_out']:.8g} m3/s within 1e-5")
    mode = (here / "system" / "runParameters").read_text().split()[5]
    need(abs(s["A_prism_mesh"] / s["A_prism_exact"] - 1) < 0.05,
         f"mesh prism area within 5 % of the exact ({s['A_prism_mesh'] / s['A_prism_exact']:.4f})")
    # The expansion loss is what the jet must lose at least; contraction,
    # friction and unfinished mixing add to it: the quick mesh measures
    # 1.33 times it. Allowed 1.0-1.6: below, energy would be created;
    # above, the losses upstream of the expansion would outweigh a third of
    # it, which the smooth converging inlet of the spheres does not give
    if mode == "smoke":
        print("  (smoke: the flow is not developed; its pressure drop is not checked)")
        return checks.ok
    r = s["dp_end"] / s["dp_expansion"]
    need(1.0 <= r <= 1.6, f"prism pressure drop {s['dp_end']:.4g} Pa / expansion loss "
         f"{s['dp_expansion']:.4g} Pa = {r:.3f} (allowed 1.0-1.6)")
    return checks.ok


# ---- singleParticle: one coupled run per drop --------------------------------
POSITIONS = {"A": (4.167, 4.333), "B": (5.83, 1.44), "C": (19.167, 1.44),
             "D": (20.835, 4.33), "E": (14.167, 15.877), "F": (10.835, 15.877)}
Z_DROP, SPREAD, SEED = 0.0675, 1e-4, 100   # as tutorials/orifice/dem
K_STUDY, DEM_DT = 100.0, 1e-6
Z_SENSORS = (0.0605, 0.0095)
DROPS = {
    # members per position A-F (e 0.92, still air), end time of a still-air
    # and of an updraft run [s], their CFD steps [s] (still air: the gas
    # moves at the fine's speed, Courant 0.2 at 1e-4 s; updraft: 12 m/s
    # through the orifice, 19 m/s at its peak: Courant 0.8 at 2e-5 s on
    # 0.5 mm cells). From F a fine bounces on sphere C for about 0.3 s
    # before it finds the orifice: 0.5 s. The full mode: more members and
    # half the CFD time step, on the quick mode's mesh (the Allruns say why).
    # The smoke mode drops member 0 from each position for 0.004 s (no fine
    # passes: passage.csv has their rows with passing_time empty)
    "smoke": dict(members=1, endStill=0.004, endUp=0.004, dtStill=1e-4, dtUp=2e-5),
    "quick": dict(members=2, endStill=0.5, endUp=0.3, dtStill=1e-4, dtUp=2e-5),
    "full": dict(members=10, endStill=0.5, endUp=0.3, dtStill=5e-5, dtUp=1e-5),
}


def drop_runs(mode):
    """The runs of a mode: name, position, member, e, updraft [m/s], end, dt."""
    d = DROPS[mode]
    runs = [dict(name=f"{pos}_e0.92_still_m{m}", position=pos, member=m, e=0.92,
                 updraft=0.0, end=d["endStill"], dt=d["dtStill"])
            for pos in POSITIONS for m in range(d["members"])]
    runs += [dict(name=f"F_e0.95_{kind}_m0", position="F", member=0, e=0.95,
                  updraft=u, end=d["endUp"] if u else d["endStill"],
                  dt=d["dtUp"] if u else d["dtStill"])
             for kind, u in (("still", 0.0), ("updraft", 1.0))]
    return runs


def drop_offsets(members):
    """The perturbations of x, y per (position, member): member 0 none,
    the others uniform within +-SPREAD, reproducible."""
    import random
    rng = random.Random(SEED)
    return {(pos, m): (0.0, 0.0) if m == 0 else (rng.uniform(-SPREAD, SPREAD), rng.uniform(-SPREAD, SPREAD))
            for pos in POSITIONS for m in range(max(members, 1))}


def make_run(name, dem_input, dem_vars, end, dt, updraft, info):
    """runs/NAME from this case (its mesh in constant/polyMesh): the case
    files, the DEM input and its variables (vars.in), the prism's DEM walls,
    system/runParameters; run.info holds INFO."""
    dst = here / "runs" / name
    if dst.exists():
        shutil.rmtree(dst)
    for sub in ("system", "constant"):
        shutil.copytree(here / sub, dst / sub)
    shutil.copytree(here / "0.orig", dst / "0")
    (dst / "postProcessing").mkdir()
    shutil.copy(here / "DEM" / dem_input, dst / dem_input)
    # the DEM's walls: 0.090 high (the study's 0.070 and its 0.020), open
    write_prism_stl(dst / "prism.stl", 0.0, 0.090, caps=False, solid="prism")
    (dst / "vars.in").write_text(f"# written by orifice.py: run {name}\n" + "".join(
        f"variable {k} {'string' if isinstance(v, str) else 'equal'} {v}\n" for k, v in dem_vars.items()))
    (dst / "system" / "runParameters").write_text(
        f"// written by orifice.py: run {name}\n"
        f"endTime {end:g};\ndeltaT {dt:g};\nwriteInterval {end:g};\nupdraft {updraft:g};\n")
    (dst / "run.info").write_text("".join(f"{k}={v}\n" for k, v in info.items()))


def make_drop_runs(mode):
    """runs/NAME for every run of the mode; prints the names, one a line."""
    offsets = drop_offsets(DROPS[mode]["members"])
    for r in drop_runs(mode):
        dx, dy = offsets[(r["position"], r["member"])]
        xmm, ymm = POSITIONS[r["position"]]
        make_run(r["name"], "in.single",
                 dict(K=K_STUDY, e=r["e"], dt=DEM_DT, advisorMode="warn",
                      x0=f"{xmm / 1000 + dx:.9g}", y0=f"{ymm / 1000 + dy:.9g}", z0=Z_DROP),
                 r["end"], r["dt"], r["updraft"], r)
        print(r["name"])


# ---- multiParticle: 30 fines, still air and updraft -------------------------
ARCH = {
    # end time of the still-air and the updraft run [s], CFD steps as DROPS
    "smoke": dict(endStill=0.005, endUp=0.002),
    "quick": dict(endStill=0.6, endUp=0.2),
    "full": dict(endStill=1.0, endUp=0.5),
}
# an arch: fines above the orifice, their count unchanged for ARCH_WINDOW
ARCH_WINDOW = 0.05


def make_arch_runs(mode):
    a, d = ARCH[mode], DROPS[mode]
    for name, u, end, dt in (("still", 0.0, a["endStill"], d["dtStill"]),
                             ("updraft", 1.0, a["endUp"], d["dtUp"])):
        make_run(name, "in.arch", dict(K=K_STUDY, e=0.95, dt=DEM_DT, advisorMode="warn"),
                 end, dt, u, dict(name=name, updraft=u, end=end, dt=dt))
        print(name)


def arch_events(rows):
    """(time an arch formed, time it collapsed) from (time, count above the
    orifice) rows: formed when fines above the orifice keep their number for
    ARCH_WINDOW, collapsed at the first later drop of the count."""
    formed = collapsed = None
    start = None
    for k, (t, n) in enumerate(rows):
        if formed is None:
            if n > 0 and k > 0 and n == rows[k - 1][1]:
                start = start if start is not None else rows[k - 1][0]
                if t - start >= ARCH_WINDOW:
                    formed = start
            else:
                start = None
        elif collapsed is None and n < rows[k - 1][1]:
            collapsed = t
    return formed, collapsed


def arch_results():
    out = here / "postProcessing"
    out.mkdir(exist_ok=True)
    summary = []
    runs = sorted((here / "runs").glob("*/run.info"))
    if not runs:
        sys.exit(f"orifice.py archResults: no runs in {here / 'runs'} (orifice.py arch makes them)")
    for run in runs:
        run = run.parent
        missing = [f for f in ("count.csv", "above.csv", "below.csv", "contactForce.csv")
                   if not (run / "postProcessing" / f).exists()]
        if missing:
            sys.exit(f"orifice.py archResults: run {run} has no postProcessing/{', '.join(missing)}"
                     " (did demPimpleFoam run there? see its log.demPimpleFoam)")
        count = read_csv_rows(run / "postProcessing" / "count.csv")
        above = read_csv_rows(run / "postProcessing" / "above.csv")
        below = read_csv_rows(run / "postProcessing" / "below.csv")
        force = {round(float(r["time[s]"]), 9): r for r in
                 read_csv_rows(run / "postProcessing" / "contactForce.csv")}
        rows = []
        with open(out / f"arch_{run.name}.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time", "injected", "in_prism", "above_orifice", "passed",
                        "contact_force", "contacts"])
            for c, a, b in zip(count, above, below):
                t = float(c["time[s]"])
                fc = force.get(round(t, 9), {})
                w.writerow([c["time[s]"], c["injectedCount"], c["inBedCount"], a["inBedCount"],
                            b["inBedCount"], fc.get("F[N]", ""), fc.get("contacts", "")])
                rows.append((t, int(a["inBedCount"])))
        formed, collapsed = arch_events(rows)
        last, passed = count[-1], below[-1]["inBedCount"]
        summary.append(dict(run=run.name, end=rows[-1][0], injected=last["injectedCount"],
                            in_prism=last["inBedCount"], above_orifice=rows[-1][1],
                            passed=passed,
                            arch_formed=f"{formed:.4f}" if formed is not None else "",
                            arch_collapsed=f"{collapsed:.4f}" if collapsed is not None else ""))
        print(f"{run.name}: at {rows[-1][0]:.3f} s {last['injectedCount']} injected, "
              f"{last['inBedCount']} in the prism, {rows[-1][1]} above the orifice, "
              f"{passed} passed (below the lower sensor); arch "
              + (f"formed at {formed:.3f} s" if formed is not None else "not formed")
              + (f", collapsed at {collapsed:.3f} s" if collapsed is not None else ""))
    with open(out / "arch.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(summary[0]))
        w.writeheader()
        w.writerows(summary)


def read_run_info(run):
    info = dict(line.split("=", 1) for line in (run / "run.info").read_text().split())
    for k in ("member",):
        info[k] = int(info[k])
    for k in ("e", "updraft", "end", "dt"):
        info[k] = float(info[k])
    return info


def read_csv_rows(path):
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    return list(csv.DictReader(lines))


def passage():
    """postProcessing/passage.csv (position,K,member,passing_time) of the
    still-air drops at e 0.92, passage_summary.csv per position, and per
    run of the F drops at e 0.95 postProcessing/F_<kind>.csv (trajectory:
    time,x,y,z,vz,speed,contact_force,cumulative_contact_force) with
    postProcessing/drops.csv, one row a run (residence time above the
    orifice, first contact, peak and time-integrated contact force, prism
    pressure drop at the end)."""
    out = here / "postProcessing"
    out.mkdir(exist_ok=True)
    runs = sorted((here / "runs").glob("*/run.info"))
    if not runs:
        sys.exit(f"orifice.py passage: no runs in {here / 'runs'} (orifice.py drops makes them)")
    rows, summary, drops = [], {}, []
    for info_path in runs:
        run = info_path.parent
        info = read_run_info(run)
        missing = [f for f in ("trajectory.csv", "contactForce.csv")
                   if not (run / "postProcessing" / f).exists()]
        if missing:
            sys.exit(f"orifice.py passage: run {run} has no postProcessing/{', '.join(missing)}"
                     " (did demPimpleFoam run there? see its log.demPimpleFoam)")
        sensors = read_csv_rows(run / "postProcessing" / "sensors.csv") \
            if (run / "postProcessing" / "sensors.csv").exists() else []
        tPass = float(sensors[0]["passing_time[s]"]) if sensors else None
        traj = read_csv_rows(run / "postProcessing" / "trajectory.csv")
        force = read_csv_rows(run / "postProcessing" / "contactForce.csv")
        if info["e"] == 0.92 and info["updraft"] == 0.0:
            rows.append((info["position"], f"{K_STUDY:g}", info["member"],
                         f"{tPass:.6f}" if tPass is not None else ""))
            summary.setdefault(info["position"], []).append((info["member"], tPass))
        # time above the orifice: until the fine's centre first drops
        # below the sphere-centre plane (its narrowest section)
        below = [float(r["time"]) for r in traj if float(r["z"]) < Z_CENTRES]
        tAbove = below[0] if below else None
        F = [(float(r["time[s]"]), float(r["F[N]"])) for r in force] or [(0.0, 0.0)]
        impulse, cumulative = 0.0, []
        for (t0, f0), (t1, f1) in zip([F[0]] + F[:-1], F):
            impulse += 0.5 * (f0 + f1) * (t1 - t0)
            cumulative.append(impulse)
        touching = [t for t, f in F if f > 0]
        pin, pout = dict(read_fo_in(run, "inletP")), dict(read_fo_in(run, "outletP"))
        times = sorted(set(pin) & set(pout))
        dp = [(t, RHO * (pin[t][0] - pout[t][0]) - RHO * G * mesh_height(run)) for t in times]
        if info["e"] == 0.95:
            kind = "updraft" if info["updraft"] else "still"
            fmap = {round(t, 9): (f, c) for (t, f), c in zip(F, cumulative)}
            with open(out / f"F_{kind}.csv", "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["time", "x", "y", "z", "vz", "speed", "contact_force",
                            "cumulative_contact_force"])
                for r in traj:
                    fc = fmap.get(round(float(r["time"]), 9), ("", ""))
                    w.writerow([r["time"], r["x"], r["y"], r["z"], r["vz"], r["speed"],
                                *[f"{v:.6g}" if v != "" else "" for v in fc]])
            with open(out / f"F_{kind}_pressureDrop.csv", "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["time", "dp"])
                for t, v in dp:
                    w.writerow([f"{t:.8g}", f"{v:.8g}"])
        drops.append(dict(
            run=run.name, position=info["position"], member=info["member"], e=info["e"],
            updraft=info["updraft"], end=info["end"],
            passing_time=f"{tPass:.6f}" if tPass is not None else "",
            time_above_orifice=f"{tAbove:.6f}" if tAbove is not None else "",
            first_contact=f"{touching[0]:.6f}" if touching else "",
            peak_contact_force=f"{max((f for t, f in F), default=0.0):.6g}",
            contact_impulse=f"{impulse:.6g}",
            dp_end=f"{dp[-1][1]:.6g}" if dp else ""))
    with open(out / "passage.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["position", "K", "member", "passing_time"])
        w.writerows(rows)
    with open(out / "passage_summary.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["position", "K", "drops", "passed", "member0_passing_time", "mean", "std"])
        for pos in POSITIONS:
            if pos not in summary:
                continue
            members = sorted(summary[pos])
            ts = [t for m, t in members if t is not None]
            t0 = dict(members).get(0)
            mean = sum(ts) / len(ts) if ts else float("nan")
            std = (math.sqrt(sum((t - mean) ** 2 for t in ts) / (len(ts) - 1))
                   if len(ts) > 1 else float("nan"))
            w.writerow([pos, f"{K_STUDY:g}", len(members), len(ts),
                        f"{t0:.6f}" if t0 is not None else "", f"{mean:.6f}", f"{std:.6f}"])
            print(f"position {pos}: {len(ts)}/{len(members)} drops passed; member 0 "
                  + (f"{t0:.4f} s" if t0 is not None else "-")
                  + f", mean {mean:.4f} s, spread (std) {std:.4f} s")
    if drops:
        with open(out / "drops.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(drops[0]))
            w.writeheader()
            w.writerows(drops)
        for d in drops:
            if d["e"] == 0.95:
                above = (f"{d['time_above_orifice']} s" if d["time_above_orifice"]
                         else f"all the run ({d['end']:g} s)")
                print(f"F, e 0.95, updraft {d['updraft']:g} m/s: above the orifice {above}, "
                      f"passing time {d['passing_time'] or '-'} s, "
                      f"contact impulse {d['contact_impulse']} N s, prism pressure drop at "
                      f"{d['end']:g} s {d['dp_end']} Pa")


def gnuplot(script, pngs):
    """Runs a gnuplot script (pngcairo) and names the PNGs it wrote."""
    import subprocess
    if not shutil.which("gnuplot"):
        sys.exit("orifice.py plots: gnuplot is not installed (etc/install-dependencies installs gnuplot-nox)")
    head = ('set terminal pngcairo size 900,560 font ",11" noenhanced\n'
            'set datafile separator ","\nset key outside right\nset grid\nset xlabel "time [s]"\n')
    r = subprocess.run(["gnuplot"], input=head + script, text=True, capture_output=True)
    if r.returncode != 0:
        sys.exit(f"orifice.py plots: gnuplot failed: {r.stderr.strip()}")
    print("plots: " + ", ".join(str(p) for p in pngs))


def plots(case):
    """PNG plots from the CSV files of singlePhase, singleParticle or
    multiParticle."""
    pp = here / "postProcessing"
    if case == "singlePhase":
        png = pp / "pressureDrop.png"
        gnuplot(f'set output "{png}"\nset title "prism pressure drop, air only, 1 m/s (from 1 ms: the start-up transient is off scale)"\n'
                f'set ylabel "dp [Pa]"\nset yrange [0:*]\n'
                f'plot "{pp / "pressureDrop.csv"}" using 1:($1 > 0.001 ? $2 : NaN) with lines lw 2 title "dp"\n', [png])
    elif case == "singleParticle":
        kinds = [k for k in ("still", "updraft") if (pp / f"F_{k}.csv").exists()]
        pngs = [pp / "F_height.png", pp / "F_speed.png", pp / "F_contact.png", pp / "F_pressureDrop.png"]
        def each(col):
            return ", ".join(f'"{pp / f"F_{k}.csv"}" using 1:{col} with lines lw 2 title "{k}"' for k in kinds)
        gnuplot(f'set output "{pngs[0]}"\nset title "fine dropped from F, e 0.95: height"\n'
                f'set ylabel "z [m]"\nset arrow from graph 0, first {Z_CENTRES} to graph 1, first {Z_CENTRES} nohead dt 2\n'
                f'plot {each(4)}\nunset arrow\n'
                f'set output "{pngs[1]}"\nset title "fine dropped from F, e 0.95: speed"\n'
                f'set ylabel "speed [m/s]"\nplot {each(6)}\n'
                f'set output "{pngs[2]}"\nset title "fine dropped from F, e 0.95: time integral of the contact force"\n'
                f'set ylabel "impulse [N s]"\nplot {each(8)}\n'
                f'set output "{pngs[3]}"\nset title "fine dropped from F, e 0.95: prism pressure drop"\n'
                f'set ylabel "dp [Pa]"\nplot '
                + ", ".join(f'"{pp / f"F_{k}_pressureDrop.csv"}" using 1:($1 > 0.001 ? $2 : NaN) with lines lw 2 title "{k}"'
                            for k in kinds) + "\n", pngs)
    elif case == "multiParticle":
        kinds = [k for k in ("still", "updraft") if (pp / f"arch_{k}.csv").exists()]
        pngs = [pp / "arch_counts.png", pp / "arch_contact.png"]
        lines = ", ".join(f'"{pp / f"arch_{k}.csv"}" using 1:4 with lines lw 2 title "{k}: above the orifice", '
                          f'"{pp / f"arch_{k}.csv"}" using 1:5 with lines dt 2 lw 2 title "{k}: passed"'
                          for k in kinds)
        gnuplot(f'set output "{pngs[0]}"\nset title "30 fines: above the orifice and passed"\n'
                f'set ylabel "fines"\nplot {lines}\n'
                f'set output "{pngs[1]}"\nset title "30 fines: contact force on the fines"\n'
                f'set ylabel "force [N]"\nplot '
                + ", ".join(f'"{pp / f"arch_{k}.csv"}" using 1:6 with lines lw 2 title "{k}"' for k in kinds)
                + "\n", pngs)
    else:
        sys.exit(f"orifice.py plots: unknown case '{case}'. Allowed: singlePhase, singleParticle, multiParticle")


def check_coupled(case):
    """The outputs of a finished singleParticle or multiParticle run: every
    file the tutorial promises, with its header, and a row per run or per
    written step where one is due. Exit status 1 when one is wrong."""
    out = here / "postProcessing"
    dirs = [r.parent for r in sorted((here / "runs").glob("*/run.info"))]
    runs = [read_run_info(d) for d in dirs] if case == "singleParticle" else [dict(name=d.name) for d in dirs]
    checks = Checklist()
    need = checks.need

    def table(name, header, rows_at_least=1, rows_exactly=None):
        f = out / name
        if not f.is_file():
            need(False, f"{name} missing")
            return []
        with open(f, newline="") as fh:
            r = list(csv.reader(fh))
        need(bool(r) and r[0] == header, f"{name} header {','.join(r[0]) if r else '(empty)'}"
             f" (expected {','.join(header)})")
        n = len(r) - 1
        if rows_exactly is not None:
            need(n == rows_exactly, f"{name}: {n} rows (expected {rows_exactly})")
        else:
            need(n >= rows_at_least, f"{name}: {n} rows (at least {rows_at_least})")
        return r[1:]

    print(f"orifice.py check {case}: {len(runs)} runs in runs/")
    if case == "singleParticle":
        still = [r for r in runs if r["e"] == 0.92 and r["updraft"] == 0.0]
        need(len(still) >= len(POSITIONS) and {r["position"] for r in still} == set(POSITIONS),
             f"still-air drops at e 0.92 from every position A-F ({len(still)} runs)")
        rows = table("passage.csv", ["position", "K", "member", "passing_time"], rows_exactly=len(still))
        need(all(row[3] == "" or float(row[3]) > 0 for row in rows), "passage.csv: passing times empty or > 0")
        table("passage_summary.csv", ["position", "K", "drops", "passed", "member0_passing_time", "mean", "std"],
              rows_exactly=len(POSITIONS))
        for kind in ("still", "updraft"):
            table(f"F_{kind}.csv", ["time", "x", "y", "z", "vz", "speed", "contact_force",
                                    "cumulative_contact_force"], rows_at_least=2)
            table(f"F_{kind}_pressureDrop.csv", ["time", "dp"])
        table("drops.csv", ["run", "position", "member", "e", "updraft", "end", "passing_time",
                            "time_above_orifice", "first_contact", "peak_contact_force",
                            "contact_impulse", "dp_end"], rows_exactly=len(runs))
    elif case == "multiParticle":
        for r in runs:
            table(f"arch_{r['name']}.csv", ["time", "injected", "in_prism", "above_orifice", "passed",
                                            "contact_force", "contacts"], rows_at_least=2)
        table("arch.csv", ["run", "end", "injected", "in_prism", "above_orifice", "passed",
                           "arch_formed", "arch_collapsed"], rows_exactly=len(runs))
        need({r["name"] for r in runs} == {"still", "updraft"}, "runs still and updraft")
    else:
        need(False, f"unknown case {case} (allowed: singleParticle, multiParticle)")
    pngs = {"singleParticle": ("F_height", "F_speed", "F_contact", "F_pressureDrop"),
            "multiParticle": ("arch_counts", "arch_contact")}.get(case, ())
    for name in pngs:
        png = out / f"{name}.png"
        need(png.is_file() and png.stat().st_size > 1000, f"plot {png.name}")
    print(f"orifice.py check {case}: {'PASS' if checks.ok else 'FAIL'}")
    return checks.ok


if __name__ == "__main__":
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "setup" and len(sys.argv) in (3, 4) and sys.argv[2] in MODES:
        setup(sys.argv[2], float(sys.argv[3]) if len(sys.argv) == 4 else HEIGHT)
    elif cmd == "results":
        results()
    elif cmd == "drops" and len(sys.argv) == 3 and sys.argv[2] in DROPS:
        make_drop_runs(sys.argv[2])
    elif cmd == "passage":
        passage()
    elif cmd == "arch" and len(sys.argv) == 3 and sys.argv[2] in ARCH:
        make_arch_runs(sys.argv[2])
    elif cmd == "archResults":
        arch_results()
    elif cmd == "plots" and len(sys.argv) == 3:
        plots(sys.argv[2])
    elif cmd == "check" and len(sys.argv) == 2:
        sys.exit(0 if check() else 1)
    elif cmd == "check" and len(sys.argv) == 3:
        sys.exit(0 if check_coupled(sys.argv[2]) else 1)
    else:
        sys.exit("usage: orifice.py setup MODE [H] | results | check [singleParticle|multiParticle]"
                 " | drops MODE | passage"
                 " | arch MODE | archResults | plots CASE"
                 "   (MODE: smoke, quick, full)")

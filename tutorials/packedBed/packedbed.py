#!/usr/bin/python3
"""Geometry, bed and results of the packed-bed tutorials (the study's chapter 2).

  packedbed.py setup CASE MODE [MESH [ROTATION [BED]]] writes system/blockMeshDict, topoSetDict,
                                     geometry.in
                                     (LIGGGHTS variables), system/runParameters
                                     (times and taps for controlDict) and
                                     setup.env; prints what differs from the study
  packedbed.py walls                 walls.stl, the DEM walls: the mesh's walls patch,
                                     its coplanar faces merged
  packedbed.py taps                  the pressure sampling at the taps for this mesh:
                                     system/topoSetDict.taps (one cellZone per cell
                                     layer next to a tap), system/tapSampling
                                     (controlDict's probes and layer means) and
                                     TAP_LAYERS in setup.env
  packedbed.py bed                   constant/bed.csv and bed.data (LIGGGHTS
                                     read_data, or bedflow/staticbed's file)
                                     from bed.dump; porosity
                                     report constant/porosity.csv
  packedbed.py results               postProcessing/holdUp.csv, fines.csv,
                                     pressureDrop.csv from the raw outputs
  packedbed.py plots                 postProcessing/holdUp.png, pressureDrop.png (gnuplot)
  packedbed.py check                 mass balance and CSV headers (exit 1 if wrong)
  packedbed.py fractions [--time T] CASEDIR...
                                     share of the injected fines held in area 2
                                     and carried above it, per case, at the end
                                     of each run or at time T [s]
  packedbed.py ordering [--time T] CASEDIR...
                                     the study's ordering of cases 1-3 on those
                                     shares, as a report: agrees, disagrees,
                                     undecided or not run per finding (exit 0;
                                     exit 1 only for unreadable runs)

Geometry (z up, origin at the bottom of the diffuser): conical diffuser
0.040 -> 0.100 over 0.05196 filled with 12 mm beads, column of 0.100.
Model B: an extra bed of 8 mm beads from 0.052 to 0.172, alumina above.
Python 3 standard library only.
"""
import csv
import math
import os
import pathlib
import random
import sys

here = pathlib.Path.cwd()

# ---- the study (its chapter 2) ----------------------------------------------
R_IN, R_COL = 0.020, 0.050          # inlet and column radius [m]
Z_CONE = 0.05196                    # top of the diffuser [m]
Z_COL_TOP = 0.58196                 # top of the column (study) [m]
Z_EXTRA_TOP = 0.172                 # top of model B's extra bed [m]
AREAS = [0.0, 0.052, 0.197, 0.317, 0.437, 0.582]   # hold-up area edges [m]
TAPS = [0.077, 0.197, 0.317, 0.437]                 # pressure taps [m]
RHO_GAS, MU_GAS = 1.2, 1.8e-5
D_DIFFUSER, D_EXTRA, RHO_STEEL = 0.012, 0.008, 7850.0

CASES = {
    # case: model, alumina D and density, fines d and density, u_f [m/s],
    #       fines after 30 s (text), K_n (deck) [N/m]; the spec's table
    "case1": dict(model="A", D=0.00260, rhoD=1500.0, d=0.000388, rhod=1369.0,
                  uf=0.88, count30=48630, Kdeck=4000.0),
    "case2": dict(model="B", D=0.00448, rhoD=1106.0, d=0.000596, rhod=1369.0,
                  uf=0.88, count30=14430, Kdeck=4000.0),
    "case3": dict(model="B", D=0.00368, rhoD=1732.0, d=0.000596, rhod=1369.0,
                  uf=0.88, count30=14430, Kdeck=2000.0),
    "case4": dict(model="B", D=0.00448, rhoD=1106.0, d=0.000596, rhod=1369.0,
                  uf=1.06, count30=14430, Kdeck=4000.0),
    "case5": dict(model="B", D=0.00448, rhoD=1106.0, d=0.000596, rhod=1369.0,
                  uf=1.24, count30=14430, Kdeck=4000.0),
}

# ---- what the quick and smoke modes change ----------------------------------
# Heights up to z = 0.197 (diffuser, extra bed, transition area, area 2 and
# the taps of P1) are the study's. Above 0.197 the column is shortened and
# the areas 3-5 and the taps above 0.197 are scaled into what is left.
MODES = {
    # bed top, freeboard above it, fines count-rate factor, injection time,
    # end time, CFD deltaT, cells across the O-grid's inner square / radial /
    # per 0.1 m of height (the fines' K and DEM step: fines_contact), write
    # interval, fines' batch interval (each batch forces a neighbour build
    # over the whole frozen bed: in the quick mode one fine every 92 DEM
    # steps made the builds 41 % of case 1's DEM; 0: each fine when due),
    # the fixed bed's smoothing length on the O-grid (mesh_coupling)
    "quick": dict(bedTop=0.247, free=0.02, nBox=10, rateFactor=10.0, inject=0.25, end=0.4,
                  cfdDt=2e-4, nIn=6, nR=3, nPer=12,
                  write=0.1, injectEvery=0.001, bedSmoothing=0.008),
    "smoke": dict(bedTop=0.090, free=0.01, nBox=8, rateFactor=10.0, inject=0.003, end=0.003,
                  cfdDt=2e-4, nIn=4, nR=2, nPer=10,
                  write=0.003, injectEvery=0.0, bedSmoothing=0.008),
    # the study's scale: the whole column, 30 s of injection at the study's
    # count rate, its CFD step; stepped cells of 10 mm as in the quick mode
    # (the study's polar grid has 3.9 mm x 4.2 mm, but at 4.17 mm the divided
    # model puts more than a cell's volume of a 12 mm diffuser bead into one
    # cell, alpha_f -0.82: the O-grid's fixed bed is spread, mesh_coupling);
    # BEDFLOW_END_TIME=T stops at T (the stretch of docs/cluster.md)
    "full": dict(bedTop=Z_COL_TOP, free=0.02, nBox=10, rateFactor=1.0, inject=30.0, end=30.0,
                 cfdDt=1e-4, nIn=8, nR=4, nPer=24,
                 write=0.5, injectEvery=0.0, bedSmoothing=0.012),
}
# model A's alumina (2.6 mm) is ten times as many beads per volume as
# model B's: its smoke bed is thinner (the pour's cost)
SMOKE_TOP_MODEL_A = 0.060


def mode_geometry(mode, model="B"):
    m = MODES[mode]
    top = SMOKE_TOP_MODEL_A if (mode == "smoke" and model == "A") else m["bedTop"]
    if top >= Z_COL_TOP - 1e-9:
        areas, taps = AREAS[:], TAPS[:]
    else:
        s = (top - 0.197) / (AREAS[-1] - 0.197)
        sc = lambda z: z if z <= 0.197 else 0.197 + s * (z - 0.197)
        areas, taps = [sc(z) for z in AREAS], [sc(z) for z in TAPS]
        if top <= 0.197:       # smoke: the bed ends below area 2's top
            areas = [0.0, 0.052] + [0.052 + (top - 0.052) * k / 4 for k in (1, 2, 3, 4)]
            taps = [0.052 + (top - 0.052) * k / 5 for k in (1, 2, 3, 4)]
    return top, areas, taps


def radius_at(z):
    return R_IN + (R_COL - R_IN) * min(max(z, 0.0), Z_CONE) / Z_CONE


def area_volume(z0, z1):
    """Volume of the column between z0 and z1 (cone below Z_CONE)."""
    def cone(a, b):
        ra, rb = radius_at(a), radius_at(b)
        return math.pi * (b - a) / 3.0 * (ra * ra + ra * rb + rb * rb)
    v = 0.0
    if z0 < Z_CONE:
        v += cone(z0, min(z1, Z_CONE))
    if z1 > Z_CONE:
        v += math.pi * R_COL ** 2 * (z1 - max(z0, Z_CONE))
    return v


def feed_region(mode, belowAlumina):
    """Where the fines enter (in.liggghts: region feed): with the gas at the
    0.040 inlet (the study; smoke), or, in the quick mode, just below the
    alumina (the top 10 mm of the bed under it, z up to 2 mm below its top,
    0.0075 inside the wall: the stair-stepped mesh covers that for sure),
    at rest: the quick mode's 0.4 s
    would otherwise end before the fines reach the alumina (they cross the
    diffuser and the extra bed at about 0.2 m/s)."""
    if mode == "quick":
        return {"feedR": radius_at(belowAlumina - 0.010) - 0.0075, "feedZ0": belowAlumina - 0.010,
                "feedZ1": belowAlumina - 0.002, "feedV": 0.0}
    return {"feedR": R_IN - 0.001, "feedZ0": 0.0005, "feedZ1": 0.004, "feedV": 2.5}


IMPACT = 3.0   # the advisor's impact speed of the fines [m/s]: their terminal speed, rounded up


def contact_time(mstar, K, e=0.5):
    """Duration [s] of a linear spring-dashpot contact (voigt) of reduced
    mass mstar [kg], spring K [N/m] and restitution e."""
    return math.pi * math.sqrt(mstar / K) * math.sqrt(1 + (math.log(e) / math.pi) ** 2)


def fines_contact(c, cfdDt, v=IMPACT, overlap=0.05, steps=21, e=0.5):
    """The fines' spring K [N/m] and DEM step [s]: the K that gives a peak
    overlap of 5 % of d at the impact speed against a fixed partner (reduced
    mass m), rounded up to two significant digits; the step resolves the
    fine-fine contact (m/2) in at least 21 steps and divides the CFD step
    into a multiple of 20 DEM steps."""
    m = fine_mass(c)
    K = m * v * v / (overlap * c["d"]) ** 2
    scale = 10 ** math.floor(math.log10(K) - 1)
    K = math.ceil(K / scale) * scale
    tc = contact_time(m / 2, K, e)
    n = 20 * math.ceil(cfdDt / (tc / steps) / 20 - 1e-9)
    return float(K), cfdDt / n


def alumina_pour_step(c, K=4000.0, e=0.5, steps=21):
    """DEM step of the alumina pour (in.pour stage 3): the alumina-alumina
    contact (voigt, K, e; reduced mass m/2) resolved in `steps` steps, at
    most 1.2e-5 s; two significant digits, rounded down."""
    mstar = sphere_mass(c["D"], c["rhoD"]) / 2
    tc = contact_time(mstar, K, e)
    dt = min(1.2e-5, tc / steps)
    scale = 10 ** math.floor(math.log10(dt) - 1)
    return math.floor(dt / scale) * scale


def fine_mass(c):
    return c["rhod"] * math.pi / 6.0 * c["d"] ** 3


def sphere_mass(d, rho):
    return rho * math.pi / 6.0 * d ** 3


# ---- setup ---------------------------------------------------------------------
O_CORE = 0.45       # the O-grid's core square: half side over the radius


def wall_probe_radius(mesh, m, dx):
    """Radius of the wall probes (on the x axis, y = 0): the centre of the
    wall's cell layer. O-grid: on the x axis the outer block spans
    r = O_CORE R .. R in nR cells; stepped mesh: the box's last cell column."""
    if mesh == "ogrid":
        return R_COL - 0.5 * (1.0 - O_CORE) * R_COL / m["nR"]
    return R_COL - 0.75 * dx


def block_mesh(zs, nz, m):
    """O-grid: a square core and four outer blocks per height segment."""
    verts, blocks, edges = [], [], []
    for z in zs:
        r = radius_at(z)
        a = O_CORE * r                    # half side of the core square
        c = r / math.sqrt(2.0)
        for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            verts.append((sx * a, sy * a, z))
        for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            verts.append((sx * c, sy * c, z))
    inlet, outlet, wall = [], [], []
    for L in range(len(zs) - 1):
        i = lambda k, l=L: 8 * l + k % 4
        o = lambda k, l=L: 8 * l + 4 + k % 4
        up = 8
        blocks.append(f"hex ({i(2)} {i(3)} {i(0)} {i(1)} {i(2)+up} {i(3)+up} {i(0)+up} {i(1)+up}) "
                      f"({m['nIn']} {m['nIn']} {nz[L]}) simpleGrading (1 1 1)")
        for k in range(4):
            blocks.append(f"hex ({i(k)} {o(k)} {o(k+1)} {i(k+1)} {i(k)+up} {o(k)+up} {o(k+1)+up} {i(k+1)+up}) "
                          f"({m['nR']} {m['nIn']} {nz[L]}) simpleGrading (1 1 1)")
            wall.append(f"({o(k)} {o(k+1)} {o(k+1)+up} {o(k)+up})")
        if L == 0:
            inlet.append(f"({i(2)} {i(1)} {i(0)} {i(3)})")
            inlet += [f"({i(k)} {i(k+1)} {o(k+1)} {o(k)})" for k in range(4)]
        if L == len(zs) - 2:
            outlet.append(f"({i(2)+up} {i(3)+up} {i(0)+up} {i(1)+up})")
            outlet += [f"({i(k)+up} {o(k)+up} {o(k+1)+up} {i(k+1)+up})" for k in range(4)]
    for L, z in enumerate(zs):
        r = radius_at(z)
        for k in range(4):
            ang = math.pi / 2 * (k + 1)
            edges.append(f"arc {8*L+4+k} {8*L+4+(k+1)%4} ({r*math.cos(ang):.9g} {r*math.sin(ang):.9g} {z:.9g})")
    vtxt = "\n".join(f"    ({x:.9g} {y:.9g} {z:.9g})" for x, y, z in verts)
    return HEADER.format(obj="blockMeshDict") + f"""
// O-grid of the diffuser cone (r 0.020 -> 0.050 over z 0 -> {Z_CONE}) and
// the column (r 0.050) up to z = {zs[-1]:.5g}: a square core (half side 0.45 r)
// and four outer blocks whose outer edges are circular arcs. A polar grid
// would be singular on the axis; this one is not.
vertices
(
{vtxt}
);

blocks
(
{chr(10).join('    ' + b for b in blocks)}
);

edges
(
{chr(10).join('    ' + e for e in edges)}
);

boundary
(
    inlet  {{ type patch; faces ({' '.join(inlet)}); }}
    outlet {{ type patch; faces ({' '.join(outlet)}); }}
    walls  {{ type wall;  faces ({' '.join(wall)}); }}
);
"""


HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  bedflow tutorial: packedBed (written by ../packedbed.py setup; do not edit)
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      {obj};
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
"""


def box_mesh(zTop, n):
    """Cartesian box around the column, n cells across its 0.100 width."""
    dx = 2 * R_COL / n
    nz = max(1, round(zTop / dx))
    v = [(-R_COL, -R_COL, 0), (R_COL, -R_COL, 0), (R_COL, R_COL, 0), (-R_COL, R_COL, 0)]
    v += [(x, y, zTop) for x, y, _ in v]
    return HEADER.format(obj="blockMeshDict") + f"""
// A box of {n} x {n} x {nz} cubic cells around the column; topoSet and
// subsetMesh then keep the cells whose centre lies inside the diffuser cone
// or the column (topoSetDict): a stair-stepped, orthogonal mesh. (The
// default O-grid, ../packedbed.py block_mesh, follows the cone and column
// and needs a smoothed fixed bed, see docs/packed-bed.md.)
vertices
(
{chr(10).join(f"    ({x:.9g} {y:.9g} {z:.9g})" for x, y, z in v)}
);

blocks
(
    hex (0 1 2 3 4 5 6 7) ({n} {n} {nz}) simpleGrading (1 1 1)
);

boundary
(
    inlet  {{ type patch; faces ((0 3 2 1)); }}      // kept only inside the 0.040 inlet
    outlet {{ type patch; faces ((4 5 6 7)); }}
    walls  {{ type wall;  faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }}
);
""", dx, nz


def topo_set(zTop, dx):
    """The cells inside the geometry: the cone as one cylinder per cell layer."""
    acts = []
    nCone = math.ceil(Z_CONE / dx)
    for k in range(nCone):
        z0, z1 = k * dx, min((k + 1) * dx, Z_CONE)
        r = radius_at(0.5 * (z0 + z1))
        acts.append(f"""    {{ name inside; type cellSet; action {'new' if k == 0 else 'add'}; source cylinderToCell;
      p1 (0 0 {z0:.9g}); p2 (0 0 {z1 + 1e-9:.9g}); radius {r:.9g}; }}""")
    acts.append(f"""    {{ name inside; type cellSet; action add; source cylinderToCell;
      p1 (0 0 {Z_CONE:.9g}); p2 (0 0 {zTop + 1e-9:.9g}); radius {R_COL:.9g}; }}""")
    return HEADER.format(obj="topoSetDict") + f"""
// Cells whose centre lies in the diffuser (one cylinder of the cone's mean
// radius per cell layer) or in the column; subsetMesh keeps them and puts
// the faces it exposes into the walls patch
actions
(
{chr(10).join(acts)}
);
"""


def setup(case, mode, mesh="ogrid", rotation="on", bed_model="frozen"):
    if case not in CASES or mode not in MODES:
        sys.exit(f"packedbed.py setup: unknown case '{case}' or mode '{mode}'. "
                 f"Cases: {', '.join(CASES)}; modes: {', '.join(MODES)}")
    if mesh not in ("ogrid", "stepped"):
        sys.exit(f"packedbed.py setup: BEDFLOW_MESH '{mesh}' is not allowed: 'ogrid' (the default: the study's"
                 " diffuser cone and column on an O-grid) or 'stepped' (a stair-stepped Cartesian mesh)")
    if rotation not in ("on", "off"):
        sys.exit(f"packedbed.py setup: BEDFLOW_ROTATION '{rotation}' is not allowed: 'on' (the default: the fines"
                 " rotate, fix nve/sphere, no rolling friction) or 'off' (as the study's decks: fix nve, the fines"
                 " slide and never turn)")
    if bed_model not in ("frozen", "static"):
        sys.exit(f"packedbed.py setup: BEDFLOW_BED '{bed_model}' is not allowed: 'frozen' (the default: the bed's"
                 " beads are LIGGGHTS atoms held by bedflow/frozen) or 'static' (bedflow/staticbed: the beads"
                 " outside the atoms, met through the same contact law)")
    gas_step = os.environ.get("BEDFLOW_GAS_STEP", "fixed")
    if gas_step not in ("fixed", "courant"):
        sys.exit(f"packedbed.py setup: BEDFLOW_GAS_STEP '{gas_step}' is not allowed: 'fixed' (the default: the"
                 " mode's deltaT) or 'courant' (adjustTimeStep: whole DEM steps from the Courant number,"
                 " BEDFLOW_MAXCO, default 0.5)")
    max_co_text = os.environ.get("BEDFLOW_MAXCO", "0.5")
    try:
        max_co = float(max_co_text)
        if not 0 < max_co <= 1:
            raise ValueError
    except ValueError:
        sys.exit(f"packedbed.py setup: BEDFLOW_MAXCO '{max_co_text}' is not allowed: a Courant number in (0, 1]")
    shift_text = os.environ.get("BEDFLOW_FEED_SHIFT", "0")
    try:
        feed_shift = float(shift_text)
        if not abs(feed_shift) <= 1e-4:
            raise ValueError
    except ValueError:
        sys.exit(f"packedbed.py setup: BEDFLOW_FEED_SHIFT '{shift_text}' is not allowed: a shift of the feed"
                 " region along z of at most 1e-4 m (an ensemble member: runs differing by round-off-sized shifts)")
    c, m = CASES[case], dict(MODES[mode])
    m["Kf"], m["demDt"] = fines_contact(c, m["cfdDt"])
    stretch = os.environ.get("BEDFLOW_END_TIME")
    if stretch:
        try:
            m["end"] = float(stretch)
            if not 0 < m["end"]:
                raise ValueError
        except ValueError:
            sys.exit(f"packedbed.py setup: BEDFLOW_END_TIME '{stretch}' is not allowed: a time > 0 [s]")
        m["inject"] = min(m["inject"], m["end"])
        # the end is a written time (the state to look at or resume from)
        m["write"] = m["end"] / math.ceil(m["end"] / m["write"] - 1e-9)
    resumed = os.environ.get("BEDFLOW_RESUME_FROM")
    if resumed:
        # ./Allrun --resume (runCase): OpenFOAM counts written times from the
        # start time, so the span from the resumed time to the end is cut
        # into whole write intervals, and the end is written
        t0 = float(resumed)
        if not m["end"] > t0 + 1e-9:
            sys.exit(f"packedbed.py setup: --resume from t = {resumed} s: the end time {m['end']:g} s is not"
                     " after it; set a later end with BEDFLOW_END_TIME=T")
        span = m["end"] - t0
        m["write"] = span / math.ceil(span / m["write"] - 1e-9)
    top, areas, taps = mode_geometry(mode, c["model"])
    zTop = top + m["free"]
    bm, dxMesh, nzMesh = box_mesh(zTop, m["nBox"])
    if mesh == "ogrid":
        # the O-grid (the default; BEDFLOW_MESH=stepped gives the box cut
        # into stairs). The diffuser gets 3 tall layers: its 12 mm beads are
        # wider than the cells near the inlet.
        nz = [3, max(4, round((zTop - Z_CONE) * m["nPer"] / 0.1 * 1.2))]
        bm = block_mesh([0.0, Z_CONE, zTop], nz, m)
    (here / "system" / "blockMeshDict").write_text(bm)
    (here / "system" / "topoSetDict").write_text(topo_set(zTop, dxMesh))
    extraTop = min(Z_EXTRA_TOP, top) if c["model"] == "B" else Z_CONE
    if mode == "smoke" and c["model"] == "B":
        extraTop = 0.080
    flow = c["uf"] * math.pi * R_COL ** 2               # volumetric flow [m3/s]
    rate = c["count30"] / 30.0 * m["rateFactor"]        # fines per second
    mf = fine_mass(c)
    dx = 2 * R_COL / m["nBox"]
    v = {
        "zCone": Z_CONE, "zExtra": extraTop, "zBed": top, "zTop": zTop, "rIn": R_IN, "rCol": R_COL,
        "dDiff": D_DIFFUSER, "dExtra": D_EXTRA, "rhoSteel": RHO_STEEL, "dAlu": c["D"], "rhoAlu": c["rhoD"],
        "dFine": c["d"], "rhoFine": c["rhod"], "Kf": m["Kf"], "demDt": f"{m['demDt']:.12g}",
        "fineRate": rate, "injectStop": m["inject"], "injectEvery": m["injectEvery"],
        "nDiff": math.ceil(1.3 * 0.55 * area_volume(0, Z_CONE) / (math.pi / 6 * D_DIFFUSER ** 3)),
        "nExtra": math.ceil(1.15 * 0.6 * area_volume(Z_CONE, extraTop) / (math.pi / 6 * D_EXTRA ** 3)),
        "nAlu": math.ceil(1.15 * 0.6 * area_volume(extraTop, top) / (math.pi / 6 * c["D"] ** 3)),
        "dtAlu": alumina_pour_step(c),
        "every": max(1, round(m["write"] / m["demDt"] / 50)),
        "impact": IMPACT, "dxMesh": dxMesh,
        **{k: (val + feed_shift if k in ("feedZ0", "feedZ1") else val)
           for k, val in feed_region(mode, extraTop).items()},
        "gasRho": RHO_GAS, "gasMu": MU_GAS,
    }
    v["areas"] = " ".join(f"{z:.6g}" for z in areas)
    # bed.in: what shapes the poured bed (its stamp decides whether a cached
    # pour is reused); geometry.in: the rest, for the coupled run
    bedKeys = ["zCone", "zExtra", "zBed", "zTop", "rIn", "rCol", "dDiff", "dExtra", "rhoSteel",
               "dAlu", "rhoAlu", "Kf", "nDiff", "nExtra", "nAlu", "dxMesh", "dtAlu"]
    bedIn = ["# LIGGGHTS variables that shape the poured bed (written by ../packedbed.py setup)"]
    bedIn += [f"variable        {k} equal {v[k]}" for k in bedKeys]
    (here / "bed.in").write_text("\n".join(bedIn) + "\n")
    dem = ["# LIGGGHTS variables of this case and mode (written by ../packedbed.py setup)",
           "include         bed.in"]
    dem += [f"variable        {k} equal {v[k]}" for k in v if k not in bedKeys and k != "areas"]
    dem.append(f'variable        areas string "{v["areas"]}"')
    dem.append(f"variable        fineIntegrator string {'nve/sphere' if rotation == 'on' else 'nve'}")
    dem.append(f"variable        bedModel string {bed_model}")
    dem.append(f"variable        staticBed equal {1 if bed_model == 'static' else 0}")
    (here / "geometry.in").write_text("\n".join(dem) + "\n")
    sample = max(1, round(0.002 / m["cfdDt"])) if mode != "smoke" else 1
    of = ["// Numbers of this case and mode (written by ../packedbed.py setup), read by controlDict",
          f"endTime         {m['end']};", f"deltaT          {m['cfdDt']};   // {round(m['cfdDt'] / m['demDt'])} DEM steps",
          f"writeInterval   {m['write']:.12g};",
          f"rWallProbe      {wall_probe_radius(mesh, m, dx):.6g};   // in the wall's cell layer [m]",
          f"flowRate        {flow:.6g};   // gas flow [m3/s]: u_f {c['uf']} m/s x the column area"]
    of += [f"tap{k}            {z:.6g};" for k, z in enumerate(taps)]
    if gas_step == "courant":
        # the taps sampled every 0.002 s of simulated time (the steps vary);
        # the few steps of a smoke run every fixed step's worth
        every = 0.002 if mode != "smoke" else m["cfdDt"]
        of += ["adjustTimeStep  yes;   // BEDFLOW_GAS_STEP=courant", f"maxCo           {max_co:g};",
               "maxDeltaT       0.002;", "sampleControl   runTime;", f"sampleInterval  {every:g};"]
    else:
        of += ["adjustTimeStep  no;", "sampleControl   timeStep;", f"sampleInterval  {sample};"]
    (here / "system" / "runParameters").write_text("\n".join(of) + "\n")
    # the tap sampling needs the final mesh (packedbed.py taps, after blockMesh);
    # a resumed run keeps its mesh, so its sampling too
    if not resumed:
        (here / "system" / "tapSampling").write_text("// written by ../packedbed.py taps once the mesh is made\n")
    (here / "constant" / "meshCoupling").write_text(mesh_coupling(mesh, dx, m["bedSmoothing"]))
    if resumed and (here / "setup.env").is_file():
        was = read_env(here).get("GAS_STEP", "fixed")
        now = gas_step if gas_step == "fixed" else f"courant {max_co:g}"
        if was != now:
            sys.exit(f"packedbed.py setup: --resume: the run was set up with the gas step '{was}' (BEDFLOW_GAS_STEP,"
                     f" BEDFLOW_MAXCO), not '{now}': set them as for the first run")
        was_shift = read_env(here).get("FEED_SHIFT", "0")
        if float(was_shift) != feed_shift:
            sys.exit(f"packedbed.py setup: --resume: the run was set up with BEDFLOW_FEED_SHIFT {was_shift}, not"
                     f" {feed_shift:g}: set it as for the first run")
    env = {"CASE": case, "MODE": mode, "MESH": mesh, "ROTATION": rotation, "BED": bed_model,
           "GAS_STEP": gas_step if gas_step == "fixed" else f"courant {max_co:g}", "FEED_SHIFT": f"{feed_shift:g}",
           "AREAS": v["areas"],
           "TAPS": " ".join(f"{z:.6g}" for z in taps)}
    if resumed and (here / "setup.env").is_file():
        kept = read_env(here).get("TAP_LAYERS")
        if kept:
            env["TAP_LAYERS"] = kept
    (here / "setup.env").write_text("".join(f'{k}="{val}"\n' for k, val in env.items()))
    print(f"=== {case} ({mode} mode): what differs from the study ===")
    if stretch:
        print(f"- BEDFLOW_END_TIME: the run stops at t = {m['end']:g} s (a stretch of the {mode} mode)")
    if mode != "full":
        print(f"- column shortened: alumina bed top at z = {top:.4g} m (study: {Z_COL_TOP}), "
              f"{m['free']} m of empty freeboard above it; heights up to z = 0.197 are the study's,")
        print(f"  areas 3-5 and the taps above 0.197 are scaled into the rest: areas {v['areas']}, "
              f"taps {' '.join(f'{z:.4g}' for z in taps)}")
        if mode == "smoke":
            print(f"  smoke: extra bed only up to z = {extraTop} and a thin alumina layer; a few CFD steps")
    if mode == "quick":
        print(f"- fines released just below the alumina (z {v['feedZ0']:.4g}-{v['feedZ1']:.4g}, at rest), not with"
              f" the gas at the inlet: they would need about 1 s to cross the bed below it")
    if m["rateFactor"] != 1:
        print(f"- fines: {c['count30'] / 30:.1f} /s in the study, here x{m['rateFactor']:g} = {rate:.1f} /s "
              f"for {m['inject']} s ({rate * m['inject']:.0f} fines, i.e. the study's first "
              f"{rate * m['inject'] / (c['count30'] / 30):.2f} s of injection delivered faster);")
    else:
        print(f"- fines: the study's {rate:.1f} /s for {m['inject']:g} s ({rate * m['inject']:.0f} fines);")
    print(f"  mass flux at the study's count rate with density {c['rhod']:g}: "
          f"{c['count30'] / 30 * mf / (math.pi * R_IN ** 2):.4f} kg/(m2 s) over the 0.040 inlet (text: 0.064)")
    print(f"- DEM: fines spring K = {m['Kf']:g} N/m (deck: {c['Kdeck']:g}) with dt = {m['demDt']:g} s (deck: 1e-5, "
          f"1-2 steps per contact, refused by the advisor); 20 steps per fine-fine contact and <= 5 % overlap")
    print(f"  at the advisor's impact speed; {round(m['cfdDt'] / m['demDt'])} DEM steps per CFD step")
    if gas_step == "courant":
        print(f"- the gas on its own step (BEDFLOW_GAS_STEP=courant): whole DEM steps from the Courant number,"
              f" maxCo {max_co:g} (BEDFLOW_MAXCO), at most 0.002 s; taps sampled every 0.002 s")
    if bed_model == "static":
        print("- the bed as static beads outside the DEM's atoms (BEDFLOW_BED=static: bedflow/staticbed, the same"
              " contact law as the frozen atoms)")
    if rotation == "on":
        print("- the fines rotate (fix nve/sphere, no rolling friction); the decks run without rotation:"
              " BEDFLOW_ROTATION=off does (fix nve)")
    else:
        print("- the fines do not rotate, as in the decks (BEDFLOW_ROTATION=off: fix nve; they slide on contact)")
    if mesh == "ogrid":
        print(f"- CFD: O-grid of the cone and column (study: a polar grid 150 x 12 x 42), deltaT {m['cfdDt']:g} s"
              f" (deck: 1e-4); fixed bed: voidFraction spread, smoothed over {1000 * m['bedSmoothing']:g} mm,")
        print("  (constant/meshCoupling); BEDFLOW_MESH=stepped: a stair-stepped mesh")
    else:
        print(f"- CFD: stair-stepped Cartesian mesh, cubic cells of {dxMesh * 1000:.2f} mm ({m['nBox']} across the column, "
              f"{nzMesh} layers; study: polar 150 x 12 x 42), deltaT {m['cfdDt']:g} s (deck: 1e-4).")
        print("  (BEDFLOW_MESH=stepped). The default O-grid is closer to the study's grid: its P1 is within 2 % of"
              " Ergun's, the stepped mesh's 13 % lower, the gas bypassing the bed along the stepped wall")
    print(f"- bed beads poured with stiffer springs (12 mm: 8e4, 8 mm: 5e4, alumina 4000 N/m) so the heavy steel")
    print(f"  beads overlap < 5 %; the bed is then frozen. Gas: {flow:.4g} m3/s (u_f {c['uf']} m/s)")


def mesh_coupling(mesh, dx, bedSmoothing):
    """constant/meshCoupling, included by couplingProperties: the coupling
    settings that depend on the gas mesh. dx: the stair-stepped mesh's cell
    (the O-grid's core cell) [m]; bedSmoothing: the fixed bed's smoothing
    length on the O-grid [m] (the full mode's layers are 4.2 mm tall, the
    quick mode's 8.3 mm: over a 16 mm sphere a 12 mm diffuser bead still
    left a full-mode cell alpha_f 0.057, below the floor 0.1)."""
    head = ("// The coupling settings of this gas mesh (written by ../packedbed.py setup;\n"
            "// included at the top of couplingProperties, whose keys override these)\n"
            f"smoothingLength {dx:.4g};   // fines: volume and drag spread over one cell [m]\n")
    if mesh == "ogrid":
        return head + (
            "voidFraction    divided;    // the fines: 48 points over the smoothing sphere\n"
            "pressureGradient faceFlux;  // the default, as on every mesh (cellCentred: pimpleFoam's)\n"
            "fixedBed\n{\n"
            "    voidFraction    spread;     // beads over the cells they overlap (computed once): the\n"
            "                                // cone's cells are smaller than the 12 mm diffuser beads\n"
            f"    smoothingLength {bedSmoothing:g};      // each bead over a {2000 * bedSmoothing:g} mm sphere: the cone's cells are ~5 mm\n"
            "}\n")
    return head + ("voidFraction    divided;    // 48 points per particle: beads are 0.6-1.6 cells wide\n"
                   "pressureGradient faceFlux;  // the default: cubic cells\n")


def read_env(folder):
    """setup.env: KEY="value" lines."""
    lines = (folder / "setup.env").read_text().splitlines()
    return {k: v.strip('"') for k, v in (l.split("=", 1) for l in lines if "=" in l)}


def dem_variables(folder, names=("bed.in", "geometry.in")):
    """The equal-style LIGGGHTS variables of the files names (default bed.in
    and geometry.in) in folder."""
    g = {}
    for name in names:
        for w in (l.split() for l in (folder / name).read_text().splitlines()):
            if len(w) == 4 and w[0] == "variable" and w[2] == "equal":
                g[w[1]] = float(w[3])
    return g


# ---- DEM walls ---------------------------------------------------------------------
def read_foam_list(path):
    """The entries of an ascii OpenFOAM list file (points, faces): strings."""
    text = path.read_text()
    body = text[text.index("// * *"):]
    start = body.index("(", body.index("\n", body.index("\n") + 1))
    lines = body[start + 1:].splitlines()
    out = []
    for l in lines:
        l = l.strip()
        if l == ")":
            break
        if l:
            out.append(l)
    return out


def patch_faces(mesh, patch):
    """(startFace, nFaces) of a patch in polyMesh/boundary of folder `mesh`."""
    btext = (mesh / "boundary").read_text()
    i = btext.index(f"    {patch}\n")
    block = btext[i:btext.index("}", i)]
    get = lambda key: int(block.split(key)[1].split(";")[0])
    return get("startFace"), get("nFaces")


def mesh_levels(mesh=None):
    """The z of the gas mesh's horizontal point levels, i.e. its cell layers'
    faces (both meshes are extruded along z in flat layers)."""
    mesh = mesh or here / "constant" / "polyMesh"
    return sorted({round(float(l.strip("()").split()[2]), 9) for l in read_foam_list(mesh / "points")})


def tap_layers(levels, centres, taps):
    """The cell layers next to each tap. levels: the z of the mesh's point
    levels (its layers' faces); centres: the z of its cell centres. A
    layer is the cells centred between two adjacent levels, at the mean
    height of their centres (in the cone the cells are frustums, centred
    above mid-height). For each tap: the two layers whose heights bracket
    it, (z0, z1, height) each (the end layers where a tap lies beyond the
    first or last). A tap's pressure is the linear interpolation between
    the two layers' values: a cell value alone is the pressure up to half a
    layer away from the tap (3.5 mm on the quick O-grid, 7 Pa of P2's 70)."""
    layers = []
    for z0, z1 in zip(levels, levels[1:]):
        inside = [c for c in centres if z0 < c < z1]
        if inside:
            layers.append((z0, z1, sum(inside) / len(inside)))
    if len(layers) < 2:
        sys.exit(f"packedbed.py taps: the mesh has {len(layers)} cell layer(s); the taps need two")
    pairs = []
    for z in taps:
        k = max(0, min(len(layers) - 2, sum(1 for l in layers if l[2] <= z) - 1))
        pairs.append((layers[k], layers[k + 1]))
    return pairs


def taps_sampling():
    """system/topoSetDict.taps, system/tapSampling and TAP_LAYERS in
    setup.env for the mesh in constant/polyMesh (run after it is final)."""
    env = read_env(here)
    taps = [float(z) for z in env["TAPS"].split()]
    cells = here / "0" / "C"
    if not cells.is_file():
        sys.exit("packedbed.py taps: no 0/C: run postProcess -func writeCellCentres -time 0 first")
    centres = [float(l.strip("()").split()[2]) for l in read_foam_list(cells)]
    pairs = tap_layers(mesh_levels(), centres, taps)
    actions, fos, probes = [], [], []
    for k, pair in enumerate(pairs):
        for side, (z0, z1, zc) in zip(("lo", "hi"), pair):
            name = f"tap{k}{side}"
            actions.append(f"    {{ name {name}; type cellSet; action new; source boxToCell; "
                           f"box (-1 -1 {z0:.9g}) (1 1 {z1:.9g}); }}")
            actions.append(f"    {{ name {name}; type cellZoneSet; action new; source setToCellZone; set {name}; }}")
            fos.append(f"tapLayer{k}{side} {{ $tapLayerMean; enabled true; name {name}; }}")
            probes.append(f"        ($rWallProbe 0 {zc:.9g})   // tap {k} ({taps[k]:g}), layer {side}")
    (here / "system" / "topoSetDict.taps").write_text(HEADER.format(obj="topoSetDict") + f"""
// One cellZone per cell layer next to a pressure tap (written by
// ../packedbed.py taps): the cells centred between the layer's two faces
actions
(
{chr(10).join(actions)}
);
""")
    (here / "system" / "tapSampling").write_text(f"""// The pressure at the taps (written by ../packedbed.py taps, included by
// controlDict's functions). Each tap lies between the centres of two cell
// layers; the wall probe and the mean of each of them are sampled, and
// packedbed.py results interpolates them linearly to the tap's height.

// Kinematic pressure in the wall's cell layer, at the layers' centres
wallTaps
{{
    type            probes;
    libs            ("libsampling.so");
    writeControl    $sampleControl;
    writeInterval   $sampleInterval;
    fields          (p);
    probeLocations
    (
{chr(10).join(probes)}
    );
}}

// ... and averaged over each layer (its volume average: the layers are flat
// and of one height, so this is the cross-section's area average)
tapLayerMean
{{
    type            volFieldValue;
    libs            ("libfieldFunctionObjects.so");
    writeControl    $sampleControl;
    writeInterval   $sampleInterval;
    log             false;
    writeFields     false;
    regionType      cellZone;
    operation       volAverage;
    fields          (p);
    enabled         false;      // a template for the ones below
}}
{chr(10).join(fos)}
""")
    text = (here / "setup.env").read_text().splitlines()
    text = [l for l in text if not l.startswith("TAP_LAYERS=")]
    text.append('TAP_LAYERS="' + " ".join(f"{a[2]:.9g} {b[2]:.9g}" for a, b in pairs) + '"')
    (here / "setup.env").write_text("\n".join(text) + "\n")
    print("taps: " + "; ".join(f"{z:g} between layers centred at {a[2]:.5g} and {b[2]:.5g}"
                               for z, (a, b) in zip(taps, pairs)))


def walls_stl(patch="walls", out="walls.stl"):
    """The DEM walls: the gas mesh's wall patch as an STL, its axis-aligned
    faces merged into maximal rectangles (the stair-stepped mesh's walls are
    coplanar squares; LIGGGHTS' mesh walls cost per triangle and step, 2160
    triangles took 0.9 ms per DEM step in the quick mode, most of the DEM's
    time). The merged walls cover exactly the same surface."""
    mesh = here / "constant" / "polyMesh"
    pts = [tuple(float(w) for w in l.strip("()").split()) for l in read_foam_list(mesh / "points")]
    faces = [[int(w) for w in l[l.index("(") + 1:l.index(")")].split()] for l in read_foam_list(mesh / "faces")]
    start, n = patch_faces(mesh, patch)
    groups = {}
    tris = []
    for f in faces[start:start + n]:
        P = [pts[k] for k in f]
        lo = [min(q[a] for q in P) for a in range(3)]
        hi = [max(q[a] for q in P) for a in range(3)]
        ext = [hi[a] - lo[a] for a in range(3)]
        axis = min(range(3), key=lambda a: ext[a])
        if len(f) != 4 or ext[axis] > 1e-9 * max(ext):
            # not an axis-aligned rectangle (the O-grid's curved walls): the
            # face as a fan of triangles, outward as OpenFOAM orders it
            for k in range(1, len(P) - 1):
                a, b, c3 = P[0], P[k], P[k + 1]
                e1 = [b[i] - a[i] for i in range(3)]
                e2 = [c3[i] - a[i] for i in range(3)]
                nv = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
                ln = math.sqrt(sum(x * x for x in nv)) or 1.0
                tris.append(([x / ln for x in nv], list(a), list(b), list(c3)))
            continue
        # outward normal of the face (OpenFOAM: points out of the domain)
        e1 = [P[1][a] - P[0][a] for a in range(3)]
        e2 = [P[2][a] - P[1][a] for a in range(3)]
        nrm = e1[(axis + 1) % 3] * e2[(axis + 2) % 3] - e1[(axis + 2) % 3] * e2[(axis + 1) % 3]
        u, v = (axis + 1) % 3, (axis + 2) % 3
        key = (axis, 1 if nrm > 0 else -1, round(lo[axis], 12))
        groups.setdefault(key, []).append([round(lo[u], 12), round(hi[u], 12), round(lo[v], 12), round(hi[v], 12)])

    def merge(rects, a, b):
        """Merge rectangles sharing the extent in the other direction and
        touching along [a, b] (indices of lo/hi in the rectangle)."""
        other = [k for k in range(4) if k not in (a, b)]
        rects = sorted(rects, key=lambda r: (r[other[0]], r[other[1]], r[a]))
        out = []
        for r in rects:
            q = out[-1] if out else None
            if q and q[other[0]] == r[other[0]] and q[other[1]] == r[other[1]] and abs(q[b] - r[a]) < 1e-12:
                q[b] = r[b]
            else:
                out.append(list(r))
        return out

    for (axis, sign, c), rects in groups.items():
        rects = merge(merge(rects, 2, 3), 0, 1)
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for (u0, u1, v0, v1) in rects:
            corners = []
            for (uu, vv) in ((u0, v0), (u1, v0), (u1, v1), (u0, v1)):
                q = [0.0, 0.0, 0.0]
                q[axis], q[u], q[v] = c, uu, vv
                corners.append(q)
            if sign < 0:
                corners.reverse()
            nv = [0.0, 0.0, 0.0]
            nv[axis] = float(sign)
            tris.append((nv, corners[0], corners[1], corners[2]))
            tris.append((nv, corners[0], corners[2], corners[3]))
    lines = ["solid walls"]
    for nv, a, b, c3 in tris:
        lines.append(f"  facet normal {nv[0]:g} {nv[1]:g} {nv[2]:g}\n    outer loop")
        lines += [f"      vertex {q[0]:.9g} {q[1]:.9g} {q[2]:.9g}" for q in (a, b, c3)]
        lines.append("    endloop\n  endfacet")
    lines.append("endsolid walls")
    (here / out).write_text("\n".join(lines) + "\n")
    print(f"walls: {n} faces of patch {patch} as {len(tris)} triangles in {out} (axis-aligned faces merged"
          " into rectangles)")


# ---- bed -------------------------------------------------------------------------
def read_dump(path):
    rows = [l.split() for l in path.read_text().splitlines()]
    start = next(i for i, r in enumerate(rows) if r[:2] == ["ITEM:", "ATOMS"]) + 1
    # id type x y z radius
    return [(int(r[1]), float(r[2]), float(r[3]), float(r[4]), float(r[5])) for r in rows[start:]]


def porosity(beads, z0, z1, rmax, nr_bins, samples, dxMesh, seed=7):
    """Void fraction by point sampling: global and per radial shell, over
    the column's gas cells (the stair-stepped domain the beads fill)."""
    rng = random.Random(seed)

    def in_domain(px, py):
        cx = -R_COL + (math.floor((px + R_COL) / dxMesh) + 0.5) * dxMesh
        cy = -R_COL + (math.floor((py + R_COL) / dxMesh) + 0.5) * dxMesh
        return math.hypot(cx, cy) <= R_COL
    cell = 0.006
    grid = {}
    for (_, x, y, z, r) in beads:
        if z + r < z0 or z - r > z1:
            continue
        key = (int(math.floor(x / cell)), int(math.floor(y / cell)), int(math.floor(z / cell)))
        grid.setdefault(key, []).append((x, y, z, r))
    reach = 2   # beads up to 12 mm diameter: a centre at most 6 mm = 1 cell away, 2 to be safe

    def solid(px, py, pz):
        kx, ky, kz = int(math.floor(px / cell)), int(math.floor(py / cell)), int(math.floor(pz / cell))
        for ix in range(kx - reach, kx + reach + 1):
            for iy in range(ky - reach, ky + reach + 1):
                for iz in range(kz - reach, kz + reach + 1):
                    for (x, y, z, r) in grid.get((ix, iy, iz), ()):
                        if (px - x) ** 2 + (py - y) ** 2 + (pz - z) ** 2 < r * r:
                            return True
        return False
    inside = [0] * nr_bins
    total = [0] * nr_bins
    for _ in range(samples):
        # uniform in the cylinder of radius rmax(z) (column only: constant)
        rr = rmax * math.sqrt(rng.random())
        a = 2 * math.pi * rng.random()
        pz = z0 + (z1 - z0) * rng.random()
        if not in_domain(rr * math.cos(a), rr * math.sin(a)):
            continue
        b = min(nr_bins - 1, int((rmax - rr) / (rmax / nr_bins)))   # shell 0 at the wall
        total[b] += 1
        if solid(rr * math.cos(a), rr * math.sin(a), pz):
            inside[b] += 1
    glob = 1 - sum(inside) / max(1, sum(total))
    radial = [(1 - i / t) if t else float("nan") for i, t in zip(inside, total)]
    return glob, radial


def bed():
    beads = read_dump(here / "bed.dump")
    out = ["x,y,z,d"] + [f"{x:.10g},{y:.10g},{z:.10g},{2 * r:.10g}" for (_, x, y, z, r) in beads]
    (here / "constant").mkdir(exist_ok=True)
    (here / "constant" / "bed.csv").write_text("\n".join(out) + "\n")
    # LIGGGHTS data file of the bed: id type diameter density x y z
    g = dem_variables(here)
    rho = {1: g["rhoSteel"], 2: g["rhoSteel"], 3: g["rhoAlu"]}
    lines = ["LIGGGHTS data file: the packed bed (packedbed.py bed)", "",
             f"{len(beads)} atoms", "4 atom types", "",
             f"{-R_COL - 0.001} {R_COL + 0.001} xlo xhi", f"{-R_COL - 0.001} {R_COL + 0.001} ylo yhi",
             f"-0.001 {g['zTop'] + 0.002} zlo zhi", "", "Atoms", ""]
    lines += [f"{k + 1} {t} {2 * r:.10g} {rho[t]} {x:.10g} {y:.10g} {z:.10g}"
              for k, (t, x, y, z, r) in enumerate(beads)]
    (here / "bed.data").write_text("\n".join(lines) + "\n")
    # porosity: global per layer, radial in the column's layers
    counts = {t: sum(1 for b in beads if b[0] == t) for t in (1, 2, 3)}
    # every layer must reach its top (the pour deletes what lies above it)
    layers = [(1, "diffuser", Z_CONE, D_DIFFUSER), (3, "alumina", g["zBed"], g["dAlu"])]
    if g["nExtra"] > 0:
        layers.insert(1, (2, "extra bed", g["zExtra"], D_EXTRA))
    for t, name, top, d in layers:
        high = max((b[3] for b in beads if b[0] == t), default=-1.0)
        if high < top - d:
            sys.exit(f"bed: the {name} layer ends at z = {high:.4f} (highest bead centre), below its top "
                     f"{top:.4f} less one bead diameter: the pour did not fill it (in.pour: longer stage)")
    print(f"bed: {len(beads)} beads: {counts[1]} of 12 mm, {counts[2]} of 8 mm, {counts[3]} alumina")
    (here / "postProcessing").mkdir(exist_ok=True)
    rep = ["layer,z0,z1,porosity," + ",".join(f"shell{k}" for k in range(1, 11))]
    layers = [("extraBed", Z_CONE + D_EXTRA, g["zExtra"] - D_EXTRA, D_EXTRA),
              ("alumina", g["zExtra"] + 2 * g["dAlu"], g["zBed"] - 2 * g["dAlu"], g["dAlu"])]
    for name, z0, z1, d in layers:
        if z1 - z0 < 2 * d:
            continue
        glob, radial = porosity(beads, z0, z1, R_COL, 10, 60000, g["dxMesh"])
        rep.append(f"{name},{z0:.4g},{z1:.4g},{glob:.4f}," + ",".join(f"{p:.4f}" for p in radial))
        print(f"porosity {name} (z {z0:.3f}-{z1:.3f}): global {glob:.4f}; radial, 10 shells of "
              f"{R_COL / 10 * 1000:.1f} mm from the wall inwards: " + " ".join(f"{p:.3f}" for p in radial))
    (here / "constant" / "porosity.csv").write_text("\n".join(rep) + "\n")


# ---- results ---------------------------------------------------------------------
def read_of_table(path):
    rows = []
    for l in path.read_text().splitlines():
        if not l.strip() or l.startswith("#"):
            continue
        rows.append([float(w) for w in l.replace("(", " ").replace(")", " ").split()])
    return rows


def results():
    env = read_env(here)
    areas = [float(z) for z in env["AREAS"].split()]
    taps = [float(z) for z in env["TAPS"].split()]
    pp = here / "postProcessing"
    # hold-up: LIGGGHTS bands over a 0.100 cylinder -> vol % of each area's true volume
    band = list(csv.reader((pp / "holdup.raw.csv").open()))
    out = ["time,area1,area2,area3,area4,area5"]
    for r in band[1:]:
        t = float(r[0])
        vals = []
        for k in range(5):
            cyl = math.pi * R_COL ** 2 * (areas[k + 1] - areas[k])
            vals.append(float(r[k + 1]) * cyl / area_volume(areas[k], areas[k + 1]))
        out.append(f"{t:.6g}," + ",".join(f"{v:.6g}" for v in vals))
    (pp / "holdUp.csv").write_text("\n".join(out) + "\n")
    # fines: counts
    mb = list(csv.reader((pp / "massbalance.raw.csv").open()))
    h = mb[0]
    ci, cb, ce, cp = (h.index(n) for n in ("injectedCount", "inBedCount", "escapedCount", "presentCount"))
    out = ["time,injected,inBed,escaped,present"]
    for r in mb[1:]:
        out.append(f"{float(r[0]):.6g},{r[ci]},{r[cb]},{r[ce]},{int(r[cp]) - int(r[cb])}")
    (pp / "fines.csv").write_text("\n".join(out) + "\n")
    # pressure at the taps, Pa: wall probes and cross-section means at the
    # centres of the two cell layers around each tap, interpolated to it
    rho = RHO_GAS
    layers = [float(z) for z in env["TAP_LAYERS"].split()]
    weight = [(z - layers[2 * k]) / (layers[2 * k + 1] - layers[2 * k]) for k, z in enumerate(taps)]
    at_tap = lambda v: [v[2 * k] + weight[k] * (v[2 * k + 1] - v[2 * k]) for k in range(len(taps))]
    probes = read_series(pp / "wallTaps", "p")
    means = [read_series(pp / f"tapLayer{k}{side}", "volFieldValue.dat") for k in range(4) for side in ("lo", "hi")]
    n = min(len(probes), *(len(m) for m in means))
    out = ["time,P1_wall,P2_wall,P3_wall,P1_mean,P2_mean,P3_mean"]
    for i in range(n):
        t = probes[i][0]
        if any(abs(m[i][0] - t) > 1e-9 * max(t, 1e-3) for m in means):
            sys.exit(f"packedbed.py results: the wall probes and the layer means were not sampled at the same "
                     f"times (row {i}: {t:g} s)")
        pw = at_tap(probes[i][1:9])
        pm = at_tap([m[i][1] for m in means])
        out.append(f"{t:.6g}," + ",".join(f"{rho * (pw[k] - pw[k + 1]):.6g}" for k in range(3)) + "," +
                   ",".join(f"{rho * (pm[k] - pm[k + 1]):.6g}" for k in range(3)))
    (pp / "pressureDrop.csv").write_text("\n".join(out) + "\n")
    last = lambda f: (pp / f).read_text().splitlines()[-1]
    print(f"taps at z = {' '.join(f'{z:.4g}' for z in taps)}; areas {' '.join(f'{z:.4g}' for z in areas)}")
    print("end of run:")
    for f in ("holdUp.csv", "fines.csv", "pressureDrop.csv"):
        print(f"  {f}: {(pp / f).read_text().splitlines()[0]}\n  {' ' * len(f)}  {last(f)}")


def plots():
    """PNG plots of hold-up per area and of the section pressure drops
    against time (gnuplot, pngcairo), from the CSV files."""
    import shutil
    import subprocess
    pp = here / "postProcessing"
    name = read_env(here).get("CASE", here.name)
    if not shutil.which("gnuplot"):
        sys.exit("plots: gnuplot is not installed (etc/install-dependencies installs gnuplot-nox)")
    script = f"""
set terminal pngcairo size 900,560 font ",11" noenhanced
set datafile separator ","
set key outside right
set grid
set xlabel "time [s]"
set output "{pp / 'holdUp.png'}"
set title "{name}: hold-up of the fines per area (vol % of the area's volume)"
set ylabel "hold-up [vol %]"
plot for [k=2:6] "{pp / 'holdUp.csv'}" using 1:k with lines lw 2 title columnheader(k)
set output "{pp / 'pressureDrop.png'}"
set title "{name}: section pressure drops P1-P3 (wall probes and cross-section means)"
set ylabel "pressure drop [Pa]"
plot for [k=2:4] "{pp / 'pressureDrop.csv'}" using 1:k with lines lw 2 title columnheader(k), \\
     for [k=5:7] "{pp / 'pressureDrop.csv'}" using 1:k with lines dt 2 lw 2 title columnheader(k)
"""
    r = subprocess.run(["gnuplot"], input=script, text=True, capture_output=True)
    if r.returncode != 0:
        sys.exit(f"plots: gnuplot failed: {r.stderr.strip()}")
    print(f"plots: {pp / 'holdUp.png'}, {pp / 'pressureDrop.png'}")


def read_series(folder, name):
    """The rows of an OpenFOAM function object's file `name` over all its
    start-time folders (a resumed run writes a new one from its start time):
    each folder's rows up to the next folder's start, once per time."""
    starts = sorted((d for d in folder.iterdir() if (d / name).is_file()), key=lambda d: float(d.name))
    rows = []
    for k, d in enumerate(starts):
        part = read_of_table(d / name)
        if k + 1 < len(starts):
            # up to and including the next start: a resumed run samples from
            # its first step on, not at its start time (rows after it are an
            # interrupted run's, written again by the next folder)
            t1 = float(starts[k + 1].name)
            part = [r for r in part if r[0] <= t1 + 1e-9 * max(t1, 1e-3)]
        if rows:
            last = rows[-1][0]
            part = [r for r in part if r[0] > last + 1e-9 * max(last, 1e-3)]
        rows += part
    return rows


def check():
    pp = here / "postProcessing"
    ok = True
    headers = {"holdUp.csv": "time,area1,area2,area3,area4,area5",
               "fines.csv": "time,injected,inBed,escaped,present",
               "pressureDrop.csv": "time,P1_wall,P2_wall,P3_wall,P1_mean,P2_mean,P3_mean"}
    for f, hdr in headers.items():
        p = pp / f
        if not p.is_file():
            print(f"FAIL {f}: missing"); ok = False; continue
        lines = p.read_text().splitlines()
        if lines[0] != hdr:
            print(f"FAIL {f}: header '{lines[0]}', expected '{hdr}'"); ok = False
        if len(lines) < 2:
            print(f"FAIL {f}: no data rows"); ok = False
        for l in lines[1:]:
            vals = [float(w) for w in l.split(",")]
            if len(vals) != len(hdr.split(",")) or any(math.isnan(v) for v in vals):
                print(f"FAIL {f}: bad row '{l}'"); ok = False; break
    rows = list(csv.DictReader((pp / "fines.csv").open())) if (pp / "fines.csv").is_file() else []
    bad = [r for r in rows if int(r["injected"]) != int(r["inBed"]) + int(r["escaped"]) + int(r["present"])]
    if bad:
        print(f"FAIL mass balance: injected != inBed + escaped + present at {len(bad)} of {len(rows)} rows, "
              f"first at t = {bad[0]['time']}: {dict(bad[0])}"); ok = False
    elif rows:
        r = rows[-1]
        if int(r["injected"]) <= 0:
            print("FAIL mass balance: no fines were injected"); ok = False
        else:
            print(f"mass balance exact on {len(rows)} rows; last: injected {r['injected']} = inBed {r['inBed']}"
                  f" + escaped {r['escaped']} + present {r['present']}")
    if ok and (pp / "pressureDrop.csv").is_file() and (here / "constant" / "bed.csv").is_file():
        try:                              # a report, never a reason to fail the run
            bed_lift(here)
        except (KeyError, ValueError, IndexError, ZeroDivisionError, OSError) as e:
            print(f"gas drag / buoyant bed weight: not computed ({type(e).__name__}: {e})")
    print("check: " + ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


def sphere_slab(zc, r, z0, z1):
    """Volume of a sphere (centre height zc, radius r) between z0 and z1."""
    a, b = max(z0, zc - r), min(z1, zc + r)
    if b <= a:
        return 0.0
    u, v = a - zc, b - zc
    return math.pi * (r * r * (v - u) - (v ** 3 - u ** 3) / 3.0)


def bed_lift(folder):
    """The gas's drag on each tapped section of the bed against the
    section's buoyant weight, at the run's last pressure sample (the spec:
    the beds are restrained; say where an unrestrained one would lift).
    Drag: the section's cross-section-mean pressure drop times the column
    area (the gas pushes up on the beads by the pressure drop it loses
    over them); weight: the beads' volume between the taps (spheres cut
    by the tap planes by their part inside) times (rho_bead - rho_gas) g.
    Writes postProcessing/bedLift.csv (section,z0,z1,dp,drag,weight,ratio:
    m, m, Pa, N, N, -; sections P1, P2, P3 and P2+P3) and prints it; a ratio >= 1 is flagged, never an error."""
    env = read_env(folder)
    c = CASES[env["CASE"]]
    taps = [float(z) for z in env["TAPS"].split()]
    last = list(csv.DictReader((folder / "postProcessing" / "pressureDrop.csv").open()))[-1]
    density = {D_DIFFUSER: RHO_STEEL, D_EXTRA: RHO_STEEL, c["D"]: c["rhoD"]}
    beads = [(float(r["z"]), float(r["d"])) for r in csv.DictReader((folder / "constant" / "bed.csv").open())]
    area = math.pi * R_COL ** 2
    rows = ["section,z0,z1,dp,drag,weight,ratio"]
    report = []
    # P2 and P3 one by one, and together: on the quick O-grid the middle
    # tap's cross-section mean and wall probe differ by up to 20 Pa in
    # opposite directions, their sum agrees within 1.3 % (docs/results.md)
    for k, (a, b) in enumerate(((0, 1), (1, 2), (2, 3), (1, 3))):
        z0, z1 = taps[a], taps[b]
        weight = 0.0
        for z, d in beads:
            rho = min(density.items(), key=lambda kv: abs(kv[0] - d))[1]
            weight += sphere_slab(z, 0.5 * d, z0, z1) * (rho - RHO_GAS) * 9.81
        name = f"P{k + 1}" if k < 3 else "P2+P3"
        dp = sum(float(last[f"P{j + 1}_mean"]) for j in range(a, b))
        drag = dp * area
        ratio = drag / weight if weight > 0 else float("inf")
        rows.append(f"{name},{z0:.6g},{z1:.6g},{dp:.6g},{drag:.6g},{weight:.6g},{ratio:.6g}")
        report.append(f"{name} (z {z0:.4g}-{z1:.4g}) {ratio:.2f}" + (" (would lift)" if ratio >= 1 else ""))
    (folder / "postProcessing" / "bedLift.csv").write_text("\n".join(rows) + "\n")
    print(f"gas drag / buoyant bed weight per section at t = {float(last['time']):g} s: " + "; ".join(report)
          + ". The bed is held fixed (frozen in the DEM, fixed for the gas): a ratio >= 1 says an unrestrained"
          " bed would lift there (postProcessing/bedLift.csv)")


def row_at(path, at):
    """The last row of a CSV with a time column (the run's end), or, with
    `at`, the last row at or before time `at` [s] (an error if there is none)."""
    rows = list(csv.DictReader(path.open()))
    if at is not None:
        rows = [r for r in rows if float(r["time"]) <= at * (1 + 1e-9)]
    if not rows:
        sys.exit(f"{path}: no row" + (f" at or before t = {at:g} s" if at is not None else ""))
    return rows[-1]


def fractions(dirs, at=None):
    """Fractions of the injected fines held in area 2 and carried above it,
    at the end of each case's run (or at time `at`: runs of different
    lengths compared at one time): the study's qualitative findings order
    area 2 as case 3 > case 1 > case 2, and above area 2 the other way."""
    out = []
    for d in dirs:
        d = pathlib.Path(d).resolve()
        env = read_env(d)
        g = dem_variables(d)
        areas = [float(z) for z in env["AREAS"].split()]
        hold = row_at(d / "postProcessing" / "holdUp.csv", at)
        fines = row_at(d / "postProcessing" / "fines.csv", at)
        if abs(float(hold["time"]) - float(fines["time"])) > 1e-9:
            sys.exit(f"{d}: holdUp.csv ends at t = {hold['time']} s, fines.csv at {fines['time']} s: "
                     "rerun packedbed.py results there")
        vFine = math.pi / 6 * g["dFine"] ** 3
        injected = int(fines["injected"]) * vFine
        vol = lambda k: float(hold[f"area{k}"]) / 100 * area_volume(areas[k - 1], areas[k])
        if injected == 0:
            sys.exit(f"{d}: no fines injected by t = {float(fines['time']):g} s: no shares to give")
        f2 = vol(2) / injected
        above = (sum(vol(k) for k in (3, 4, 5)) + (int(fines["escaped"]) + int(fines["present"])) * vFine) / injected
        deep = deep_share(d, g, float(hold["time"]), int(fines["injected"]))
        out.append((d.name, f2, above, deep, int(fines["injected"])))
        print(f"{d.name}: t = {float(hold['time']):g} s, {fines['injected']} fines injected: "
              f"{100 * f2:.2f} % held in area 2, {100 * above:.2f} % carried above it"
              + (f"; {100 * deep:.2f} % more than {100 * DEPTH_MATCHED:.1f} cm into the alumina" if deep is not None
                 else f"; no fines dump VTK/fines_*.vtk at t = {float(hold['time']):g} s for the depth"))
    return out


# Depth into the alumina at which a model-B fine leaves area 2 (0.197 - 0.172):
# model A's fines must cross 0.145 to leave it, so "carried above area 2"
# compares different depths across the models; this share compares one.
DEPTH_MATCHED = AREAS[2] - Z_EXTRA_TOP


def deep_share(d, g, t, injected):
    """Share of the injected fines more than DEPTH_MATCHED above the bottom of
    the alumina (zExtra) at time t, from the fines' VTK dump of that time
    (LIGGGHTS step t / demDt), the fines no longer in it (escaped: injected minus those in the dump) counted deep;
    None without that dump."""
    path = d / "VTK" / f"fines_{round(t / g['demDt'])}.vtk"
    if not path.is_file() or injected == 0:
        return None
    words = path.read_text().split()
    k = words.index("POINTS")
    n = int(words[k + 1])
    z = [float(words[k + 3 + 3 * i + 2]) for i in range(n)]
    escaped = injected - n
    return (sum(1 for v in z if v > g["zExtra"] + DEPTH_MATCHED) + escaped) / injected


def ordering(dirs, at=None):
    """The study's qualitative ordering on finished runs of cases 1, 2 and 3
    (in any order; their setup.env names them), as a report, not a test: the
    share of the injected fines held in area 2 orders case 3 > case 1 > case
    2; the share carried above area 2 is at least 3 times larger in case 2
    than in case 1 and smallest in case 3. Each finding is printed as agrees,
    disagrees or undecided. A difference is decided only where it exceeds
    twice the counting (binomial) uncertainty of the two shares, and a ratio
    only where its denominator rests on at least one fine; the DEM's
    run-to-run band is not in that uncertainty, so one run per case gives an
    indicative verdict. A finding whose case was not run is 'not run'.
    Returns the verdicts as a list of (finding, verdict, detail)."""
    got, deeps = {}, {}
    for d in dirs:
        d = pathlib.Path(d).resolve()
        name = read_env(d).get("CASE")
        (_, f2, above, deep, injected), = fractions([d], at)
        got[name] = (f2, above, injected)
        deeps[name] = deep

    def se(c, k):   # binomial standard error of share k of case c
        p, n = got[c][k], got[c][2]
        return math.sqrt(max(p * (1 - p), 0.0) / n) if n else float("inf")

    def greater(a, b, k, factor=1.0):
        """'a > factor x b' for share k: agrees / disagrees / undecided."""
        if factor != 1.0 and got[b][k] * got[b][2] < 0.5:
            return "undecided", f"{b} carries no fine, so no ratio to {b} can be judged"
        diff = got[a][k] - factor * got[b][k]
        band = 2 * math.hypot(se(a, k), factor * se(b, k))
        if abs(diff) <= band:
            return "undecided", f"difference {100 * diff:+.2f} points within twice the counting uncertainty ({100 * band:.2f})"
        return ("agrees" if diff > 0 else "disagrees"), f"difference {100 * diff:+.2f} points, counting uncertainty x2 {100 * band:.2f}"

    findings = [
        ("held in area 2: case3 > case2", ("case3", "case2"), lambda: greater("case3", "case2", 0)),
        ("held in area 2: case3 > case1", ("case3", "case1"), lambda: greater("case3", "case1", 0)),
        ("held in area 2: case1 > case2", ("case1", "case2"), lambda: greater("case1", "case2", 0)),
        ("carried above area 2: case2 > case3", ("case2", "case3"), lambda: greater("case2", "case3", 1)),
        ("carried above area 2: case2 >= 3 x case1", ("case2", "case1"), lambda: greater("case2", "case1", 1, 3.0)),
        ("carried above area 2: case1 > case3", ("case1", "case3"), lambda: greater("case1", "case3", 1)),
    ]
    out = []
    for label, cases, judge in findings:
        missing = [c for c in cases if c not in got]
        if missing:
            out.append((label, "not run", ", ".join(missing) + " not given"))
            continue
        verdict, detail = judge()
        values = "; ".join(f"{c}: {100 * got[c][0]:.2f} % / {100 * got[c][1]:.2f} % of {got[c][2]}" for c in cases)
        out.append((label, verdict, f"{values} (held in area 2 / carried above / fines injected); {detail}"))
    for label, verdict, detail in out:
        print(f"study: {label}: {verdict.upper()} ({detail})")
    # the same comparison at one depth into the alumina (model A's fines have
    # 14.5 cm to cross to leave area 2, model B's 2.5)
    known = {c: v for c, v in deeps.items() if v is not None}
    if len(known) > 1:
        order = sorted(known, key=known.get)
        print(f"study (same depth): more than {100 * DEPTH_MATCHED:.1f} cm into the alumina: "
              + ", ".join(f"{c} {100 * known[c]:.2f} %" for c in sorted(known))
              + f"; smallest in {order[0]}")
    return out


if __name__ == "__main__":
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "setup":
        setup(sys.argv[2], sys.argv[3], *sys.argv[4:7])
    elif cmd == "bed":
        bed()
    elif cmd == "walls":
        walls_stl()
    elif cmd == "taps":
        taps_sampling()
    elif cmd == "results":
        results()
    elif cmd == "plots":
        plots()
    elif cmd in ("fractions", "ordering"):
        args, at = sys.argv[2:], None
        if args[:1] == ["--time"]:
            try:
                at = float(args[1])
            except (IndexError, ValueError):
                sys.exit(f"packedbed.py {cmd}: --time needs a time in seconds, got "
                         f"'{' '.join(args[1:2])}'")
            args = args[2:]
        if cmd == "ordering" and any(a in ("--xfail", "--available") for a in args):
            sys.exit("packedbed.py ordering: --xfail and --available were removed: ordering is a report "
                     "(agrees / disagrees / undecided / not run per finding) and always exits 0")
        if not args or args[0].startswith("--"):
            sys.exit(f"usage: packedbed.py {cmd} [--time T] CASEDIR..."
                     + (f" (got '{args[0]}')" if args else ""))
        if cmd == "fractions":
            fractions(args, at)
        else:
            ordering(args, at)
    elif cmd == "check":
        sys.exit(check())
    else:
        sys.exit(__doc__)

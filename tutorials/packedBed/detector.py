#!/usr/bin/python3
"""Blockage-onset detector of the packed-bed cases.

  detector.py [CASEDIR] [--fill F] [--rise R] [--baseline T] [--csv FILE]

The verdict comes from the simulation only: the local hold-up of the fines
(the holdUp field of the time folders, per cell) and the rise of the
section pressure drops (postProcessing/pressureDrop.csv). Each tapped
section (P1, P2, P3: between the taps) is judged on its own; blockage starts
in a section at the first written time when both hold:

  1. local hold-up: in the section's most filled cell of the bed the fines
     fill at least F of the pore volume the bed leaves, phi = holdUp/100 /
     (voidFraction + holdUp/100) >= F (default 0.05), and that cell's fines
     have not decreased since the previous written time (they accumulate
     there, they do not pass);
  2. pressure: the section's pressure drop (cross-section means, the last
     sample at or before that time) has risen at least R (default 0.10)
     above its clean-bed value and is still rising (the least-squares slope
     over the last 20 % of the run up to that time, at least 5 samples, is
     positive). The clean-bed value is the mean over [T/2, T], T the time
     the fines first reach the bed (fines.csv) but at least 5 % of the run:
     after the gas's start-up, before the fines load the bed (--baseline T
     sets T).

A filled cell outside the tapped sections (below the lowest tap, e.g. the
first alumina layers of model A) cannot be judged: it is reported as not
measured, never as passing.

Beside the verdict, and never as the verdict, the criteria the study cites
are reported as predictions: the hydraulic diameter D_h = (2/3) eps /
(1 - eps) D_p against 6 and 5 fines diameters, and d_p/D_p against the
experiments' critical ratio 0.11-0.12.

Writes postProcessing/blockage.csv (one row per written time: time, area,
z of the most filled cell, phi, section, relative pressure rise, onset 0/1)
and prints the verdict; exits 0 (a verdict is a result, not a failure) or 2
when the case's outputs are missing. Python 3 standard library only.
"""
import argparse
import csv
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from packedbed import read_env, dem_variables  # noqa: E402


def read_internal_field(path, n=None):
    """The internalField of an ascii OpenFOAM scalar field: a list of floats
    (a uniform value is repeated n times)."""
    text = path.read_text()
    m = re.search(r"internalField\s+uniform\s+([^;\s]+)\s*;", text)
    if m:
        if n is None:
            raise ValueError(f"{path}: uniform internalField and no cell count")
        return [float(m.group(1))] * n
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    if not m:
        raise ValueError(f"{path}: no ascii scalar internalField")
    count = int(m.group(1))
    body = text[m.end():text.index(")", m.end())]
    vals = [float(w) for w in body.split()]
    if len(vals) != count:
        raise ValueError(f"{path}: {len(vals)} values, header says {count}")
    return vals


def time_folders(case):
    out = []
    for d in case.iterdir():
        try:
            t = float(d.name)
        except ValueError:
            continue
        if d.is_dir() and t > 0 and (d / "holdUp").is_file():
            out.append((t, d))
    return sorted(out)


def predictions(g, porosity):
    d, D = g["dFine"], g["dAlu"]
    Dh = 2.0 / 3.0 * porosity / (1 - porosity) * D
    return {
        "d_p/D_p": d / D,
        "D_h [m]": Dh,
        "D_h/d_p": Dh / d,
        "hydraulic (6 d_p)": "blocks" if Dh / d <= 6 else "passes",
        "hydraulic (5 d_p)": "blocks" if Dh / d <= 5 else "passes",
        "critical ratio 0.11-0.12": ("blocks" if d / D > 0.12 else
                                     "passes" if d / D < 0.11 else "borderline"),
    }


def alumina_porosity(case):
    p = case / "constant" / "porosity.csv"
    if p.is_file():
        for row in csv.DictReader(p.open()):
            if row["layer"] == "alumina":
                return float(row["porosity"])
    return 0.4


def detect(case, fill=0.05, rise=0.10, baseline=None, out=None):
    case = pathlib.Path(case).resolve()
    pp = case / "postProcessing"
    missing = [f for f in (case / "setup.env", pp / "pressureDrop.csv", case / "0" / "Cz")
               if not f.exists()]
    if missing:
        print("detector: missing " + ", ".join(str(m) for m in missing), file=sys.stderr)
        return None
    env = read_env(case)
    g = dem_variables(case, [n for n in ("bed.in", "geometry.in") if (case / n).is_file()])
    areas = [float(z) for z in env["AREAS"].split()]
    taps = [float(z) for z in env["TAPS"].split()]
    zc = read_internal_field(case / "0" / "Cz")
    n = len(zc)
    zBed = g.get("zBed", areas[-1])

    # pressure: the cross-section means of the three sections
    rows = list(csv.DictReader((pp / "pressureDrop.csv").open()))
    times = time_folders(case)
    if len(rows) < 3 or not times:
        print(f"detector: {case} has {len(rows)} pressure samples and {len(times)} written times with holdUp:"
              " at least 3 and 1 are needed", file=sys.stderr)
        return None
    tp = [float(r["time"]) for r in rows]
    dp = [[float(r[f"P{k}_mean"]) for r in rows] for k in (1, 2, 3)]
    tEnd = tp[-1]
    # the clean bed: after the gas's start-up, before the fines reach the bed
    # (or early in the run if they start inside it): samples in [tb/2, tb]
    if baseline is None:
        tFines = None
        fines = pp / "fines.csv"
        if fines.is_file():
            tFines = next((float(r["time"]) for r in csv.DictReader(fines.open()) if int(r["inBed"]) > 0), None)
        baseline = max(tFines if tFines is not None else 0.1 * tEnd, 0.05 * tEnd)
    clean = []
    for k in range(3):
        vals = [v for t, v in zip(tp[1:], dp[k][1:]) if baseline / 2 <= t <= baseline] or [dp[k][1]]
        clean.append(sum(vals) / len(vals))

    def sample_at(t):
        """Index of the last pressure sample at or before t."""
        return max([j for j in range(len(tp)) if tp[j] <= t + 1e-12] or [0])

    def rising(k, t):
        """Least-squares slope of section k's pressure drop over the last
        20 % of the run up to t (at least 5 samples) is positive."""
        j1 = sample_at(t)
        j0 = min([j for j in range(j1 + 1) if tp[j] >= 0.8 * t] or [j1])
        j0 = min(j0, max(0, j1 - 4))
        xs, ys = tp[j0:j1 + 1], dp[k][j0:j1 + 1]
        if len(xs) < 5:
            return False
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) > 0

    def section_of(z):
        for k in range(3):
            if taps[k] <= z < taps[k + 1]:
                return k
        return None

    n = len(zc)
    inBed = [c for c in range(n) if areas[1] <= zc[c] < min(areas[-1], zBed)]
    onset, table, prev, unmeasured = None, [], [0.0] * n, None
    for t, d in times:
        hu = read_internal_field(d / "holdUp", n)
        af = read_internal_field(d / "voidFraction", n)
        phi = {c: hu[c] / 100 / (af[c] + hu[c] / 100) for c in inBed if hu[c] > 0}
        j = sample_at(t)
        best = None   # the section with the most filled cell: (phi, cell, section, rise, hit)
        for s in range(3):
            cells = [c for c in phi if section_of(zc[c]) == s]
            if not cells:
                continue
            c = max(cells, key=lambda cc: phi[cc])
            relRise = dp[s][j] / clean[s] - 1 if clean[s] > 0 else float("nan")
            hit = phi[c] >= fill and hu[c] >= prev[c] and relRise >= rise and rising(s, t)
            if best is None or hit > best[4] or (hit == best[4] and phi[c] > best[0]):
                best = (phi[c], c, s, relRise, hit)
        outside = [c for c in phi if section_of(zc[c]) is None and phi[c] >= fill]
        if outside and unmeasured is None:
            c = max(outside, key=lambda cc: phi[cc])
            unmeasured = (t, zc[c], phi[c])
        prev = hu
        if best is None:
            table.append((t, "", "", 0.0, "", "", 0))
            continue
        ph, c, s, relRise, hit = best
        area = next(k for k in range(1, 6) if areas[k - 1] <= zc[c] < areas[k])
        table.append((t, area, zc[c], ph, f"P{s + 1}", relRise, int(hit)))
        if hit and onset is None:
            onset = (t, area, zc[c], ph, s, relRise)

    if out is None:
        out = pp / "blockage.csv"
    with open(out, "w") as f:
        f.write("time,area,z,poreFill,section,pressureRise,onset\n")
        for r in table:
            f.write(",".join("" if v == "" else (f"{v:.6g}" if isinstance(v, float) else str(v)) for v in r) + "\n")

    pred = predictions(g, alumina_porosity(case)) if "dFine" in g and "dAlu" in g else {}
    name = env.get("CASE", case.name)
    print(f"=== blockage detector: {name} ({len(table)} written times up to t = {tEnd:g} s) ===")
    print(f"criteria: pore fill >= {fill:g} in a cell of a tapped section, still accumulating, and that section's"
          f" pressure drop >= {100 * rise:g} % above the clean bed (t {baseline / 2:g}-{baseline:g} s) and rising")
    if onset:
        t, area, z, phi, s, r = onset
        print(f"VERDICT: blockage starts at t = {t:g} s in area {area} (cell at z = {z:.4f} m): "
              f"fines fill {100 * phi:.1f} % of its pores, P{s + 1} is {100 * r:+.1f} % above the clean bed")
    else:
        peak = max(table, key=lambda r: r[3]) if table else None
        after = [j for j in range(len(tp)) if tp[j] > baseline]
        rises = [(100 * (max(dp[k][j] for j in after) / clean[k] - 1) if clean[k] > 0 and after else float("nan"))
                 for k in range(3)]
        print("VERDICT: no blockage: " + (f"the most filled cell reached a pore fill of {100 * peak[3]:.2f} % "
              f"(area {peak[1]}, t = {peak[0]:g} s); " if peak and peak[3] > 0 else "no fines in the bed's areas 2-5; ")
              + "largest pressure rises P1/P2/P3: " + " / ".join(f"{r:+.1f} %" for r in rises))
    if unmeasured:
        print(f"not measured: from t = {unmeasured[0]:g} s a cell at z = {unmeasured[1]:.4f} m outside the tapped "
              f"sections holds fines filling {100 * unmeasured[2]:.1f} % of its pores (no section pressure there)")
    if pred:
        print("predictions (not the verdict): " + "; ".join(
            f"{k} {v:.4g}" if isinstance(v, float) else f"{k}: {v}" for k, v in pred.items()))
    return {"blocks": onset is not None, "onset": onset, "predictions": pred}


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--fill", type=float, default=0.05, help="pore fill of a cell (0-1), default 0.05")
    ap.add_argument("--rise", type=float, default=0.10, help="relative pressure rise, default 0.10")
    ap.add_argument("--baseline", type=float, default=None, help="clean-bed window [s]")
    ap.add_argument("--csv", default=None, help="output file (default postProcessing/blockage.csv)")
    a = ap.parse_args()
    for name, v, lo, hi in (("--fill", a.fill, 0, 1), ("--rise", a.rise, 0, 100)):
        if not (lo < v < hi):
            sys.exit(f"detector.py: {name} {v} is not allowed: it must lie in ({lo}, {hi})")
    r = detect(a.case, a.fill, a.rise, a.baseline, a.csv)
    sys.exit(2 if r is None else 0)

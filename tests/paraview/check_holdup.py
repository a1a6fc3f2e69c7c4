"""ParaView test (pvpython): load a finished packed-bed case with ParaView's
OpenFOAM reader, read its holdUp field, check it against the CSV aggregate,
and save a PNG.

  xvfb-run -a pvpython check_holdup.py <case folder> <png>

Checks (each can fail):
  - the reader finds the holdUp, holdUpMean and voidFraction fields at the
    last written time;
  - the integral of holdUp over the mesh (ParaView's IntegrateVariables)
    equals the fines' volume in the mesh from postProcessing/fines.csv
    (inBed + present fines times the fine's volume, from geometry.in)
    within 1e-6 relative: the coupling's kernel spreads each fine's whole
    volume over cells inside the mesh (weights beyond walls renormalised);
  - per hold-up area k, against the fines' positions in the particle VTK
    dump of the same time (each fine of diameter d, volume v):
    the integral of holdUp over the cells between the area's heights (Clip
    by two planes, whole cells) lies between v times the fines whose
    kernel (radius max(d/2, smoothingLength), plus the tallest cell the
    plane cuts) stays inside the area and v times those plus the fines
    whose kernel reaches a plane: the coupling spreads each fine's volume
    over the cells its kernel reaches and nowhere else;
    holdUp.csv's fines volume in the area (spheres cut by the planes
    counted by their part inside) lies between v times the fines whose
    sphere is inside and v times those plus the fines cut by a plane (and
    6-digit rounding): the CSV aggregate is the fines of the dump;
    the field's and the CSV's values are printed side by side.
"""
import csv
import math
import os
import pathlib
import re
import sys

from paraview import servermanager
from paraview.simple import (OpenFOAMReader, IntegrateVariables, Clip, GetActiveViewOrCreate, Show,
                             ColorBy, GetColorTransferFunction, Render, SaveScreenshot, Slice, Hide,
                             ResetCamera, GetAnimationScene)

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tutorials" / "packedBed"))
from packedbed import area_volume, dem_variables, read_env  # noqa: E402

case = pathlib.Path(sys.argv[1]).resolve()
png = pathlib.Path(sys.argv[2]).resolve()
foam = next(case.glob("*.foam"), None)
if foam is None:
    sys.exit(f"check_holdup: no .foam file in {case}")
reader = OpenFOAMReader(FileName=str(foam))
reader.MeshRegions = ["internalMesh"]
reader.CellArrays = ["holdUp", "holdUpMean", "voidFraction", "p", "U"]
times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
t = max(times)
reader.UpdatePipeline(time=t)
info = reader.GetDataInformation()
names = [reader.CellData.GetArray(i).GetName() for i in range(reader.CellData.GetNumberOfArrays())]
ok = True
for f in ("holdUp", "holdUpMean", "voidFraction"):
    if f not in names:
        print(f"FAIL: ParaView's reader finds no {f} at t = {t:g} (fields: {names})")
        ok = False
if not ok:
    sys.stdout.flush()
    os._exit(1)
print(f"ParaView read {foam.name}: {info.GetNumberOfCells()} cells, times {times[0]:g}..{t:g}, fields {names}")


def integral(source, name):
    integ = IntegrateVariables(Input=source)
    integ.DivideCellDataByVolume = 0
    integ.UpdatePipeline(time=t)
    data = servermanager.Fetch(integ)
    arr = data.GetCellData().GetArray(name)
    return arr.GetValue(0) if arr is not None else 0.0


g = dem_variables(case)
vFine = math.pi / 6 * g["dFine"] ** 3
rows = list(csv.DictReader((case / "postProcessing" / "fines.csv").open()))
row = min(rows, key=lambda r: abs(float(r["time"]) - t))
nIn = int(row["inBed"]) + int(row["present"])
fromField = integral(reader, "holdUp") / 100.0
fromCsv = nIn * vFine
rel = abs(fromField - fromCsv) / fromCsv if fromCsv > 0 else float("inf")
print(f"t = {t:g} s: integral of holdUp over the mesh {fromField:.9g} m3; fines.csv at t = {float(row['time']):g}: "
      f"{nIn} fines x {vFine:.6g} m3 = {fromCsv:.9g} m3; relative difference {rel:.2e} (tolerance 1e-6)")
if not rel <= 1e-6:
    print("FAIL: the holdUp field does not hold the fines' volume")
    ok = False

env = read_env(case)
areas = [float(z) for z in env["AREAS"].split()]
hold = list(csv.DictReader((case / "postProcessing" / "holdUp.csv").open()))
hrow = min(hold, key=lambda r: abs(float(r["time"]) - t))


def fines_smoothing_length(folder):
    """The fines' smoothingLength: top-level key of constant/couplingProperties,
    else of constant/meshCoupling (which couplingProperties includes)."""
    for name in ("couplingProperties", "meshCoupling"):
        f = folder / "constant" / name
        if not f.is_file():
            continue
        text = re.sub(r"//[^\n]*|/\*.*?\*/", "", f.read_text(), flags=re.S)
        while True:                       # drop sub-dictionaries (the fixed bed's keys)
            stripped = re.sub(r"\w+\s*\{[^{}]*\}", "", text)
            if stripped == text:
                break
            text = stripped
        m = re.search(r"^\s*smoothingLength\s+([0-9.eE+-]+)\s*;", text, re.M)
        if m:
            return float(m.group(1))
    return 0.0


def first_grid(data):
    if data.IsA("vtkMultiBlockDataSet"):
        for i in range(data.GetNumberOfBlocks()):
            g = first_grid(data.GetBlock(i)) if data.GetBlock(i) is not None else None
            if g is not None:
                return g
        return None
    return data


# per area plane: the tallest cell the plane cuts or touches (the whole cells
# Clip keeps beyond the plane); a fine whose centre is farther from the plane
# than its kernel radius plus that height puts nothing into those cells
mesh = first_grid(servermanager.Fetch(reader))
bounds = [mesh.GetCell(i).GetBounds() for i in range(mesh.GetNumberOfCells())]
kernel = max(0.5 * g["dFine"], fines_smoothing_length(case))
reach = [kernel + max([b[5] - b[4] for b in bounds if b[4] <= z <= b[5]] or [0.0]) for z in areas]
vtks = sorted((case / "VTK").glob("fines_[0-9]*.vtk"), key=lambda p: int(p.stem.split("_")[-1])) \
    if (case / "VTK").is_dir() else []
zs = None
fines = None
if vtks:
    from paraview.simple import LegacyVTKReader
    fines = LegacyVTKReader(FileNames=[str(vtks[-1])])
    pts = servermanager.Fetch(fines)
    zs = [pts.GetPoint(i)[2] for i in range(pts.GetNumberOfPoints())]
    print(f"particles: {vtks[-1].name}, {len(zs)} fines (fines.csv: {nIn} in the mesh); kernel radius"
          f" {kernel * 1e3:.3g} mm; reach from each area plane (kernel + tallest cut cell) "
          + ", ".join(f"{z:.4g}: {r * 1e3:.3g} mm" for z, r in zip(areas, reach)))
    if len(zs) != nIn:
        print(f"FAIL: the VTK dump {vtks[-1].name} holds {len(zs)} fines, fines.csv {nIn} at t = {t:g}")
        ok = False
        zs = None
else:
    print("FAIL: no particle VTK file VTK/fines_<step>.vtk")
    ok = False


def counts(lo, hi, rlo, rhi):
    """Of the dump's fines, those whose sphere of radius rlo/rhi (at the
    plane lo/hi) stays between the planes, and those that reach a plane."""
    inside = sum(1 for z in zs if lo + rlo <= z <= hi - rhi)
    near = sum(1 for z in zs if abs(z - lo) < rlo or abs(z - hi) < rhi)
    return inside, near


for k in range(5):
    lo = Clip(Input=reader, ClipType="Plane")
    lo.ClipType.Origin = [0, 0, areas[k]]
    lo.ClipType.Normal = [0, 0, 1]
    lo.Invert = 0
    lo.Crinkleclip = 1
    hi = Clip(Input=lo, ClipType="Plane")
    hi.ClipType.Origin = [0, 0, areas[k + 1]]
    hi.ClipType.Normal = [0, 0, 1]
    hi.Invert = 1
    hi.Crinkleclip = 1
    v = integral(hi, "holdUp") / 100.0
    vCsv = float(hrow[f"area{k + 1}"]) / 100.0 * area_volume(areas[k], areas[k + 1])
    line = (f"  area{k + 1} (z {areas[k]:.4g}-{areas[k + 1]:.4g}): holdUp field {v:.6g} m3 ({v / vFine:.1f} fines),"
            f" holdUp.csv {vCsv:.6g} m3 ({vCsv / vFine:.1f} fines; {float(hrow[f'area{k + 1}']):.4g} vol %)")
    if zs is None:
        print(line)
        continue
    r = 0.5 * g["dFine"]
    fIn, fNear = counts(areas[k], areas[k + 1], reach[k], reach[k + 1])
    cIn, cCut = counts(areas[k], areas[k + 1], r, r)
    eps = 1e-9 * vFine
    fieldOk = fIn * vFine - eps <= v <= (fIn + fNear) * vFine + eps
    csvOk = cIn * vFine * (1 - 2e-5) - eps <= vCsv <= (cIn + cCut) * vFine * (1 + 2e-5) + eps
    judged = fieldOk and csvOk
    print(f"{line}\n      field {v / vFine:.2f} fines, allowed {fIn}-{fIn + fNear} {'ok' if fieldOk else 'FAIL'};"
          f" csv {vCsv / vFine:.2f} fines, allowed {cIn}-{cIn + cCut} {'ok' if csvOk else 'FAIL'}"
          f" (from the dump's positions)")
    ok = ok and judged

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [900, 700]
sl = Slice(Input=reader)
sl.SliceType = "Plane"
sl.SliceType.Origin = [0, 0, 0]
sl.SliceType.Normal = [0, 1, 0]
disp = Show(sl, view)
ColorBy(disp, ("CELLS", "holdUp"))
disp.SetScalarBarVisibility(view, True)
if fines is not None:
    Show(fines, view)
view.CameraPosition = [0, -0.6, 0.1]
view.CameraFocalPoint = [0, 0, 0.05]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
Render(view)
SaveScreenshot(str(png), view, ImageResolution=[900, 700])
if not png.is_file() or png.stat().st_size < 1000:
    print(f"FAIL: no screenshot {png}")
    ok = False
else:
    print(f"saved {png} ({png.stat().st_size} bytes)")
print("check_holdup:", "PASS" if ok else "FAIL")
sys.stdout.flush()
# leave without ParaView's teardown: under Xvfb, Debian's 5.11 ends with a
# GLXBadContext X error (exit 1) after everything has been written
os._exit(0 if ok else 1)

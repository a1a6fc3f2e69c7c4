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
  - per hold-up area, the integral of holdUp between the area's heights
    (Clip by two planes) is reported beside holdUp.csv's value (they differ
    by the kernel's spread over area edges, so they are not judged).
"""
import csv
import math
import os
import pathlib
import sys

from paraview import servermanager
from paraview.simple import (OpenFOAMReader, IntegrateVariables, Clip, GetActiveViewOrCreate, Show,
                             ColorBy, GetColorTransferFunction, Render, SaveScreenshot, Slice, Hide,
                             ResetCamera, GetAnimationScene)

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tutorials" / "packedBed"))
from packedbed import dem_variables, read_env  # noqa: E402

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
    print(f"  area{k + 1} (z {areas[k]:.4g}-{areas[k + 1]:.4g}): holdUp field {v:.4g} m3 of fines "
          f"({v / vFine:.1f} fines); holdUp.csv {float(hrow[f'area{k + 1}']):.4g} vol %")

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [900, 700]
sl = Slice(Input=reader)
sl.SliceType = "Plane"
sl.SliceType.Origin = [0, 0, 0]
sl.SliceType.Normal = [0, 1, 0]
disp = Show(sl, view)
ColorBy(disp, ("CELLS", "holdUp"))
disp.SetScalarBarVisibility(view, True)
vtk = sorted((case / "VTK").glob("fines_*.vtk"), key=lambda p: int(p.stem.split("_")[-1])) if (case / "VTK").is_dir() else []
if vtk:
    from paraview.simple import LegacyVTKReader
    Show(LegacyVTKReader(FileNames=[str(vtk[-1])]), view)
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

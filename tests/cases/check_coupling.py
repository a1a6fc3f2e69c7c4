#!/usr/bin/python3
"""Checks of coupled runs.

  check_coupling.py momentum LOG
      Every coupling step of demPimpleFoam's LOG reports the drag summed over
      the particles and the momentum source the gas equation took, built
      from the solver's own fields (rho sum_cells (Kd U - KdUp) V). They must
      be equal and opposite to round-off: |drag + source| <= 1e-12 |drag|
      + 1e-20 N, on every step.
  check_coupling.py inletPressure RUN_A RUN_B TOL
      The inlet pressure histories (postProcessing/inletPressure) of two runs
      agree at every time step within TOL, relative to the largest value.
  check_coupling.py trajectories RUN_A RUN_B TOL
      The particle trajectories (particle.dat: t z vz) of two runs of the same
      case (e.g. 1 and 2 MPI ranks) agree at every sample within TOL,
      relative to the largest magnitude of each column.
"""
import re, sys, pathlib

def momentum(log):
    pat = re.compile(r"demCoupling: drag on particles \(([^)]*)\) N, momentum source on gas \(([^)]*)\) N")
    steps = worst = 0
    for m in pat.finditer(pathlib.Path(log).read_text()):
        drag = [float(v) for v in m.group(1).split()]
        src = [float(v) for v in m.group(2).split()]
        mag = max(abs(v) for v in drag)
        err = max(abs(a + b) for a, b in zip(drag, src))
        worst = max(worst, err / mag if mag > 0 else 0.0)
        if err > 1e-12 * mag + 1e-20:
            sys.exit(f"momentum not conserved at coupling step {steps + 1}: drag {drag}, gas source {src}")
        steps += 1
    if steps == 0:
        sys.exit(f"check_coupling: no coupling report in {log}")
    print(f"momentum: {steps} coupling steps, largest |drag + gas source| / |drag| = {worst:.2e} (tolerance 1e-12)")

def trajectories(a, b, tol):
    def rows(run):
        return [[float(v) for v in l.split()] for l in (pathlib.Path(run) / "particle.dat").read_text().splitlines()
                if l and not l[0].isalpha() and not l.startswith("#")]
    ra, rb = rows(a), rows(b)
    if len(ra) != len(rb) or not ra:
        sys.exit(f"trajectories: {len(ra)} samples in {a}, {len(rb)} in {b}")
    worst = 0.0
    for c in range(len(ra[0])):
        scale = max(abs(r[c]) for r in ra) or 1.0
        worst = max(worst, max(abs(x[c] - y[c]) for x, y in zip(ra, rb)) / scale)
    print(f"trajectories: {len(ra)} samples, largest relative difference {worst:.2e} (tolerance {tol:g})")
    if worst > tol:
        sys.exit(1)

def inlet_pressure(a, b, tol):
    def rows(run):
        f = sorted(pathlib.Path(run).glob("postProcessing/inletPressure/*/*.dat"))
        if not f:
            sys.exit(f"inletPressure: no postProcessing/inletPressure in {run}")
        return [[float(v) for v in l.split()] for l in f[-1].read_text().splitlines()
                if l and not l.startswith("#")]
    ra, rb = rows(a), rows(b)
    if len(ra) != len(rb) or not ra:
        sys.exit(f"inletPressure: {len(ra)} steps in {a}, {len(rb)} in {b}")
    scale = max(abs(r[1]) for r in ra) or 1.0
    worst = max(abs(x[1] - y[1]) for x, y in zip(ra, rb)) / scale
    print(f"inletPressure: {len(ra)} steps, largest relative difference {worst:.2e} (tolerance {tol:g})")
    if worst > tol:
        sys.exit(1)

if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "momentum":
        momentum(sys.argv[2])
    elif len(sys.argv) == 5 and sys.argv[1] == "inletPressure":
        inlet_pressure(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    elif len(sys.argv) == 5 and sys.argv[1] == "trajectories":
        trajectories(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    else:
        sys.exit(__doc__)

#!/usr/bin/python3
"""Checks of coupled runs.

  check_coupling.py momentum LOG
      Every coupling step of demPimpleFoam's LOG reports the drag summed over
      the particles and the momentum source the gas equation took, built
      from the solver's own fields (rho sum_cells (Kd U - KdUp) V). They must
      be equal and opposite to the log's rounding: each value is printed
      with 12 significant digits, so each carries up to 5e-12 of itself and
      the sum up to 1e-11: |drag + source| <= 1e-11 |drag| + 1e-20 N, on
      every step.
  check_coupling.py particleMomentum RUN
      One particle without contacts (the settling case in RUN): the change
      of its momentum between two samples of particle.dat (LIGGGHTS' own
      integration) against the impulse of the forces on it, the gas force
      that demPimpleFoam computed and sent at the end of each CFD step
      (log.demPimpleFoam; the DEM applies it over the next step) plus its
      weight: m (v_b - v_a) = sum_k (F_k + m g) dt. Independent quantities:
      a force lost, doubled, sent to the wrong particle or applied over the
      wrong steps shows. The DEM integrates a force constant over the step
      exactly, so the tolerance is the rounding of the inputs: the log's 12
      significant digits per force, particle.dat's 15 per velocity, and the
      DEM's round-off per step (2.2e-16 of the velocity), times 10.
  check_coupling.py inletPressure RUN_A RUN_B TOL
      The inlet pressure histories (postProcessing/inletPressure) of two runs
      agree at every time step within TOL, relative to the largest value.
  check_coupling.py trajectories RUN_A RUN_B TOL
      The particle trajectories (particle.dat: t z vz) of two runs of the same
      case (e.g. 1 and 2 MPI ranks) agree at every sample within TOL,
      relative to the largest magnitude of each column.
"""
import math, re, sys, pathlib

def momentum(log):
    pat = re.compile(r"demCoupling: drag on particles \(([^)]*)\) N, momentum source on gas \(([^)]*)\) N")
    steps = worst = 0
    for m in pat.finditer(pathlib.Path(log).read_text()):
        drag = [float(v) for v in m.group(1).split()]
        src = [float(v) for v in m.group(2).split()]
        mag = max(abs(v) for v in drag)
        err = max(abs(a + b) for a, b in zip(drag, src))
        worst = max(worst, err / mag if mag > 0 else 0.0)
        if err > 1e-11 * mag + 1e-20:
            sys.exit(f"momentum not conserved at coupling step {steps + 1}: drag {drag}, gas source {src}")
        steps += 1
    if steps == 0:
        sys.exit(f"check_coupling: no coupling report in {log}")
    print(f"momentum: {steps} coupling steps, largest |drag + gas source| / |drag| = {worst:.2e} (tolerance 1e-11, the log's rounding)")

def particle_momentum(run):
    run = pathlib.Path(run)
    dem = (run / "in.liggghts").read_text()
    m_set = re.search(r"^set\s+atom 1 diameter (\S+) density (\S+)", dem, re.M)
    m_g = re.search(r"^fix\s+\S+\s+all\s+gravity\s+(\S+)\s+vector\s+(\S+)\s+(\S+)\s+(\S+)", dem, re.M)
    m_dt = re.search(r"^timestep\s+(\S+)", dem, re.M)
    if not (m_set and m_g and m_dt):
        sys.exit(f"particleMomentum: {run}/in.liggghts does not set one particle's diameter and density, gravity and the timestep")
    d, rho = float(m_set.group(1)), float(m_set.group(2))
    mass = rho * 3.141592653589793 / 6 * d ** 3
    gz = float(m_g.group(1)) * float(m_g.group(4)) / math.sqrt(sum(float(m_g.group(i)) ** 2 for i in (2, 3, 4)))
    dem_dt = float(m_dt.group(1))
    pat = re.compile(r"gas force on particles \(([^)]*)\) N")
    forces = [[float(v) for v in f.group(1).split()] for f in pat.finditer((run / "log.demPimpleFoam").read_text())]
    samples = [[float(v) for v in l.split()] for l in (run / "particle.dat").read_text().splitlines()
               if l and not l[0].isalpha() and not l.startswith("#")]
    # force k is sent at the end of step k (k = 0: the start-up coupling)
    # and applied over step k + 1, which ends at sample k (t_{k+1})
    if len(forces) != len(samples) + 1 or len(samples) < 2:
        sys.exit(f"particleMomentum: {len(forces)} force reports and {len(samples)} samples in {run}: "
                 "expected one report more than samples (the start-up coupling)")
    worst, steps = 0.0, 0
    impulse = bound = 0.0
    v0 = samples[0][2]
    for k in range(1, len(samples)):
        dt = samples[k][0] - samples[k - 1][0]
        fz = forces[k][2]
        impulse += (fz + mass * gz) * dt
        n_dem = max(1, round(dt / dem_dt))
        bound += 5e-12 * abs(fz) * dt + n_dem * 2.2e-16 * abs(samples[k][2]) * mass
        dv = mass * (samples[k][2] - v0)
        tol = 10 * (bound + 2 * 5e-15 * max(abs(samples[k][2]), abs(v0)) * mass)
        err = abs(dv - impulse)
        worst = max(worst, err / tol)
        if err > tol:
            sys.exit(f"particleMomentum: at t = {samples[k][0]:g} s the particle's momentum changed by {dv:.12e} kg m/s "
                     f"since t = {samples[0][0]:g} s, the forces' impulse is {impulse:.12e} (difference {err:.3e}, "
                     f"tolerance {tol:.3e})")
        steps += 1
    print(f"particleMomentum: {steps} CFD steps, m (v - v0) against the impulse of gas force and weight: "
          f"largest difference {worst:.2e} of the rounding bound (tolerance 1)")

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
    elif len(sys.argv) == 3 and sys.argv[1] == "particleMomentum":
        particle_momentum(sys.argv[2])
    elif len(sys.argv) == 5 and sys.argv[1] == "inletPressure":
        inlet_pressure(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    elif len(sys.argv) == 5 and sys.argv[1] == "trajectories":
        trajectories(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    else:
        sys.exit(__doc__)

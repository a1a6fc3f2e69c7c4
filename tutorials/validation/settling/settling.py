#!/usr/bin/python3
"""Single fines settling in still air: make the runs and evaluate them.

  settling.py make RUN d ratio dragLaw endTime [voidFraction smoothing/dx [nprocs [momentumCoupling]]]
                                                 writes runs/RUN from template/
  settling.py evaluate RUN...                    writes postProcessing/settling.csv

Reference: the Schiller-Naumann force balance (Schiller & Naumann 1933),
    (rho_p - rho_f) V_p g = (1/2) C_D(Re) rho_f (pi d^2/4) v^2,
solved for v by fixed-point iteration (the gas's buoyancy enters through
the pressure-gradient force in the solver, so it is in the balance too).
Judged within 2 %: every run at a particle-to-cell size ratio of 0.1 or
0.3 with the default coupling (divided void fraction, smoothed over 2
cells), with Schiller-Naumann or Gidaspow. Gidaspow is Wen-Yu above a gas
fraction of 0.8, which is Schiller-Naumann times alpha_f^-2.65 with C_D at
alpha_f Re: a 0.388 mm particle spread over a sphere of 2 cells' radius at
d/dx 0.3 leaves alpha_f > 0.999, which moves the balance by less than
0.3 %. The 2 % is the time-integration and extrapolation error allowed
(the judged runs come within 0.1 %), well inside the scatter of the
standard drag curve that Schiller-Naumann fits (about 5 % for Re < 800,
Clift, Grace & Weber 1978, chapter 5).
Reported, not judged (--compare): d/dx 1, where the spread particle makes
alpha_f differ from 1 by a few per cent, and the one-cell coupling (centre
model, no smoothing), which feels its own disturbance of the gas.

The particle starts at the reference speed; its simulated terminal velocity
is the asymptote of v(t), taken as the Aitken extrapolation of three
equally spaced samples at the end of the run (the approach to terminal
velocity is close to exponential), or the last sample when the three differ
by less than 1e-6 m/s.
"""
import math, os, pathlib, re, sys

here = pathlib.Path(__file__).resolve().parent

sys.path.insert(0, os.path.join(os.environ.get("BEDFLOW_DIR", str(here.parents[2])), "bin", "tools"))
from caseTemplate import box_block_mesh, instantiate  # noqa: E402

RHO_F, MU, G, RHO_P = 1.2, 1.8e-5, 9.81, 1369.0
N_ACROSS = 3          # cells across the column
DEM_DT = 1e-5         # DEM step [s]


def schiller_naumann_velocity(d, rho_p=RHO_P):
    v = 1.0
    for _ in range(200):
        re_p = RHO_F * v * d / MU
        cd = 24 / re_p * (1 + 0.15 * re_p ** 0.687) if re_p <= 1000 else 0.44
        weight = (rho_p - RHO_F) * math.pi / 6 * d ** 3 * G
        drag = 0.5 * cd * RHO_F * math.pi * d * d / 4 * v * v
        v *= (weight / drag) ** 0.3
    return v


def make(run, d, ratio, law, end_time, void_fraction="centre", smoothing_cells="0", nprocs="1",
         momentum="semiImplicit"):
    d, ratio, end_time = float(d), float(ratio), float(end_time)
    v_ref = schiller_naumann_velocity(d)
    dx = d / ratio
    width = N_ACROSS * dx
    height = v_ref * end_time * 1.15 + 6 * dx
    nz = math.ceil(height / dx)
    height = nz * dx
    # CFD step: the particle moves at most half a cell; whole DEM steps
    n_dem = max(1, min(20, math.floor(0.5 * dx / v_ref / DEM_DT)))
    dt = n_dem * DEM_DT
    subs = {
        "@END_TIME@": f"{end_time:g}", "@DELTA_T@": f"{dt:.10g}", "@DRAG_LAW@": law,
        "@W@": f"{width:.10g}", "@H@": f"{height:.10g}", "@SKIN@": f"{d:.6g}",
        "@DEM_DT@": f"{DEM_DT:g}", "@XC@": f"{width / 2:.10g}", "@Z0@": f"{height - 3 * dx:.10g}",
        "@D@": f"{d:.6g}", "@RHO_P@": f"{RHO_P:g}", "@V0@": f"{v_ref:.8g}",
        "@PRINT_EVERY@": str(n_dem), "@VOID_FRACTION@": void_fraction,
        "@SMOOTHING@": f"{float(smoothing_cells) * dx:.6g}",
        "@PROCESSORS@": "1 1 1" if int(nprocs) == 1 else f"{nprocs} 1 1",
        "@MOMENTUM@": momentum,
    }
    dst = here / "runs" / run
    instantiate(here / "template", dst, subs)
    header = (here / "template" / "system" / "controlDict").read_text().split("application")[0]
    (dst / "system" / "blockMeshDict").write_text(box_block_mesh(
        header.replace("controlDict", "blockMeshDict"), (0, 0, 0), (width, width, height), (N_ACROSS, N_ACROSS, nz),
        ("bottom", "wall"), ("top", "patch"), ("sides", "symmetry"),
        f"Column of {N_ACROSS} x {N_ACROSS} x {nz} cells of {dx:.6g} m (d_p/dx = {ratio:g})"))
    (dst / "system" / "decomposeParDict").write_text(
        header.replace("controlDict", "decomposeParDict")
        + f"numberOfSubdomains {nprocs};\nmethod simple;\ncoeffs {{ n (1 1 {nprocs}); }}\n")
    (dst / "run.info").write_text(f"d={d}\nratio={ratio}\ndragLaw={law}\nv_ref={v_ref}\n"
                                  f"voidFraction={void_fraction}\nsmoothing={smoothing_cells}\n")


def terminal_velocity(run_dir):
    rows = [l.split() for l in (run_dir / "particle.dat").read_text().splitlines()
            if l and not l.startswith("#") and not l.startswith("t ")]
    t = [float(r[0]) for r in rows]
    v = [-float(r[2]) for r in rows]
    if len(v) < 9:
        sys.exit(f"settling.py: {run_dir}/particle.dat has only {len(v)} samples")
    n = len(v) - 1
    i1, i2, i3 = n - 2 * (n // 4), n - n // 4, n
    v1, v2, v3 = v[i1], v[i2], v[i3]
    den = v1 + v3 - 2 * v2
    if abs(v3 - v1) < 1e-6 or abs(den) < 1e-9:
        return v3, v3
    return (v1 * v3 - v2 * v2) / den, v3


def evaluate(runs):
    out = ["d,rho_p,ratio,dragLaw,v_sim,v_ref"]
    ok = True
    for run in runs:
        run_dir = here / "runs" / run
        info = dict(l.split("=") for l in (run_dir / "run.info").read_text().split())
        d, ratio, law, v_ref = float(info["d"]), float(info["ratio"]), info["dragLaw"], float(info["v_ref"])
        v_sim, v_end = terminal_velocity(run_dir)
        err = (v_sim - v_ref) / v_ref
        # judged: the default coupling (divided, smoothed) with the law the
        # reference solves; the one-cell coupling is the comparison that
        # shows what the smoothing removes
        judged = (law in ("SchillerNaumann", "Gidaspow") and ratio <= 0.3 + 1e-12
                  and info.get("voidFraction") == "divided" and float(info.get("smoothing", 0)) > 0)
        status = ("ok" if abs(err) <= 0.02 else "FAIL") if judged else "reported"
        ok &= status != "FAIL"
        print(f"{run}: d {d*1e3:.3f} mm, d/dx {ratio:g}, {law}: v_sim {v_sim:.4f} m/s "
              f"(last sample {v_end:.4f}), Schiller-Naumann {v_ref:.4f} m/s, "
              f"error {100*err:+.2f} % {status}")
        out.append(f"{d},{RHO_P:g},{ratio:g},{law},{v_sim:.6f},{v_ref:.6f}")
    (here / "postProcessing").mkdir(exist_ok=True)
    (here / "postProcessing" / "settling.csv").write_text("\n".join(out) + "\n")
    return ok


if __name__ == "__main__":
    if len(sys.argv) >= 7 and sys.argv[1] == "make":
        make(*sys.argv[2:])
    elif len(sys.argv) >= 3 and sys.argv[1] == "evaluate":
        sys.exit(0 if evaluate(sys.argv[2:]) else 1)
    else:
        sys.exit(__doc__)

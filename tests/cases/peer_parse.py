#!/usr/bin/python3
"""bench/peer: the DPMFoam side's Richardson-Zaki error parse.

Writes a synthetic DPMFoam case (time folders with lagrangian positions and
U in DPMFoam v1912's ASCII layout: legacy positions '(x y z) celli', U with a
count), in which the beads between z = 5 and 9 mm settle at 1.05 times the
Richardson-Zaki velocity and every other bead, or any time outside the
0.06-0.16 s window, moves at a wrong speed. bench/peer/peer.py settling-dpm
must report +5.000 %. It must refuse a case whose positions and velocities
disagree in number, and a case with too few samples in the window.
  peer_parse.py <scratch dir>
"""
import pathlib
import shutil
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parents[2]
peer = root / "bench/peer/peer.py"
sys.path.insert(0, str(peer.parent))
import peer as P  # noqa: E402

work = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "peer_parse")
shutil.rmtree(work, ignore_errors=True)
HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""
v_rz = P.richardson_zaki()[0]


def write_case(case, times, drop_one_velocity=False):
    for t in times:
        d = case / f"{t:g}" / "lagrangian/kinematicCloud"
        d.mkdir(parents=True)
        pos, vel = [], []
        for k, z in enumerate([0.001, 0.0049, 0.0051, 0.006, 0.0075, 0.0089, 0.0091, 0.012]):
            pos.append(f"(0.001 0.002 {z:.6g}) {k // 4}")
            inside = 0.005 < z < 0.009
            vz = -1.05 * v_rz if inside and 0.06 <= t <= 0.16 else (-7.0 if inside else -0.5)
            vel.append(f"({1e-18 * (k - 3):.8g} {-2e-18:.8g} {vz:.8g})")
        if drop_one_velocity:
            vel.pop()
        loc = f"{t:g}/lagrangian/kinematicCloud"
        (d / "positions").write_text(
            HEADER.format(cls="Cloud<basicKinematicCollidingParcel>", loc=loc, obj="positions")
            + f"{len(pos)}\n(\n" + "\n".join(pos) + "\n)\n\n\n// *** //\n")
        (d / "U").write_text(
            HEADER.format(cls="vectorField", loc=loc, obj="U")
            + f"{len(vel)}\n(\n" + "\n".join(vel) + "\n)\n\n\n// *** //\n")
    (case / "constant").mkdir(parents=True, exist_ok=True)


def run(case):
    r = subprocess.run([sys.executable, str(peer), "settling-dpm", str(case)], capture_output=True, text=True)
    return r.returncode, (r.stdout + r.stderr).strip()


failed = 0
good = work / "good"
write_case(good, [0.0, 0.03, 0.06, 0.08, 0.1, 0.12, 0.14, 0.16, 0.2])
rc, out = run(good)
tok = out.split()
ok = rc == 0 and len(tok) > 1 and tok[0] == "error" and abs(float(tok[1]) - 5.0) < 1e-3 and "samples 6" in out
print(f"window and region: '{out}' (expect error +5.000, 6 samples): {'ok' if ok else 'FAIL'}")
failed += not ok

bad = work / "mismatch"
write_case(bad, [0.06, 0.08, 0.1, 0.12, 0.14, 0.16], drop_one_velocity=True)
rc, out = run(bad)
ok = rc != 0 and "positions but" in out
print(f"positions/velocities mismatch refused: {'ok' if ok else 'FAIL'} ({out.splitlines()[-1] if out else ''})")
failed += not ok

few = work / "few"
write_case(few, [0.0, 0.03, 0.1, 0.2])
rc, out = run(few)
ok = rc != 0 and "samples" in out
print(f"too few samples refused: {'ok' if ok else 'FAIL'} ({out.splitlines()[-1] if out else ''})")
failed += not ok

sys.exit(1 if failed else 0)

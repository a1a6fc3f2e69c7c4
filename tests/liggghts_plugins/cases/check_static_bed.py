"""Case test: bedflow/staticbed (the bed's beads held outside LIGGGHTS' atoms)
moves a fine as today's frozen-atom bed (beads as atoms, bedflow/frozen)
does. One 1 mm fine is dropped into a loose bed of 4-6 mm beads (random,
seeded) and bounces among them, with rotation, tangential history and,
in a second variant, rolling resistance (contact_circle). Its trajectory
with the static bed must follow the frozen-atom one to within 1e-9 m over
its first five contact episodes with beads (the tolerance the full-scale
work set for "same law, same step": the two evaluate the same contact model
on the same numbers, so only the order of the force sums differs), and the
static bed on 2 ranks (LIGGGHTS splits the box at z = 14.5 mm, which the
fine falls through) must follow the 1-rank run to the same bound. With the
history carried over neighbour builds differently from the pair (kept while
listed instead of only while overlapping) the first case missed by 7.5e-6 m.
Restart: both beds are written to a restart file in the middle of a contact
and resumed; the static bed resumed must follow the frozen-atom bed resumed
to the same bound (with its contact history not written to the restart it
missed by 6.8e-4 m), and a resume with a changed bed file is refused. Fewer than five episodes in the
reference cannot decide: that fails too.
usage: check_static_bed.py EXE SCRATCH"""
import math
import random
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
TOL = 1e-9
R_FINE = 0.0005
STEPS = 30000


def make_bed(seed=11):
    rng = random.Random(seed)
    beads = []
    for _ in range(4000):
        r = rng.choice((0.002, 0.0025, 0.003))
        x, y = rng.uniform(-0.009, 0.009), rng.uniform(-0.009, 0.009)
        z = rng.uniform(r, 0.016)
        if all((x - a) ** 2 + (y - b) ** 2 + (z - c) ** 2 >= (r + s) ** 2 for a, b, c, s in beads):
            beads.append((x, y, z, r))
    return beads


def files(beads, mode, model, after=""):
    contact = "pair_style gran %s\npair_coeff * *\nfix floor fine wall/gran %s primitive type 1 zplane 0\n" % (model, model)
    if mode == "frozen":
        lines = []
        for k, (x, y, z, r) in enumerate(beads):
            lines.append("create_atoms 1 single %.17g %.17g %.17g units box" % (x, y, z))
            lines.append("set atom %d diameter %.17g density 7850" % (k + 1, 2 * r))
        lines.append("group bed type 1")
        return {"beads.in": "\n".join(lines) + "\n", "contact.in": contact,
                "bed.in": "fix bed bed bedflow/frozen\n", "after.in": after + "\n"}
    data = ["LIGGGHTS data file: the test's bed", "", "%d atoms" % len(beads), "2 atom types", "",
            "-0.012 0.012 xlo xhi", "-0.012 0.012 ylo yhi", "-0.001 0.03 zlo zhi", "", "Atoms", ""]
    data += ["%d 1 %.17g 7850 %.17g %.17g %.17g" % (k + 1, 2 * r, x, y, z) for k, (x, y, z, r) in enumerate(beads)]
    return {"beads.in": "# no bead atoms\n", "contact.in": contact, "bed.data": "\n".join(data) + "\n",
            "bed.in": "fix bed fine bedflow/staticbed file bed.data %s\n" % model, "after.in": after + "\n"}


def trace(folder, name="fine.txt"):
    rows = []
    with open(folder + "/post/" + name) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            w = [float(v) for v in line.split()]
            rows.append(w)
    return rows


def episodes(rows, beads):
    """(first, last) step index of each run of steps in which the fine
    overlaps a bead."""
    out, start = [], None
    for k, w in enumerate(rows):
        touching = any((w[1] - a) ** 2 + (w[2] - b) ** 2 + (w[3] - c) ** 2 < (R_FINE + s) ** 2 for a, b, c, s in beads)
        if touching and start is None:
            start = k
        if not touching and start is not None:
            out.append((start, k - 1))
            start = None
    return out


def deviation(a, b, last):
    return max(math.sqrt(sum((a[k][d] - b[k][d]) ** 2 for d in (1, 2, 3))) for k in range(last + 1))


beads = make_bed()
print("bed: %d beads of 4-6 mm, a 1 mm fine dropped into it, %d steps of 2e-6 s" % (len(beads), STEPS))
failed = False
for name, model in (("history", "model voigt tangential history"),
                    ("rolling", "model voigt tangential history rolling_friction contact_circle")):
    runs = {}
    plan = [("frozen", 1), ("static", 1)] + ([("static", 2)] if name == "history" else [])
    for mode, nprocs in plan:
        folder = "%s/%s-%s-np%d" % (scratch, name, mode, nprocs)
        fine_id = len(beads) + 1 if mode == "frozen" else 1
        demcase.run_liggghts(exe, folder, "static_bed_drop.in", {"fineId": fine_id, "steps": STEPS},
                             nprocs=nprocs, files=files(beads, mode, model))
        runs[(mode, nprocs)] = trace(folder)
    ref = runs[("frozen", 1)]
    if name == "history":
        runs_history_frozen = ref
    eps = episodes(ref, beads)
    if len(eps) < 5:
        print("%s: only %d contact episodes in the reference run: cannot decide" % (name, len(eps)))
        failed = True
        continue
    last = eps[4][1]
    for (mode, nprocs), rows in runs.items():
        if (mode, nprocs) == ("frozen", 1):
            continue
        against = ref if nprocs == 1 else runs[("static", 1)]
        what = "frozen-atom bed" if nprocs == 1 else "static bed on 1 rank"
        n = min(len(rows), len(against))
        if n <= last:
            print("%s: static np%d trace too short (%d of %d steps)" % (name, nprocs, n, last + 1))
            failed = True
            continue
        dev = deviation(rows, against, last)
        whole = deviation(rows, against, n - 1)
        ok = dev <= TOL
        failed = failed or not ok
        print("%s: static bed np%d vs %s over the first 5 contacts (steps 0-%d, %d episodes in all): "
              "max distance %.3g m (bound %.0e) %s; over all %d steps %.3g m"
              % (name, nprocs, what, last, len(eps), dev, TOL, "ok" if ok else "EXCEEDED", n, whole))

# Restart in the middle of a contact (the history must come back with the
# particle): the static bed resumed follows the frozen-atom bed resumed; a
# changed bed file is refused at the resume.
model = "model voigt tangential history"
ref = runs_history_frozen
eps = episodes(ref, beads)
k = (eps[2][0] + eps[2][1]) // 2
at = int(ref[k][0])
resumed = {}
for mode in ("frozen", "static"):
    folder = "%s/restart-%s" % (scratch, mode)
    fine_id = len(beads) + 1 if mode == "frozen" else 1
    demcase.run_liggghts(exe, folder, "static_bed_drop.in", {"fineId": fine_id, "steps": at},
                         files=files(beads, mode, model, "write_restart post/drop.restart"))
    demcase.run_liggghts(exe, folder, "static_bed_resume.in", {"fineId": fine_id, "steps": STEPS - at}, wipe=False)
    resumed[mode] = trace(folder, "fine_resumed.txt")
n = min(len(resumed["frozen"]), len(resumed["static"]))
dev = deviation(resumed["static"], resumed["frozen"], n - 1) if n else float("inf")
ok = n == STEPS - at and dev <= TOL
failed = failed or not ok
print("restart at step %d (inside contact episode 3, steps %d-%d): static bed resumed vs frozen-atom bed resumed "
      "over %d steps: max distance %.3g m (bound %.0e) %s" % (at, int(ref[eps[2][0]][0]), int(ref[eps[2][1]][0]), n, dev,
                                                             TOL, "ok" if ok else "EXCEEDED"))
folder = "%s/restart-static" % scratch
with open(folder + "/bed.data") as f:
    text = f.read()
with open(folder + "/bed.data", "w") as f:
    f.write(text.replace("\n1 1 ", "\n1 2 ", 1))
out = demcase.run_liggghts(exe, folder, "static_bed_resume.in", {"fineId": 1, "steps": 10}, wipe=False,
                           expect_failure=True)
refused = "is not the one the restart was written with" in out
failed = failed or not refused
print("resume with a changed bed file (bead 1's type): %s" % ("refused" if refused else "NOT refused"))
if failed:
    raise SystemExit("FAIL")
print("PASS")

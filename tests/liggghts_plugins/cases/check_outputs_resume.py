"""Case test: a LIGGGHTS run restarted on its own (read_restart, then the
same fixes) continues the clock and every output as the uninterrupted run
(the same two runs, without a restart file between them)
(outputs_resume.in: fines injected at 2000/s fall through two sensor planes
onto a floor). The restart is written at t = 0.062 s, where lower-plane
crossings since the last collection (t = 0.056 s) are not yet collected and
fines are in contact. The resumed run's CSV files (sensors, contact force, hold-up) must
be byte-identical to the uninterrupted run's, the clock must read the
restart time, and the injected count must continue (a consistency check of
the restart against the run without one; exact, as nothing else differs).
usage: check_outputs_resume.py EXE SCRATCH [NPROCS]"""
import os
import re
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
nprocs = int(sys.argv[3]) if len(sys.argv) > 3 else 1
dt, steps, at = 2e-6, 60000, 31000
files = ("sensors.csv", "contactforce.csv", "holdup.csv")


def tables(folder):
    return {name: open(os.path.join(folder, "post", name)).read() for name in files}


whole = os.path.join(scratch, "whole")
out_whole = demcase.run_liggghts(exe, whole, "outputs_resume.in", {"part": 0, "at": at, "steps": steps, "rest": steps - at},
                                 nprocs=nprocs)
split = os.path.join(scratch, "split")
demcase.run_liggghts(exe, split, "outputs_resume.in", {"part": 1, "at": at, "steps": steps, "rest": steps - at}, nprocs=nprocs)
first = tables(split)
out_resumed = demcase.run_liggghts(exe, split, "outputs_resume.in", {"part": 2, "at": at, "steps": steps, "rest": steps - at},
                                   nprocs=nprocs, wipe=False)
a, b = tables(whole), tables(split)
bad = []
for name in files:
    rows = a[name].splitlines()
    print("%s: %d rows uninterrupted, %d before the restart, %d after the resume; identical: %s"
          % (name, len(rows) - 1, len(first[name].splitlines()) - 1, len(b[name].splitlines()) - 1, a[name] == b[name]))
    if a[name] != b[name]:
        bad.append(name + " differs")
    if len(rows) < 5:
        bad.append(name + " has too few rows to decide")
sensors = [r.split(",") for r in a["sensors.csv"].splitlines()[1:]]
pending = [r for r in sensors if float(r[2]) > 0.056 and float(r[2]) < at * dt]
print("crossings of the lower plane between the last collection (t = 0.056 s) and the restart (t = %g s): %d"
      % (at * dt, len(pending)))
if not pending:
    bad.append("no crossing was pending at the restart: the test does not decide")
contacts = [int(r.split(",")[5]) for r in a["contactforce.csv"].splitlines()[1:]]
if max(contacts) == 0:
    bad.append("no contacts: the contact-force table does not decide")


def atoms(out):
    found = re.findall(r"with (\d+) atoms", out)
    return int(found[-1]) if found else -1


na, nb = atoms(out_whole), atoms(out_resumed)
print("atoms at the end: %d uninterrupted, %d resumed" % (na, nb))
if na != nb or na <= 0:
    bad.append("the injection did not continue alike")
# LIGGGHTS' special messages (a line after one error in five, read from a
# destroyed string) are off when the version string does not name the
# PUBLIC edition; the restart file carries that string
version = open(os.path.join(split, "post", "outputs.restart.%d" % at), "rb").read(4096)
print("version in the restart file: %s" % ("LIGGGHTS-Public" if b"LIGGGHTS-Public" in version else
                                          "LIGGGHTS-PUBLIC" if b"LIGGGHTS-PUBLIC" in version else "not found"))
if b"LIGGGHTS-PUBLIC" in version or b"LIGGGHTS-Public" not in version:
    bad.append("the version string still names the PUBLIC edition: LIGGGHTS' special messages are on")
if bad:
    print("FAIL: " + "; ".join(bad))
    sys.exit(1)
print("PASS")

"""Case test: tutorials/orifice/dem in smoke mode (copied to a scratch
folder, run with the liggghts-bedflow under test first on PATH).
Checks: passage.csv holds every position A-F for both K with member 0 and a
perturbed member; every fine crossed both sensor planes with a passing time
above the free-fall bound sqrt(2 h1/g)-sqrt(2 h2/g) between the planes from
the drop height (drops cannot pass faster than free fall); the 30-fine arch
case conserves particles (in prism + escaped = 30, none lost); the K = 100
run shows the advisor's warning.
usage: check_tutorial_orifice_dem.py EXE SCRATCH TUTORIAL"""
import csv
import math
import os
import shutil
import subprocess
import sys

exe, scratch, tutorial = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3]
case = os.path.join(scratch, "dem")
shutil.rmtree(scratch, ignore_errors=True)
shutil.copytree(tutorial, case, ignore=shutil.ignore_patterns("runs", "postProcessing", "log.*"))
root = os.path.abspath(os.path.join(tutorial, "..", "..", ".."))
env = dict(os.environ, PATH=os.path.dirname(exe) + os.pathsep + os.environ["PATH"], BEDFLOW_DIR=root)
proc = subprocess.run(["bash", os.path.join(case, "Allrun"), "--smoke"], stdout=subprocess.PIPE,
                      stderr=subprocess.STDOUT, env=env)
out = proc.stdout.decode("utf-8", "replace")
print(out[-2500:])
if proc.returncode != 0:
    raise SystemExit("FAIL: Allrun exited with %d" % proc.returncode)
rows = list(csv.DictReader(open(os.path.join(case, "postProcessing", "passage.csv"))))
g, z0, up, low = 9.81, 0.0675, 0.0605, 0.0095
bound = math.sqrt(2 * (z0 - low) / g) - math.sqrt(2 * (z0 - up) / g)
failures = []
for K in ("100", "10000"):
    for p in "ABCDEF":
        members = [r for r in rows if r["K"] == K and r["position"] == p]
        if sorted(r["member"] for r in members) != ["0", "1"]:
            failures.append("members of %s K %s" % (p, K))
        for r in members:
            if not r["passing_time"] or float(r["passing_time"]) < bound:
                failures.append("passing time %s K %s member %s: '%s' (bound %.4f s)"
                                % (p, K, r["member"], r["passing_time"], bound))
    arch = list(csv.DictReader(open(os.path.join(case, "postProcessing", "arch_K%s.csv" % K))))[-1]
    if int(arch["in_prism"]) + int(arch["escaped"]) != 30:
        failures.append("arch K %s: %s in prism + %s escaped != 30" % (K, arch["in_prism"], arch["escaped"]))
if "WARNING: fix bedflow/advisor" not in out:
    failures.append("advisor warning not shown")
if failures:
    raise SystemExit("FAIL: " + "; ".join(failures))
print("PASS (free-fall bound between the planes %.4f s)" % bound)

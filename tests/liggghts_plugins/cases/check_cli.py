"""Case test: liggghts-bedflow takes Debian liggghts' command line: -in, -log,
-echo, -var (index variables overridden), and -screen none (which crashes
LIGGGHTS 3.8 itself; the driver reads it as /dev/null).  The run must succeed,
write its log where -log says, echo the input there (-echo log) and use the
-var values (the logged pair style shows tension off).
usage: check_cli.py EXE SCRATCH"""
import os
import shutil
import subprocess
import sys

import demcase

exe, scratch = os.path.abspath(sys.argv[1]), sys.argv[2]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
for name in ("impact.in", "model_voigt.in", "partner_wall.in", "wall_voigt.in"):
    shutil.copy(os.path.join(demcase.HERE, name), scratch)
cmd = [exe, "-in", "impact.in", "-screen", "none", "-log", "my.log", "-echo", "log",
       "-var", "K", "100", "-var", "e", "0.5", "-var", "tension", "off", "-var", "dt", "1e-5",
       "-var", "partner", "wall", "-var", "steps", "50", "-var", "model", "voigt", "-var", "gamman", "0"]
proc = subprocess.run(cmd, cwd=scratch, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
log = open(os.path.join(scratch, "my.log"), encoding="utf-8", errors="replace").read() \
    if os.path.exists(os.path.join(scratch, "my.log")) else ""
checks = {
    "exit code 0": proc.returncode == 0,
    "nothing on the terminal with -screen none": proc.stdout.strip() == b"",
    "log written": "Loop time" in log,
    "-echo log echoes the input": "pair_style      gran model voigt tangential history tension off" in log,
}
for what, ok in checks.items():
    print("%-45s %s" % (what, "ok" if ok else "FAILED"))
if not all(checks.values()):
    print(proc.stdout.decode("utf-8", "replace")[-2000:])
    raise SystemExit("FAIL")
print("PASS")

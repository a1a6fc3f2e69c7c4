"""Case test: liggghts-bedflow takes Debian liggghts' command line: -in, -log,
-echo, -var (index variables overridden), and -screen none (which crashes
LIGGGHTS 3.8 itself; the driver reads it as /dev/null).  The run must succeed,
write its log where -log says, echo the input there (-echo log) and use the
-var values (the logged pair style shows tension off).
usage: check_cli.py EXE SCRATCH"""
import os
import subprocess
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
cmd = demcase.impact_command(exe, scratch, "my.log", "1e-5", 50, extra=("-echo", "log"))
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

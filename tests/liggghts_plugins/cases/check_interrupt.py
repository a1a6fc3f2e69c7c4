"""Case test: liggghts-bedflow stopped by SIGINT part-way through a run exits
non-zero (128 + 2) and says so, where LIGGGHTS ends the run early and would
exit 0. The run: the impact case with enough steps to last several seconds;
SIGINT once its log shows the run has started.
usage: check_interrupt.py EXE SCRATCH"""
import os
import signal
import subprocess
import sys
import time

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
cmd = demcase.impact_command(exe, scratch, "run.log", "1e-9", 200000000)
proc = subprocess.Popen(cmd, cwd=scratch, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
log = os.path.join(scratch, "run.log")
started = False
for _ in range(300):  # up to 30 s for the run to start
    time.sleep(0.1)
    if os.path.exists(log) and "Step" in open(log, errors="replace").read():
        started = True
        break
    if proc.poll() is not None:
        break
time.sleep(0.5)
if proc.poll() is None:
    proc.send_signal(signal.SIGINT)
try:
    out, _ = proc.communicate(timeout=60)
except subprocess.TimeoutExpired:
    proc.kill()
    out, _ = proc.communicate()
text = out.decode("utf-8", "replace")
checks = {
    "the run started before the signal": started,
    "exit code 128 + SIGINT (130)": proc.returncode == 130,
    "says it was stopped": "stopped by signal 2 (SIGINT)" in text,
}
for what, ok in checks.items():
    print("%-45s %s" % (what, "ok" if ok else "FAILED"))
if not all(checks.values()):
    print("exit code", proc.returncode)
    print(text[-2000:])
    raise SystemExit("FAIL")
print("PASS")

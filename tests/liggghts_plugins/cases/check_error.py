"""Case test: an input that must be refused (or warned about); the message
must contain every given text.

usage: check_error.py EXE SCRATCH --script S [--line L] [--var k=v ...]
                      --expect TEXT [--expect TEXT ...] [--must-run]
--line writes L into bad.in (included by the script); --must-run expects a
successful run whose output holds the texts (and none of --forbid)."""
import argparse

import demcase

p = argparse.ArgumentParser()
p.add_argument("exe")
p.add_argument("scratch")
p.add_argument("--script", required=True)
p.add_argument("--line", default="")
p.add_argument("--var", action="append", default=[])
p.add_argument("--expect", action="append", required=True)
p.add_argument("--forbid", action="append", default=[])
p.add_argument("--must-run", action="store_true")
a = p.parse_args()

variables = dict(v.split("=", 1) for v in a.var)
out = demcase.run_liggghts(a.exe, a.scratch, a.script, variables, expect_failure=not a.must_run,
                           files={"bad.in": a.line + "\n"})
errors = [l for l in out.splitlines() if l.startswith("ERROR")]
warnings = [l for l in out.splitlines() if l.startswith("WARNING")]
if not a.must_run and not errors:
    print(out[-3000:])
    raise SystemExit("FAIL: the input ran without an ERROR")
text = "\n".join(errors) if not a.must_run else out
missing = [t for t in a.expect if t not in text]
present = [t for t in a.forbid if t in out]
print((errors or warnings or ["(no message)"])[0])
if missing or present:
    raise SystemExit("FAIL: message lacks %s / holds %s" % (missing, present))
print("PASS")

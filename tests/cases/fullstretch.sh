#!/bin/bash
# A short stretch of a packed-bed case at the study's full scale (the whole
# column, its CFD step and fines rate), in a scratch copy; opt-in (./Alltest
# --with-full), since the full bed's pour alone takes a long time:
#   fullstretch.sh <case> <scratch folder> [simulated seconds, default 0.01] [Allrun args, e.g. -np 2]
# Checks the run's own outputs (mass balance, CSV headers: packedbed.py
# check, run by Allrun) and reports the throughput that docs/cluster.md
# extrapolates to the study's 30 s: CPU seconds per simulated second of the
# coupled run, from demPimpleFoam's ExecutionTime at its first and last step
# (ClockTime, the wall time, beside it)
# (the pour and the set-up are not in it). Writes <scratch>/throughput.csv.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
case="$1"; dst="$2"; stretch="${3:-0.01}"; shift 3 || shift $#
export BEDFLOW_END_TIME="$stretch"
np=1
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do [ "${args[$i]}" = -np ] && np="${args[$((i + 1))]}"; done
bash "$here/tutorial.sh" "tutorials/packedBed/$case" "$dst" --full "$@"
/usr/bin/python3 - "$dst" "$case" "$np" <<'PY'
import pathlib, re, sys
dst, case, np = pathlib.Path(sys.argv[1]), sys.argv[2], int(sys.argv[3])
log = (dst / "log.demPimpleFoam").read_text()
steps = re.findall(r"^Time = ([0-9.eE+-]+)\s*$.*?ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s",
                   log, re.M | re.S)
if len(steps) < 3:
    sys.exit("fullstretch: fewer than 3 CFD steps in log.demPimpleFoam")
# ExecutionTime is the process's CPU time, ClockTime the wall time: on a
# node of one's own they agree; on a shared machine the wall time is longer
t0, c0, w0 = map(float, steps[0]); t1, c1, w1 = map(float, steps[-1])
rate = (c1 - c0) / (t1 - t0)            # CPU s per simulated s
beads = sum(1 for _ in open(dst / "constant" / "bed.csv")) - 1
print(f"{case} full, {np} rank(s): {t1 - t0:g} s simulated in {c1 - c0:.1f} s of CPU time "
      f"({w1 - w0:.0f} s of wall time): {rate:.0f} CPU s per simulated s; the study's 30 s: "
      f"{rate * 30 * np / 3600:.1f} core-hours at this rank count ({beads} bed beads)")
(dst / "throughput.csv").write_text("case,ranks,simulated,cpu,wall,cpuPerSimulated,coreHours30s,beads\n"
                                    f"{case},{np},{t1 - t0:.6g},{c1 - c0:.6g},{w1 - w0:.6g},{rate:.6g},"
                                    f"{rate * 30 * np / 3600:.6g},{beads}\n")
PY

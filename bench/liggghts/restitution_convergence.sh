#!/bin/bash
# Measured restitution and contact duration of the voigt law against the
# exact solution, versus steps per contact (the integrator's own error).
# usage: bench/liggghts/restitution_convergence.sh [path/to/liggghts-bedflow]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
exe="${1:-$root/platforms/bin/liggghts-bedflow}"
scratch="${TMPDIR:-/tmp}/bedflow-bench-restitution"
for partner in wall sphere; do
  for tension in on off; do
    for e in 0.1 0.5 0.92 0.95 0.999; do
      for n in 20 50 200 1000; do
        /usr/bin/python3 "$root/tests/liggghts_plugins/cases/check_impact.py" "$exe" "$scratch" \
          --partner $partner --e $e --tension $tension --steps-per-contact $n --report-only | tail -1
      done
    done
  done
done

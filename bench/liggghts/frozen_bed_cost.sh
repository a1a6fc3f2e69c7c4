#!/bin/bash
# What a ~100,000-particle frozen bed adds to the cost of the fines
# (goal: at most 2x the same fines without it), and what excluding
# frozen-frozen pairs from the neighbour lists buys.  One core; each case
# runs REPEAT times and the best time is kept (the machine is shared).
# usage: bench/liggghts/frozen_bed_cost.sh [STEPS] [REPEAT]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
exe="${LIGGGHTS_BEDFLOW:-$here/../../platforms/bin/liggghts-bedflow}"
steps="${1:-2000}"; repeat="${2:-3}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cp "$here"/in.frozen "$here"/bed_*.in "$work"/
cd "$work"
run() {  # label bed exclude -> prints the best loop time
  local best=1e9 line
  for r in $(seq "$repeat"); do
    "$exe" -in in.frozen -var bed "$2" -var exclude "$3" -var steps "$steps" -log log.$1 -screen /dev/null
    line=$(grep "Loop time" log.$1 | tail -1)
    best=$(python3 -c "print(min($best, $(echo "$line" | awk '{print $4}')))")
  done
  echo "$1: $(echo "$line" | sed 's/.* for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 steps, \2 atoms/'):" \
       "best of $repeat $best s" 1>&2
  echo "$best"
}
t_alone=$(run fines_alone no yes)
t_bed=$(run fines_with_bed yes yes)
t_noex=$(run fines_with_bed_no_exclusion yes no)
python3 -c "print('frozen bed / fines alone: %.2f (goal <= 2); without the frozen-pair exclusion: %.2f' % ($t_bed/$t_alone, $t_noex/$t_alone))"

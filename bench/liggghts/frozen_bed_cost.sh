#!/bin/bash
# What a ~100,000-particle frozen bed adds to the cost of the fines
# (goal: at most 2x the same fines without it), and what excluding
# frozen-frozen pairs from the neighbour lists buys.  One core.
# usage: bench/liggghts/frozen_bed_cost.sh [STEPS]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
exe="${LIGGGHTS_BEDFLOW:-$here/../../platforms/bin/liggghts-bedflow}"
steps="${1:-2000}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cp "$here"/in.frozen "$here"/bed_*.in "$work"/
cd "$work"
run() {  # label bed exclude
  "$exe" -in in.frozen -var bed "$2" -var exclude "$3" -var steps "$steps" -log log.$1 -screen /dev/null
  local line; line=$(grep "Loop time" log.$1 | tail -1)
  echo "$line" | awk '{print $4}'
  echo "$1: $(echo "$line" | sed 's/.* for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 steps, \2 atoms/'):" \
       "$(echo "$line" | awk '{print $4}') s" 1>&2
}
t_alone=$(run fines_alone no yes)
t_bed=$(run fines_with_bed yes yes)
t_noex=$(run fines_with_bed_no_exclusion yes no)
python3 -c "print('frozen bed / fines alone: %.2f (goal <= 2); without the frozen-pair exclusion: %.2f' % ($t_bed/$t_alone, $t_noex/$t_alone))"

#!/bin/bash
# Speed of voigt relative to LIGGGHTS' own hooke/stiffness on 10,000 spheres
# (goal: >= 0.95).  One core; each model runs REPEAT times, the best is kept.
# usage: bench/liggghts/voigt_vs_hooke.sh [STEPS] [REPEAT]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
exe="${LIGGGHTS_BEDFLOW:-$here/../../platforms/bin/liggghts-bedflow}"
steps="${1:-2000}"; repeat="${2:-3}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cp "$here"/in.speed "$here"/model_*.in "$work"/
cd "$work"
declare -A best
for model in voigt hooke_stiffness; do
  best[$model]=1e9
  for r in $(seq "$repeat"); do
    "$exe" -in in.speed -var model $model -var steps "$steps" -log log.$model -screen /dev/null
    t=$(grep "Loop time" log.$model | tail -1 | awk '{print $4}')
    n=$(grep "Loop time" log.$model | tail -1 | sed 's/.* with \([0-9]*\) atoms.*/\1/')
    best[$model]=$(python3 -c "print(min(${best[$model]}, $t))")
  done
  echo "$model: best loop time $(printf %.3f ${best[$model]}) s for $steps steps of $n atoms:" \
       "$(python3 -c "print('%.3g' % ($n*$steps/${best[$model]}/1e6))") million particle-steps/s"
done
python3 -c "print('speed of voigt relative to hooke/stiffness: %.3f (goal >= 0.95)' % (${best[hooke_stiffness]}/${best[voigt]}))"

#!/bin/bash
# A tutorial copied out of the tree and run without `source etc/bashrc`
# (BEDFLOW_DIR unset) cannot find bin/tools/RunFunctions: its Allrun must
# stop at once, non-zero, saying what to source, and print no results.
#   runfunctions_missing.sh <scratch folder>
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
work="$1"
rm -rf "$work"; mkdir -p "$work"
fail=0
for tut in validation/settling validation/hinderedSettling validation/periodicMomentum packedBed/case2; do
    name="${tut//\//_}"
    # three levels deep, as in the tree, so that ../../.. is a folder
    # without bin/tools
    dst="$work/a/b/$name"
    mkdir -p "$work/a/b"
    cp -r "$root/tutorials/$tut" "$dst"
    [ "$tut" = packedBed/case2 ] && { mkdir -p "$work/a/common"; cp -r "$root/tutorials/packedBed/common/." "$work/a/common/"; }
    out=$(cd "$dst" && env -u BEDFLOW_DIR PATH=/usr/bin:/bin timeout 60 ./Allrun --smoke 2>&1); rc=$?
    if [ "$rc" -eq 0 ]; then
        echo "FAIL  $tut: Allrun exited 0 without RunFunctions"; fail=1
    elif ! grep -q "etc/bashrc" <<< "$out"; then
        echo "FAIL  $tut: exit $rc, but the message does not say to source etc/bashrc:"; echo "$out" | tail -5; fail=1
    elif grep -q "command not found\|^Results" <<< "$out"; then
        echo "FAIL  $tut: exit $rc, but it went on after the missing RunFunctions:"; echo "$out" | tail -5; fail=1
    else
        echo "ok    $tut: exit $rc: $(grep -m1 'etc/bashrc' <<< "$out")"
    fi
done
exit "$fail"

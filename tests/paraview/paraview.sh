#!/bin/bash
# The ParaView test: real ParaView (Debian's pvpython, under Xvfb) loads a
# finished packed-bed case, reads its holdUp field, checks it against the
# CSV aggregate and saves a PNG (check_holdup.py says what is checked).
#   paraview.sh <finished case folder> <png>
# Exits 77 (CTest: skipped) when ParaView is not installed
# (./Alltest --no-paraview).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if ! command -v pvpython > /dev/null || ! command -v xvfb-run > /dev/null; then
    echo "paraview.sh: pvpython or xvfb-run not installed (etc/install-dependencies --with-paraview): skipped"
    exit 77
fi
[ -d "$1" ] || { echo "paraview.sh: no case folder $1" >&2; exit 1; }
rm -f "$2"
# pvpython's first X connection sometimes fails at random ("bad X server
# connection", SIGABRT, in VTK's render window: a known ParaView-under-Xvfb
# flake, seen in 2 to 5 of 10 runs of a bare pvpython render
# on a loaded machine, also on a long-running Xvfb, never under strace, so
# a race). Such a run is started again, at most 5 times. A check that
# fails is not retried (its numbers would be the same).
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3 4 5; do
    xvfb-run -a pvpython "$here/check_holdup.py" "$1" "$2" > "$log" 2>&1
    rc=$?
    if [ "$rc" != 0 ] && grep -q "bad X server connection" "$log" && [ "$attempt" -lt 5 ]; then
        echo "paraview.sh: Xvfb refused the connection (attempt $attempt); starting again"
        sleep 1
        continue
    fi
    cat "$log"
    exit "$rc"
done

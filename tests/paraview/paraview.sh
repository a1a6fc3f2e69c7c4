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
xvfb-run -a pvpython "$here/check_holdup.py" "$1" "$2"

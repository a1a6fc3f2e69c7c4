#!/bin/bash
# Case test: tutorials/smoke/channel, serial against plane Poiseuille flow,
# and 2 MPI ranks (decomposePar + mpirun) against the serial run.
#   channel.sh <scratch-folder> [serial|parallel]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
work="$1"; mode="${2:-serial}"
run() {   # run <name> [Allrun args]
    local name="$1"; shift
    bash "$here/tutorial.sh" tutorials/smoke/channel "$work/$name" "$@"
}
case "$mode" in
    serial)
        run serial
        /usr/bin/python3 "$here/check_poiseuille.py" "$work/serial" ;;
    parallel)
        [ -d "$work/serial/postProcessing" ] || run serial
        run np2 -np 2
        /usr/bin/python3 "$here/compare_probes.py" "$work/serial" "$work/np2" p 1e-8
        /usr/bin/python3 "$here/compare_probes.py" "$work/serial" "$work/np2" U 1e-8 ;;
    *) echo "channel.sh: mode must be serial or parallel, got '$mode'" >&2; exit 2 ;;
esac

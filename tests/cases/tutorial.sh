#!/bin/bash
# Runs a tutorial in a scratch copy (the source tree stays clean):
#   tutorial.sh <tutorial folder, relative to the repo> <scratch folder> [Allrun args]
# The tutorial's Allrun does its own checks and exits non-zero when they fail.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
src="$BEDFLOW_DIR/$1"; dst="$2"; shift 2
[ -x "$src/Allrun" ] || { echo "tutorial.sh: no Allrun in $src" >&2; exit 2; }
rm -rf "$dst"; mkdir -p "$(dirname "$dst")"
cp -r "$src" "$dst"
"$dst/Allclean" > /dev/null
"$dst/Allrun" "$@"

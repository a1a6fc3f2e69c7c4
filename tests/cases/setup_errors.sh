#!/bin/bash
# The set-up scripts fail with clear messages:
#  1. packages missing and not root: the exact apt-get line is printed;
#  2. no network to the package mirror: the failing step is named;
#  3. sourcing etc/bashrc before the kit exists: says what to run, returns 1
#     without closing the shell.
# Each check greps for the message a user needs; exit 1 on the first miss.
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
work="$1"; rm -rf "$work"; mkdir -p "$work"; chmod 755 "$work"
fails=0
expect() {   # expect <what> <pattern> <file>
    if grep -q -- "$2" "$3"; then echo "ok: $1"
    else echo "FAIL: $1: no '$2' in:"; cat "$3"; fails=$((fails+1)); fi
}

# 1. not root, a package missing (a name that cannot exist)
if [ "$(id -u)" -eq 0 ] && id nobody >/dev/null 2>&1; then
    mkdir -p "$work/kit1" && chown nobody "$work/kit1"
    runuser -u nobody -- env BEDFLOW_KIT_DIR="$work/kit1" \
        BEDFLOW_EXTRA_PACKAGES=bedflow-no-such-package \
        "$root/etc/install-dependencies" --packages-only > "$work/1.out" 2>&1
    rc=$?
    [ $rc -eq 1 ] && echo "ok: exit code 1" || { echo "FAIL: exit code $rc"; fails=$((fails+1)); }
    expect "names the missing package" "missing: bedflow-no-such-package" "$work/1.out"
    expect "prints the apt-get line" "apt-get install -y --no-install-recommends bedflow-no-such-package" "$work/1.out"
else
    echo "skip 1: needs root to run as user 'nobody'"
fi

# 2. root, a package missing, and the mirror unreachable: apt reads a
#    sources list that points at a closed local port (own lists folder, so
#    the machine's package lists are untouched)
if [ "$(id -u)" -eq 0 ]; then
    mkdir -p "$work/apt/lists/partial" "$work/apt/parts"
    echo "deb http://127.0.0.1:9/debian bookworm main" > "$work/apt/sources.list"
    cat > "$work/apt/apt.conf" <<CONF
Dir::Etc::sourcelist "$work/apt/sources.list";
Dir::Etc::sourceparts "$work/apt/parts";
Dir::State::Lists "$work/apt/lists";
Acquire::Retries "0";
CONF
    APT_CONFIG="$work/apt/apt.conf" BEDFLOW_KIT_DIR="$work/kit2" \
        BEDFLOW_EXTRA_PACKAGES=bedflow-no-such-package \
        "$root/etc/install-dependencies" --packages-only > "$work/2.out" 2>&1
    rc=$?
    [ $rc -eq 1 ] && echo "ok: exit code 1" || { echo "FAIL: exit code $rc"; fails=$((fails+1)); }
    expect "names the failing step" "FAILED at step 'apt-get update'" "$work/2.out"
    expect "says why" "no network to the package mirror" "$work/2.out"
else
    echo "skip 2: needs root"
fi

# 3. etc/bashrc before the kit exists
bash -c "BEDFLOW_KIT_DIR='$work/nokit' source '$root/etc/bashrc'; echo \"returned \$?\"" > "$work/3.out" 2>&1
expect "bashrc returns 1 and the shell goes on" "returned 1" "$work/3.out"
expect "bashrc says what to run" "run '.*etc/install-dependencies'" "$work/3.out"

# Unknown options are errors that list the allowed ones
"$root/etc/install-dependencies" --bogus > "$work/4.out" 2>&1
expect "unknown option rejected" "unknown option '--bogus'. Allowed:" "$work/4.out"
"$root/Allwmake" --bogus > "$work/5.out" 2>&1
expect "Allwmake unknown option rejected" "unknown option '--bogus'. Allowed:" "$work/5.out"

[ $fails -eq 0 ]

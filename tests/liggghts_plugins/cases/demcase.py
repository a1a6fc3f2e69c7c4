"""Helpers of the LIGGGHTS case tests: run liggghts-bedflow in a scratch
folder, read its outputs, and the exact solutions of the linear
spring-dashpot impact used as references (written here, independently of the
C++ kernel in liggghts_plugins/contact/voigt_law.h)."""
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run_liggghts(exe, scratch, script, variables, nprocs=1, expect_failure=False, files=None, wipe=True):
    """Runs `exe -in script -var k v ...` in `scratch` (wiped first) with the
    case files of this folder (and `files`, name -> text); returns the text of
    the screen output."""
    exe = os.path.abspath(exe)
    if wipe:
        shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch, exist_ok=True)
    for name in os.listdir(HERE):
        if name.endswith(".in") or name.endswith(".stl"):
            shutil.copy(os.path.join(HERE, name), scratch)
    for name, text in (files or {}).items():
        with open(os.path.join(scratch, name), "w") as f:
            f.write(text)
    cmd = [exe, "-in", script, "-log", "log.liggghts", "-echo", "none"]
    for key, value in variables.items():
        cmd += ["-var", key, str(value)]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    proc = subprocess.run(cmd, cwd=scratch, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          env=env, timeout=1800)
    output = proc.stdout.decode("utf-8", errors="replace")
    # the sanitized driver (liggghts-bedflow-asan): any report fails the
    # test, also where the input is meant to be refused
    # and valgrind's memcheck (valgrind_liggghts.sh)
    # (exit code 99: valgrind_liggghts.sh's --error-exitcode; a run killed
    # before valgrind's summary still shows its reports)
    if "ERROR: AddressSanitizer" in output or "runtime error:" in output or proc.returncode == 99 or \
            re.search(r"ERROR SUMMARY: [1-9]|==\d+== (Invalid (read|write|free)|Conditional jump|Use of uninitialised|"
                      r"Mismatched free|Source and destination overlap)", output):
        sys.stdout.write(output[-6000:])
        raise SystemExit("FAIL: a sanitizer report from %s" % " ".join(cmd))
    own = "\n".join(l for l in output.splitlines() if not re.match(r"==\d+==", l))  # without valgrind's lines
    failed = proc.returncode != 0 or "ERROR" in own
    if failed and not expect_failure:
        sys.stdout.write(output[-4000:])
        raise SystemExit("FAIL: %s exited with %d" % (" ".join(cmd), proc.returncode))
    return output


def impact_command(exe, scratch, log, dt, steps, extra=()):
    """A fresh `scratch` holding the impact case's files, and the command
    line of liggghts-bedflow running it (voigt, K 100 N/m, e 0.5, no
    tension, against a wall) for `steps` steps of `dt`, logging to `log`,
    with the options `extra` before the variables."""
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    for name in ("impact.in", "model_voigt.in", "partner_wall.in", "wall_voigt.in"):
        shutil.copy(os.path.join(HERE, name), scratch)
    return [os.path.abspath(exe), "-in", "impact.in", "-screen", "none", "-log", log, *extra,
            "-var", "K", "100", "-var", "e", "0.5", "-var", "tension", "off", "-var", "dt", str(dt),
            "-var", "partner", "wall", "-var", "steps", str(steps), "-var", "model", "voigt",
            "-var", "gamman", "0"]


def read_table(path):
    """Whitespace table with a title line starting with a name (fix print)."""
    rows = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts or parts[0].startswith("#"):
                continue
            try:
                rows.append([float(p) for p in parts])
            except ValueError:
                continue  # title line
    return rows


# --- exact solutions of the linear spring-dashpot impact -------------------
# m* u'' + eta u' + K u = 0, u(0) = 0, u'(0) = v0,
# eta = 2 zeta sqrt(m* K), zeta = -ln e / sqrt(pi^2 + ln^2 e)  (spec 1.1).

def damping_ratio(e):
    return -math.log(e) / math.sqrt(math.pi ** 2 + math.log(e) ** 2)


def impact_exact(K, e, meff, tension):
    """(restitution, contact duration) of one impact. With tension the contact
    lasts pi/omega_d and returns e; without it, it ends when K u + eta u' = 0
    (Schwager & Poeschel 2007)."""
    z = damping_ratio(e)
    w0 = math.sqrt(K / meff)
    wd = w0 * math.sqrt(1 - z * z)
    if tension:
        return e, math.pi / wd
    phase = math.pi - math.atan2(2 * z * math.sqrt(1 - z * z), 1 - 2 * z * z)
    t = phase / wd
    ent = math.exp(-z * w0 * t) * abs(math.cos(phase) - z / math.sqrt(1 - z * z) * math.sin(phase))
    return ent, t


def sphere_mass(d, rho):
    return rho * math.pi / 6.0 * d ** 3


def read_table_csv(path):
    """Numeric rows of a CSV file with a header line."""
    rows = []
    with open(path) as f:
        next(f)
        for line in f:
            if line.strip():
                rows.append([float(x) for x in line.split(",")])
    return rows

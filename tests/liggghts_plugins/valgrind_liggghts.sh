#!/bin/sh
# liggghts-bedflow under valgrind's memcheck, for the long tier: Debian's
# libliggghts is not built with the sanitizers, so memcheck is what checks
# LIGGGHTS' own code on bedflow's inputs (Open MPI's known reports are
# suppressed with its own file). demcase.py fails the test on any error it
# reports ("ERROR SUMMARY" above 0).
#   BEDFLOW_VALGRIND_EXE=<liggghts-bedflow> valgrind_liggghts.sh [its arguments]
supp=/usr/share/openmpi/openmpi-valgrind.supp
if [ -f "$supp" ]; then
    exec valgrind --tool=memcheck --error-exitcode=99 --leak-check=no --suppressions="$supp" "$BEDFLOW_VALGRIND_EXE" "$@"
fi
exec valgrind --tool=memcheck --error-exitcode=99 --leak-check=no "$BEDFLOW_VALGRIND_EXE" "$@"

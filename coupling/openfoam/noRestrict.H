// Included first in every translation unit that uses OpenFOAM's fields,
// before any OpenFOAM header.
//
// OpenFOAM v1912's field loops mark their pointers __restrict__, yet its tmp
// arithmetic reuses an operand's storage for the result: in fvc::reconstruct,
// inv(T) & v writes into v. With GCC 12 a component of the result is then
// computed from components already overwritten, so reconstruct was wrong on
// every cell whose face-area tensor is not diagonal (every non-orthogonal
// cell) and the face-flux corrector diverged there within a few steps.
// Debian's own solvers are built differently and are not affected; ours drop
// the qualifier (tests/cases/nonorthogonal.sh checks the result against
// DPMFoam and pimpleFoam on a sheared mesh).
#ifndef bedflowNoRestrict_H
#define bedflowNoRestrict_H
#define __restrict__
#endif

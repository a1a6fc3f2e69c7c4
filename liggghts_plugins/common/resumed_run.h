// Whether a LIGGGHTS run continues an earlier one, for the output fixes
// that then keep the earlier rows of their CSV files.
#ifndef BEDFLOW_RESUMED_RUN_H
#define BEDFLOW_RESUMED_RUN_H

#include "input.h"
#include "variable.h"

namespace bedflow
{

//- True when the fix's restart() ran (pass the flag it set: LIGGGHTS clears
//  recent_restart before the fixes' setup), or when the script defines the
//  variable bedflowResume. demPimpleFoam defines it when it resumes the DEM
//  from a restart file, so that a fix whose state the file lacks (one
//  written before the fix stored any) continues its table too.
inline bool continuesEarlierRun(bool restored, LAMMPS_NS::Input& input)
{
    char name[] = "bedflowResume";
    return restored || input.variable->find(name) >= 0;
}

}  // namespace bedflow

#endif

// Whether a LIGGGHTS run continues an earlier one, for the output fixes
// that then keep the earlier rows of their CSV files.
#ifndef BEDFLOW_RESUMED_RUN_H
#define BEDFLOW_RESUMED_RUN_H

#include "input.h"
#include "variable.h"

namespace bedflow
{

//- True when LIGGGHTS restored the fix's state from a restart file (pass
//  recent_restart or a flag the fix's restart() set: LIGGGHTS clears
//  recent_restart before the fixes' setup), or when the script defines the variable
//  bedflowResume. demPimpleFoam defines it when it resumes the DEM from a
//  restart file: there the fixes are made after read_restart and LIGGGHTS
//  does not mark them restored.
inline bool continuesEarlierRun(int recentRestart, LAMMPS_NS::Input& input)
{
    char name[] = "bedflowResume";
    return recentRestart || input.variable->find(name) >= 0;
}

}  // namespace bedflow

#endif

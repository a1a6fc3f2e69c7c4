// The one place where bedflow reaches private members of LIGGGHTS 3.8.
//
// Why: Modify::fix_map and Modify::compute_map, the tables that map a style
// keyword to its creator, are private in LIGGGHTS 3.8 (unlike
// Force::pair_map), and Debian's library cannot be rebuilt with our styles
// compiled in.  Registering a fix or compute at run time needs to insert one
// entry into those maps, nothing more.  No other file may touch private
// members; everything else goes through public LIGGGHTS interfaces.
#ifndef BEDFLOW_LIGGGHTS_PRIVATE_ACCESS_H
#define BEDFLOW_LIGGGHTS_PRIVATE_ACCESS_H

#include <map>
#include <string>

namespace LAMMPS_NS
{
class LAMMPS;
class Fix;
class Compute;
class Modify;
}

namespace bedflow
{

using FixCreator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);
using ComputeCreator = LAMMPS_NS::Compute* (*)(LAMMPS_NS::LAMMPS*, int, int, char**);

//- Adds (or replaces) the creator of fix style `keyword` in `modify`.
void addFixStyle(LAMMPS_NS::Modify& modify, const std::string& keyword, FixCreator creator);

//- Adds (or replaces) the creator of compute style `keyword` in `modify`.
void addComputeStyle(LAMMPS_NS::Modify& modify, const std::string& keyword, ComputeCreator creator);

}  // namespace bedflow

#endif

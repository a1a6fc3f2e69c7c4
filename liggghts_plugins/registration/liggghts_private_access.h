// The one place where bedflow reaches private members of LIGGGHTS 3.8.
//
// Why: Modify::fix_map, the table that maps a fix keyword to its creator, is
// private in LIGGGHTS 3.8 (unlike Force::pair_map), and Debian's library
// cannot be rebuilt with our styles compiled in.  Registering a fix at run
// time needs to insert one entry into that map, nothing more.  (A compute
// would need Modify::compute_map the same way; bedflow has none yet.)
// No other file may touch private members; everything else goes through
// public LIGGGHTS interfaces.
#ifndef BEDFLOW_LIGGGHTS_PRIVATE_ACCESS_H
#define BEDFLOW_LIGGGHTS_PRIVATE_ACCESS_H

#include <map>
#include <string>

namespace LAMMPS_NS
{
class LAMMPS;
class Fix;
class Modify;
}

namespace bedflow
{

using FixCreator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);

//- Adds (or replaces) the creator of fix style `keyword` in `modify`.
void addFixStyle(LAMMPS_NS::Modify& modify, const std::string& keyword, FixCreator creator);

}  // namespace bedflow

#endif

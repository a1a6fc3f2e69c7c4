// Repaired stand-in for Debian's fix_insert_stream_predefined.h, which
// derives from FixInsertStream without including its declaration and so does
// not compile.  pair_gran_base.h only needs the class name and copy_history().
// Linked into the include overlay in place of the shipped header.
#ifndef BEDFLOW_FIX_INSERT_STREAM_PREDEFINED_H
#define BEDFLOW_FIX_INSERT_STREAM_PREDEFINED_H

#include "fix_insert_stream.h"

namespace LAMMPS_NS
{
class FixInsertStreamPredefined : public FixInsertStream
{
public:
    void copy_history(const int, const int, double* const) const {}
};
}

#endif

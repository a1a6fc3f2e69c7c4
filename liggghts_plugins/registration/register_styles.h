// Registers every LIGGGHTS style of bedflow into a LIGGGHTS instance.
#ifndef BEDFLOW_REGISTER_STYLES_H
#define BEDFLOW_REGISTER_STYLES_H

namespace LAMMPS_NS
{
class LAMMPS;
}

namespace bedflow
{

//- Registers the rows of the style table (registration/style_table.cpp)
//  into the contact-model, pair, wall and fix factories of `lmp`.
//  Call once per LIGGGHTS instance, before its input is read.
void registerStyles(LAMMPS_NS::LAMMPS* lmp);

}  // namespace bedflow

#endif

// fix ID FINES bedflow/holdupgrid grid nx ny nz every N folder DIR
//         [bounds xlo xhi ylo yhi zlo zhi]
//
// Local hold-up of group FINES on a regular grid (default bounds: the
// simulation box): per cell, the volume of the fines whose centre lies in
// the cell over the cell's volume, in vol % (centre-based: a fine is counted
// whole in one cell, so cells must be several fines wide for a smooth field).
// Every N steps writes DIR/holdup_<step>.vtk, legacy VTK STRUCTURED_POINTS
// with the cell field holdUp, for ParaView.
#ifndef BEDFLOW_FIX_HOLDUP_GRID_H
#define BEDFLOW_FIX_HOLDUP_GRID_H

#include "fix.h"

#include <string>

namespace bedflow
{

class FixHoldupGrid : public LAMMPS_NS::Fix
{
public:
    FixHoldupGrid(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void setup(int) override;
    void end_of_step() override;

private:
    void write();

    int n_[3] = {0, 0, 0};
    double lo_[3] = {0.0, 0.0, 0.0};
    double hi_[3] = {0.0, 0.0, 0.0};
    bool boxBounds_ = true;
    std::string folder_;
    long lastStep_ = -1;
};

}  // namespace bedflow

#endif

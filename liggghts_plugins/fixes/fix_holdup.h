// fix ID FINES bedflow/holdup bands n z0 z1 ... zn [area A | diameter D | box]
//         [basis total|void] [bed BEDGROUP] every N file PATH
//
// Hold-up of the particles of group FINES in n axial bands (z0 < z1 < ... < zn):
//   holdUp_k = V_fines,k / V_k  in vol %,
// V_fines,k the volume of the fines' spheres inside band k (spheres cut by
// the band planes are counted by the part inside), V_k the band's volume:
//   basis total (default, the study's definition): A (z_k - z_{k-1})
//   basis void: A (z_k - z_{k-1}) minus the volume of BEDGROUP's spheres in the band.
// A: `area A` [m2], `diameter D` (a column of diameter D), or `box` (the
// simulation box's x-y cross-section, the default).
// Writes PATH (CSV): time[s],band1[vol%],...,bandn[vol%] every N steps; a run
// resumed from a restart file (read_restart, then this fix with the same ID)
// continues it: the rows before the restart time are kept.
#ifndef BEDFLOW_FIX_HOLDUP_H
#define BEDFLOW_FIX_HOLDUP_H

#include "fix.h"

#include "common/csv_file.h"

#include <string>
#include <vector>

namespace bedflow
{

class FixHoldup : public LAMMPS_NS::Fix
{
public:
    FixHoldup(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void init() override;
    void setup(int) override;
    void end_of_step() override;

    //- Hold-up of band k [vol %] at the last evaluation.
    double compute_vector(int k) override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;

private:
    bool restored_ = false;  //- restart() restored this fix (LIGGGHTS clears recent_restart before setup)
    void evaluate();

    std::vector<double> edges_;
    double area_ = -1.0;  //- < 0: the box cross-section
    bool voidBasis_ = false;
    int bedGroupBit_ = 0;
    std::string path_;
    CsvFile csv_;
    std::vector<double> holdUp_;
    long lastStep_ = -1;  //- step of the last row (no duplicate rows between runs)
};

}  // namespace bedflow

#endif

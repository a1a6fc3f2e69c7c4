// fix ID FINES bedflow/massbalance every N file PATH [region R]
//         [outlet above|below Z]
//
// Mass balance of the particles of group FINES, exact:
//   injected + initial = present + escaped
// `injected`: the totals of all bedflow/inject fixes; `inBed`: the FINES
// inside region R (all FINES without region); `escaped`: the FINES removed
// through the outlet plane (centre above/below Z), deleted when they cross it.
// Restart: the escaped totals are kept in LIGGGHTS' restart file; a run that
// reads it (read_restart, then this fix with the same ID) continues PATH: the
// rows before the restart time are kept, the later ones written again.
// Writes PATH (CSV) every N steps:
//   time[s],injected[kg],inBed[kg],escaped[kg],present[kg],
//   injectedCount,inBedCount,escapedCount,presentCount
#ifndef BEDFLOW_FIX_MASS_BALANCE_H
#define BEDFLOW_FIX_MASS_BALANCE_H

#include "fix.h"

#include "common/csv_file.h"

#include <string>

namespace LAMMPS_NS
{
class Region;
}

namespace bedflow
{

class FixMassBalance : public LAMMPS_NS::Fix
{
public:
    FixMassBalance(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void init() override;
    void setup(int) override;
    void pre_exchange() override;
    void end_of_step() override;
    //- 1 injected, 2 inBed, 3 escaped, 4 present [kg]
    double compute_vector(int i) override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;

private:
    bool restored_ = false;  //- restart() restored this fix (LIGGGHTS clears recent_restart before setup)
    void removeEscaped();
    void evaluate();

    LAMMPS_NS::Region* region_ = nullptr;
    int outlet_ = 0;  //- 0 none, +1 above, -1 below
    double outletZ_ = 0.0;
    std::string path_;
    CsvFile csv_;

    double escapedMass_ = 0.0;
    long escapedCount_ = 0;
    double values_[4] = {0.0, 0.0, 0.0, 0.0};
    long lastStep_ = -1;
};

}  // namespace bedflow

#endif

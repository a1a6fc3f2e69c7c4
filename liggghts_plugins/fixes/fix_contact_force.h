// fix ID GROUP bedflow/contactforce every N file PATH
//
// The particle-particle contact force on GROUP (e.g. the fixed coarse
// spheres) summed over its particles, and the number of contacts its
// particles take part in, vs time.  Writes PATH (CSV) every N steps:
//   time[s],Fx[N],Fy[N],Fz[N],F[N],contacts
// It reads the forces right after LIGGGHTS' granular pair computed them, so
// it must come before every fix that adds or removes forces (walls, gravity,
// bedflow/frozen's fix freeze, coupling): it refuses to run otherwise and
// names the fix to move.  Wall contacts are therefore not included.  A run
// resumed from a restart file keeps the rows before its restart time.
#ifndef BEDFLOW_FIX_CONTACT_FORCE_H
#define BEDFLOW_FIX_CONTACT_FORCE_H

#include "fix.h"

#include "common/csv_file.h"

#include <string>

namespace bedflow
{

class FixContactForce : public LAMMPS_NS::Fix
{
public:
    FixContactForce(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;
    void init() override;
    void init_list(int, LAMMPS_NS::NeighList* list) override;
    void setup(int) override;
    void post_force(int) override;
    //- 1-3 force components [N], 4 its magnitude [N], 5 contacts
    double compute_vector(int i) override;

private:
    bool restored_ = false;  //- restart() restored this fix (LIGGGHTS clears recent_restart before setup)
    void measure();

    LAMMPS_NS::NeighList* list_ = nullptr;
    std::string path_;
    CsvFile csv_;
    double values_[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
    long lastStep_ = -1;  //- step of the last row (a run's set-up repeats the last step)
};

}  // namespace bedflow

#endif

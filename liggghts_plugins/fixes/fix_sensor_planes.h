// fix ID GROUP bedflow/sensors upper Z1 lower Z2 file PATH [every N]
//
// Two horizontal sensor planes (the experiment's laser sheets), Z1 > Z2.
// For each particle of GROUP: the time it first crosses the upper plane
// going down, the time it first crosses the lower plane after that, and the
// passing time between them.  Crossing times are interpolated inside the
// step from the drift x(n+1) = x(n) + dt v(n+1/2) of velocity-Verlet
// integrators.  Writes PATH (CSV), a row per particle once it has crossed
// both planes: id,t_upper[s],t_lower[s],passing_time[s]
// (events are collected on rank 0 every N steps, default 100, and at the
// end of each run).  A run resumed from a restart file (read_restart, then
// this fix with the same ID) continues the crossings and keeps the rows
// written before it.
#ifndef BEDFLOW_FIX_SENSOR_PLANES_H
#define BEDFLOW_FIX_SENSOR_PLANES_H

#include "fix.h"

#include "common/csv_file.h"

#include <map>
#include <string>
#include <vector>

namespace bedflow
{

class FixSensorPlanes : public LAMMPS_NS::Fix
{
public:
    FixSensorPlanes(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;
    void setup(int) override;
    void post_integrate() override;
    void end_of_step() override;
    void post_run() override;
    //- 1 particles that crossed both planes, 2 mean passing time [s]
    double compute_vector(int i) override;

private:
    void collect();

    double upper_ = 0.0;
    double lower_ = 0.0;
    std::string path_;
    CsvFile csv_;
    std::vector<double> events_;          //- local: tag, plane (1 upper, 0 lower), time
    std::map<long, double> upperTimes_;   //- rank 0: first upper crossing per tag
    std::map<long, double> passed_;       //- rank 0: passing time per tag (written)
    bool restored_ = false;               //- the state came from a restart file
};

}  // namespace bedflow

#endif

// The DEM clock kept in a fix's restart state.
//
// LIGGGHTS 3.8 keeps the step count in a restart file but not the time:
// after read_restart the clock reads 0 s at the restored step, and whatever
// is timed (injection, the time column of every output) would start over.
// The injection and output fixes store the time with their state and set
// the clock back when they are restored at that step.
#ifndef BEDFLOW_RESTART_CLOCK_H
#define BEDFLOW_RESTART_CLOCK_H

#include "update.h"

namespace bedflow
{

struct SavedClock
{
    double time = 0.0;
    double step = -1.0;  //!< as a double, to travel with the other state; -1: none saved
};

inline SavedClock clockNow(const LAMMPS_NS::Update& update)
{
    return {update.get_cur_time(), static_cast<double>(update.ntimestep)};
}

//- Sets the clock to the saved time when it stands at the saved step
//  (LIGGGHTS refuses reset_timestep while a restart file's fix states wait
//  for their fixes, so a later reset_timestep counts on from this time). Right after
//  read_restart the clock may read the right time from step x dt, but the
//  next run's set-up makes the step its origin (Integrate::init) and the
//  time 0: it is the origin that is set here.
inline void restoreClock(LAMMPS_NS::Update& update, const SavedClock& saved)
{
    if (saved.step < 0.0 || static_cast<double>(update.ntimestep) != saved.step) return;
    update.atime = saved.time;
    update.atimestep = update.ntimestep;
}

}  // namespace bedflow

#endif

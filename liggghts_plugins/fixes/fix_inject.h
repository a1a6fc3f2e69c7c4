// fix ID GROUP bedflow/inject region R type T density RHO seed S
//         (count_rate N | mass_rate Q | mass_flux G area A)
//         diameters n d1 w1 ... dn wn  velocity vx vy vz
//         [every T] [start t0] [stop t1]
//
// Fines injection, deterministic by seed (the same particles, positions and
// sizes whatever the number of MPI ranks).
//   count_rate N   particles per second
//   mass_rate Q    kg/s;  mass_flux G area A: Q = G A (G in kg/(m2 s), A in m2)
//   diameters      n sizes [m] with number weights (normalised)
//   velocity       injection velocity [m/s]
//   every T        batches every T seconds (0, the default: continuous, each
//                  particle as soon as it is due)
//   start, stop    injection window [s] (default 0 and never)
// Delivered: after time t the injected count (or mass) is the requested
// rate x (t - start) rounded down to whole particles, so it is within one
// particle of the request.  Positions are uniform in region R, without
// overlap with any particle; a particle that cannot be placed in 200 tries is
// retried at the next step (and reported at the end of the run).
// Group GROUP receives the injected particles (besides `all`).
// Output: compute_vector 1 = injected count, 2 = injected mass [kg].
// Restart: the injected count and mass, the particles due but not placed and
// the random stream are kept in LIGGGHTS' restart file; a run that reads it
// (read_restart, then this fix with the same ID) injects what the
// uninterrupted run would have.
#ifndef BEDFLOW_FIX_INJECT_H
#define BEDFLOW_FIX_INJECT_H

#include "fix.h"

#include "advisor/injection_source.h"

#include <cstdint>
#include <random>
#include <vector>

namespace LAMMPS_NS
{
class Region;
}

namespace bedflow
{

class FixInject : public LAMMPS_NS::Fix, public InjectionSource
{
public:
    FixInject(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void init() override;
    void setup_pre_exchange() override;
    void pre_exchange() override;
    void post_run() override;
    double compute_vector(int i) override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;
    //- Radii of future particles, for LIGGGHTS' neighbour and ghost cut-offs.
    double max_rad(int type) override;
    double min_rad(int type) override;

    double injectionSpeed() const override;
    long injectedCount() const override { return count_; }
    double injectedMass() const override { return mass_; }

private:
    enum class RateKind { Count, Mass };

    double now() const;
    double uniform();
    double drawDiameter();
    double massOf(double diameter) const;
    //- How many particles are due at time t (pending diameters drawn as needed).
    long dueAt(double t);
    void insert(long n);
    void scheduleNext();

    LAMMPS_NS::Region* region_ = nullptr;
    int type_ = 1;
    double density_ = 0.0;
    RateKind kind_ = RateKind::Count;
    double rate_ = 0.0;          //- particles/s or kg/s
    std::vector<double> diameters_;
    std::vector<double> cumulativeWeights_;
    double velocity_[3] = {0.0, 0.0, 0.0};
    double batchPeriod_ = 0.0;   //- [s], 0 = continuous
    double start_ = 0.0;
    double stop_ = -1.0;         //- < 0: never
    std::mt19937_64 random_;

    std::vector<double> pending_;  //- diameters drawn but not yet inserted, in order
    long count_ = 0;
    double mass_ = 0.0;
    long unplaced_ = 0;            //- insertions postponed for lack of room
};

}  // namespace bedflow

#endif

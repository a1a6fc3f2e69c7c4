#include "fixes/fix_sensor_planes.h"

#include "common/argument_reader.h"
#include "common/restart_state.h"
#include "common/restart_clock.h"
#include "common/resumed_run.h"
#include "common/shared_problem.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "input.h"
#include "update.h"

#include <mpi.h>

#include <algorithm>

namespace bedflow
{

using namespace LAMMPS_NS;
using namespace FixConst;

namespace
{
const char* const styleName = "fix bedflow/sensors";
}

FixSensorPlanes::FixSensorPlanes(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg)
{
    ArgumentReader args(lmp, styleName, id, narg, arg, 3);
    bool haveUpper = false, haveLower = false;
    nevery = 100;
    while (!args.done())
    {
        const std::string key = args.keyword();
        if (key == "upper")
            upper_ = args.real(key), haveUpper = true;
        else if (key == "lower")
            lower_ = args.real(key), haveLower = true;
        else if (key == "file")
            path_ = args.word(key);
        else if (key == "every")
            nevery = static_cast<int>(args.integerAtLeast(key, 1));
        else
            args.unknown(key, "upper, lower, file, every");
    }
    if (!haveUpper || !haveLower) args.failMessage("keywords 'upper' and 'lower' are required (plane heights, m)");
    if (!(lower_ < upper_))
        args.fail("lower", csvNumber(lower_), "a height below the upper plane (" + csvNumber(upper_) + " m)");
    if (path_.empty()) args.failMessage("keyword 'file' is required (CSV output path)");
    const std::string problem = bedflow::sharedProblem(csv_.prepare(comm->me, path_, "id,t_upper[s],t_lower[s],passing_time[s]"), world);
    if (!problem.empty()) args.fail("file", path_, "a writable path (" + problem + ")");
    vector_flag = 1;
    size_vector = 2;
    global_freq = 1;
    extvector = 0;
    restart_global = 1;  // the crossings so far and the clock: a restart continues them
}

void FixSensorPlanes::write_restart(FILE* fp)
{
    // LIGGGHTS calls this on every rank: the state written holds every crossing so far
    collect();
    if (comm->me != 0) return;
    // doubles: the clock, the upper crossings (tag, time), the passing times (tag, time)
    const SavedClock clock = clockNow(*update);
    std::vector<double> state = {clock.time, clock.step, static_cast<double>(upperTimes_.size())};
    for (const auto& [tag, t] : upperTimes_) state.insert(state.end(), {static_cast<double>(tag), t});
    state.push_back(static_cast<double>(passed_.size()));
    for (const auto& [tag, t] : passed_) state.insert(state.end(), {static_cast<double>(tag), t});
    writeRestartDoubles(fp, state);
}

void FixSensorPlanes::restart(char* buf)
{
    const double* state = reinterpret_cast<const double*>(buf);
    restoreClock(*update, SavedClock{state[0], state[1]});
    std::size_t k = 2;
    upperTimes_.clear();
    passed_.clear();
    const long nUpper = static_cast<long>(state[k++]);
    for (long n = 0; n < nUpper; ++n, k += 2) upperTimes_.emplace(static_cast<long>(state[k]), state[k + 1]);
    const long nPassed = static_cast<long>(state[k++]);
    for (long n = 0; n < nPassed; ++n, k += 2) passed_.emplace(static_cast<long>(state[k]), state[k + 1]);
    restored_ = true;
    if (comm->me != 0) upperTimes_.clear(), passed_.clear();  // rank 0 collects
}

void FixSensorPlanes::setup(int)
{
    if (csv_.begun()) return;
    // a resumed run keeps the rows written before its restart file
    const bool resume = bedflow::continuesEarlierRun(restored_, *input);
    if (resume && !restored_)
        error->all(FLERR, (std::string(styleName) + " (id " + id + "): the run resumes (bedflowResume is defined), but "
                           "the restart file holds no state of this fix: its crossings so far are unknown").c_str());
    // rank 0 holds the crossings and writes the file
    const std::string problem = bedflow::sharedProblem(csv_.beginKeepingRows(resume, passed_.size()), world);
    if (!problem.empty()) error->all(FLERR, (std::string(styleName) + " (id " + id + "): " + problem).c_str());
}

int FixSensorPlanes::setmask()
{
    return POST_INTEGRATE | END_OF_STEP;
}

void FixSensorPlanes::post_integrate()
{
    // x is x(n+1), v is v(n+1/2): the step drifted by dt v
    const double dt = update->dt;
    const double tEnd = update->get_cur_time();  // ntimestep is already n+1 here: the time of x(n+1)
    for (int i = 0; i < atom->nlocal; ++i)
    {
        if (!(atom->mask[i] & groupbit)) continue;
        const double z = atom->x[i][2];
        const double z0 = z - dt * atom->v[i][2];
        for (int plane = 0; plane < 2; ++plane)
        {
            const double h = plane == 1 ? upper_ : lower_;
            if (z0 > h && z <= h)
            {
                const double t = tEnd - dt + dt * (z0 - h) / (z0 - z);
                events_.insert(events_.end(), {static_cast<double>(atom->tag[i]), static_cast<double>(plane), t});
            }
        }
    }
}

void FixSensorPlanes::end_of_step()
{
    if (update->ntimestep % nevery == 0) collect();
}

void FixSensorPlanes::post_run()
{
    collect();
}

void FixSensorPlanes::collect()
{
    int n = static_cast<int>(events_.size());
    std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
    int total = 0;
    if (comm->me == 0)
        for (int p = 0; p < comm->nprocs; ++p) offsets[p] = total, total += counts[p];
    std::vector<double> all(comm->me == 0 ? std::max(total, 1) : 1);
    MPI_Gatherv(events_.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, world);
    events_.clear();
    if (comm->me != 0) return;
    // order by time so that an upper crossing precedes the lower one of the same step
    std::vector<std::size_t> order;
    for (int k = 0; k < total; k += 3) order.push_back(static_cast<std::size_t>(k));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all[a + 2] < all[b + 2]; });
    for (std::size_t k : order)
    {
        const long tag = static_cast<long>(all[k]);
        const bool upper = all[k + 1] > 0.5;
        const double t = all[k + 2];
        if (upper)
            upperTimes_.emplace(tag, t);  // keeps the first one
        else if (upperTimes_.count(tag) && !passed_.count(tag))
        {
            const double tu = upperTimes_[tag];
            passed_[tag] = t - tu;
            csv_.line(std::to_string(tag) + "," + csvNumber(tu) + "," + csvNumber(t) + "," + csvNumber(t - tu));
        }
    }
}

double FixSensorPlanes::compute_vector(int i)
{
    // rank 0 holds the events; share the result so that every rank agrees
    double v[2] = {0.0, 0.0};
    if (comm->me == 0)
    {
        v[0] = static_cast<double>(passed_.size());
        for (const auto& p : passed_) v[1] += p.second;
        if (v[0] > 0) v[1] /= v[0];
    }
    MPI_Bcast(v, 2, MPI_DOUBLE, 0, world);
    return v[i];
}

}  // namespace bedflow

// The only translation unit of the coupling that includes LIGGGHTS headers.
#include "DemSession.hpp"

#include "FixCouplingForce.h"
#include "common/error_messages.h"
#include "registration/liggghts_private_access.h"
#include "registration/register_styles.h"

#include "atom.h"
#include "fix.h"
#include "group.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace bedflow::coupling {

namespace {
LAMMPS_NS::Fix* createCouplingForce(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
{
    return new bedflow::FixCouplingForce(lmp, narg, arg);
}

// LIGGGHTS stops a run on an input or runtime error by printing to its own
// screen and log files and calling exit(). Those files are not the solver's
// log, so the reason would stay hidden: while a session lives, an exit
// handler repeats LIGGGHTS' ERROR lines on the solver's stderr.
std::string activeScreenFile;

void reportLiggghtsError()
{
    if (activeScreenFile.empty()) {
        return;
    }
    std::ifstream in(activeScreenFile);
    std::string line, errors;
    while (std::getline(in, line)) {
        if (line.rfind("ERROR", 0) == 0) {
            errors += "  " + line + "\n";
        }
    }
    if (!errors.empty()) {
        std::fprintf(stderr, "\nLIGGGHTS stopped the run:\n%s(its output: %s)\n",
                     errors.c_str(), activeScreenFile.c_str());
    }
}
}  // namespace

struct DemSession::Impl {
    MPI_Comm comm = MPI_COMM_NULL;
    LAMMPS_NS::LAMMPS* lmp = nullptr;
    bedflow::FixCouplingForce* fix = nullptr;
    std::vector<int> lastOrder;  //!< local indices of the last localParticles()
    int groupbit = 1;            //!< the coupled group
    bool setupNext = false;      //!< the next run needs LIGGGHTS' set-up
};

namespace {
std::string shortNumber(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
}  // namespace

DemSession::DemSession(MPI_Comm comm, const std::string& inputScript,
                       const std::string& logFile, const std::string& screenFile,
                       const std::string& group,
                       const std::vector<std::pair<std::string, std::string>>& variables,
                       double startTime)
: impl_(std::make_unique<Impl>())
{
    if (!std::ifstream(inputScript)) {
        throw std::runtime_error("cannot read the DEM input script " + inputScript);
    }
    MPI_Comm_dup(comm, &impl_->comm);
    static const bool handlerInstalled = std::atexit(reportLiggghtsError) == 0;
    (void)handlerInstalled;
    activeScreenFile = screenFile;
    std::vector<std::string> args{"liggghts", "-log", logFile, "-screen", screenFile};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    impl_->lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), impl_->comm);
    bedflow::withoutSpecialMessages(*impl_->lmp);
    bedflow::registerStyles(impl_->lmp);
    bedflow::addFixStyle(*impl_->lmp->modify, "bedflow/couplingForce", &createCouplingForce);
    for (const auto& [name, value] : variables) {
        impl_->lmp->input->one(("variable " + name + " string " + value).c_str());
    }
    impl_->lmp->input->file(inputScript.c_str());
    // demPimpleFoam advances the DEM: a run left in the script would put
    // the particles ahead of the gas from the first step on
    const LAMMPS_NS::Update* update = impl_->lmp->update;
    // (LIGGGHTS sets first_update when a run initialises the integrator;
    // reading a restart or data file does not)
    if (update->first_update) {
        throw std::runtime_error("the DEM input script " + inputScript
            + " runs the DEM itself (a 'run' command): its clock stands at "
            + shortNumber(update->get_cur_time()) + " s before the coupling starts,"
            " and the particles would lead the gas. Remove the run: demPimpleFoam"
            " advances the DEM");
    }
    // a fresh start must set its step: LIGGGHTS' default (1e-8 s in si
    // units) would run silently (a restart keeps the restart file's step)
    if (startTime < 0.0 && !update->timestep_set) {
        throw std::runtime_error("the DEM input script " + inputScript
            + " sets no 'timestep': LIGGGHTS would run its default of "
            + shortNumber(update->dt) + " s. Set the DEM step with 'timestep'");
    }
    if (impl_->lmp->group->find(group.c_str()) < 0) {
        throw std::runtime_error("the DEM input script " + inputScript
                                 + " defines no group '" + group + "' to couple");
    }
    impl_->lmp->input->one(("fix bedflowCoupling " + group + " bedflow/couplingForce").c_str());
    impl_->groupbit = impl_->lmp->group->bitmask[impl_->lmp->group->find(group.c_str())];
    const int ifix = impl_->lmp->modify->find_fix("bedflowCoupling");
    impl_->fix = static_cast<bedflow::FixCouplingForce*>(impl_->lmp->modify->fix[ifix]);
    if (startTime >= 0.0) setTime(startTime);
    // The first run's setup resets a new per-atom property to its defaults:
    // do it now, before the coupling sets the first forces
    impl_->lmp->input->one("run 0 post no");
}

DemSession::~DemSession()
{
    activeScreenFile.clear();
    delete impl_->lmp;
    if (impl_->comm != MPI_COMM_NULL) MPI_Comm_free(&impl_->comm);
}

double DemSession::timeStep() const
{
    return impl_->lmp->update->dt;
}

void DemSession::run(long nSteps)
{
    // between coupling steps nothing changes but the coupling force (whose
    // new value setCouplingForces also puts into the forces of the next
    // half-kick): no set-up, unless a restart file was written since
    const char* pre = impl_->setupNext ? " post no" : " pre no post no";
    impl_->setupNext = false;
    impl_->lmp->input->one(("run " + std::to_string(nSteps) + pre).c_str());
}

void DemSession::writeRestart(const std::string& file)
{
    // written under another name and renamed when whole: a run stopped
    // while writing leaves no restart file that looks usable
    const std::string partial = file + ".partial";
    impl_->lmp->input->one(("write_restart " + partial).c_str());
    int rank = 0;
    MPI_Comm_rank(impl_->comm, &rank);
    int failed = 0;
    if (rank == 0 && std::rename(partial.c_str(), file.c_str()) != 0) failed = 1;
    MPI_Bcast(&failed, 1, MPI_INT, 0, impl_->comm);
    if (failed) {
        throw std::runtime_error("cannot rename the DEM restart file " + partial + " to " + file);
    }
    impl_->setupNext = true;
}

void DemSession::localParticles(std::vector<ParticleRecord>& out) const
{
    LAMMPS_NS::Atom* atom = impl_->lmp->atom;
    out.clear();
    impl_->lastOrder.clear();
    out.reserve(atom->nlocal);
    impl_->lastOrder.reserve(atom->nlocal);
    for (int i = 0; i < atom->nlocal; ++i) {
        if (!(atom->mask[i] & impl_->groupbit)) {
            continue;
        }
        const double r = atom->radius[i];
        const double volume = 4.0 / 3.0 * M_PI * r * r * r;
        out.push_back({{atom->x[i][0], atom->x[i][1], atom->x[i][2]},
                       {atom->v[i][0], atom->v[i][1], atom->v[i][2]},
                       r, atom->rmass[i] / volume, static_cast<std::int64_t>(atom->tag[i])});
        impl_->lastOrder.push_back(i);
    }
}

void DemSession::setCouplingForces(const std::vector<std::array<double, 3>>& forces)
{
    if (forces.size() != impl_->lastOrder.size()) {
        throw std::invalid_argument("DemSession::setCouplingForces: "
            + std::to_string(forces.size()) + " forces for "
            + std::to_string(impl_->lastOrder.size()) + " particles");
    }
    // The next DEM step's first half-kick uses atom->f as the last step
    // left it, which holds the previous coupling force. The new force goes
    // into it as well: each CFD interval's DEM steps then integrate one
    // force, and the particles receive exactly that force times the
    // interval. A resumed run gets the same: its set-up computes atom->f
    // with the force restored from the restart file (without this, the
    // first half-kick after a write time differed, 1e-7 of the fines'
    // kinetic energy in the packed-bed restart test)
    double** fc = impl_->fix->force();
    double** f = impl_->lmp->atom->f;
    for (std::size_t k = 0; k < forces.size(); ++k) {
        const int i = impl_->lastOrder[k];
        for (int c = 0; c < 3; ++c) {
            f[i][c] += forces[k][c] - fc[i][c];
            fc[i][c] = forces[k][c];
        }
    }
}

void DemSession::setTime(double time)
{
    impl_->lmp->update->atime = time;
    impl_->lmp->update->atimestep = impl_->lmp->update->ntimestep;
}

void DemSession::command(const std::string& line)
{
    impl_->lmp->input->one(line.c_str());
}

long DemSession::totalParticles() const
{
    return static_cast<long>(impl_->lmp->group->count(impl_->lmp->group->find("all")));
}

std::pair<long, std::string> DemSession::coupledFrozen() const
{
    LAMMPS_NS::Modify* modify = impl_->lmp->modify;
    LAMMPS_NS::Atom* atom = impl_->lmp->atom;
    long local = 0;
    std::string group;
    for (int f = 0; f < modify->nfix; ++f) {
        if (std::string(modify->fix[f]->style) != "bedflow/frozen") continue;
        const int bit = modify->fix[f]->groupbit;
        if (group.empty()) group = impl_->lmp->group->names[modify->fix[f]->igroup];
        for (int i = 0; i < atom->nlocal; ++i) {
            if ((atom->mask[i] & bit) && (atom->mask[i] & impl_->groupbit)) ++local;
        }
    }
    long total = 0;
    MPI_Allreduce(&local, &total, 1, MPI_LONG, MPI_SUM, impl_->comm);
    return {total, group};
}

}  // namespace bedflow::coupling

#include "fixes/fix_frozen.h"

#include "common/argument_reader.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neighlist_mesh.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"

#include <mpi.h>

#include <cstring>
#include <vector>

namespace bedflow
{

using namespace LAMMPS_NS;

namespace
{
const char* const styleName = "fix bedflow/frozen";
}

FixFrozen::FixFrozen(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg), freezeId_(std::string(id) + "_freeze")
{
    ArgumentReader args(lmp, styleName, id, narg, arg, 3);
    while (!args.done())
    {
        const std::string key = args.keyword();
        if (key == "exclude_pairs")
            excludePairs_ = args.onOff(key);
        else if (key == "prune_list")
            pruneList_ = args.onOff(key);
        else if (key == "mesh_walls")
            excludeMeshWalls_ = args.choice(key, {"exclude", "keep"}) == "exclude";
        else
            args.unknown(key, "exclude_pairs, prune_list, mesh_walls");
    }
    vector_flag = 1;
    size_vector = 2;
    global_freq = 1;
    extvector = 0;
    if (igroup == 0)
        args.failMessage("group 'all' cannot be frozen: nothing would move; give the bed's group");
}

int FixFrozen::setmask()
{
    return pruneList_ ? LAMMPS_NS::FixConst::PRE_FORCE : 0;
}

void FixFrozen::post_create()
{
    for (int i = 0; i < modify->nfix; ++i)
    {
        if (std::strcmp(modify->fix[i]->style, "freeze") == 0)
        {
            const std::string msg = std::string(styleName) + " (id " + id + "): fix freeze (id " + modify->fix[i]->id +
                                    ") exists already; LIGGGHTS' granular pair honours only one, so freeze all "
                                    "restrained particles with one bedflow/frozen on one group";
            error->all(FLERR, msg.c_str());
        }
    }
    std::vector<std::string> words = {freezeId_, group->names[igroup], "freeze"};
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(&w[0]);
    modify->add_fix(static_cast<int>(argv.size()), argv.data());
    // LIGGGHTS' granular pair only needs the freeze fix to exist (it takes
    // its group as the frozen one, m* = m_other).  Its per-step work, zeroing
    // the frozen atoms' forces, is useless here (nothing integrates them) and
    // costs a pass over all atoms every step: drop its post_force hook.
    const int freezeIndex = modify->find_fix(freezeId_.c_str());
    modify->fmask[freezeIndex] &= ~LAMMPS_NS::FixConst::POST_FORCE;

    if (excludePairs_)
    {
        std::vector<std::string> ex = {"exclude", "group", group->names[igroup], group->names[igroup]};
        std::vector<char*> exv;
        for (std::string& w : ex) exv.push_back(&w[0]);
        neighbor->modify_params(static_cast<int>(exv.size()), exv.data());
    }
}

void FixFrozen::init()
{
    if (excludePairs_ && excludeMeshWalls_)
        excludeFromMeshWalls();
    for (int f = 0; f < modify->nfix; ++f)
    {
        Fix* fix = modify->fix[f];
        if (!fix->time_integrate) continue;
        long local = 0, total = 0;
        for (int i = 0; i < atom->nlocal; ++i)
            if ((atom->mask[i] & groupbit) && (atom->mask[i] & fix->groupbit)) ++local;
        MPI_Allreduce(&local, &total, 1, MPI_LONG, MPI_SUM, world);
        if (total > 0)
        {
            const std::string msg = std::string(styleName) + " (id " + id + "): fix " + fix->style + " (id " + fix->id +
                                    ") integrates " + std::to_string(total) + " frozen particles of group '" +
                                    group->names[igroup] + "'; give the integrator a group without them "
                                    "(e.g. group mobile subtract all " + group->names[igroup] + ")";
            error->all(FLERR, msg.c_str());
        }
    }
}

void FixFrozen::excludeFromMeshWalls()
{
    // A mesh wall's neighbour list (fix neighlist/mesh, one per fix
    // mesh/surface used by a wall/gran) takes the atoms of a mask: the mesh
    // fix's group, with the wall fix's group *index* OR-ed in as if it were
    // a bitmask (LIGGGHTS 3.8, FixMeshSurface::createWallNeighList). Frozen
    // atoms against a wall never move and their forces are not used, yet
    // every step resolves their contacts with each triangle near them: the
    // bed's beads along the column wall cost more than the fines. Their
    // group's bit is taken out of the mask; if the mask still holds group
    // 'all' (bit 1), every atom stays listed, and the input is told how to
    // avoid it.
    for (int f = 0; f < modify->nfix; ++f)
    {
        if (std::strcmp(modify->fix[f]->style, "neighlist/mesh") != 0) continue;
        auto* list = static_cast<FixNeighlistMesh*>(modify->fix[f]);
        list->groupbit_wall_mesh &= ~groupbit;
        if ((list->groupbit_wall_mesh & group->bitmask[0]) && comm->me == 0 && !warned_)
        {
            const std::string msg = std::string(styleName) + " (id " + id + "): the mesh wall of fix " +
                                    list->id + " lists every atom, the frozen ones too, for wall contacts: "
                                    "give its fix mesh/surface the moving particles' group (e.g. "
                                    "'fix walls fines mesh/surface ...'), and to its wall/gran a group "
                                    "defined at an even position (LIGGGHTS 3.8 ORs the wall fix's group "
                                    "index into the mask as if it were a bitmask: an odd index adds group all)";
            error->warning(FLERR, msg.c_str());
            warned_ = true;
        }
    }
}

void FixFrozen::setup(int)
{
    // frozen particles never move: no velocity that a contact law or an
    // output could read
    for (int i = 0; i < atom->nlocal; ++i)
    {
        if (!(atom->mask[i] & groupbit)) continue;
        atom->v[i][0] = atom->v[i][1] = atom->v[i][2] = 0.0;
        if (atom->omega) atom->omega[i][0] = atom->omega[i][1] = atom->omega[i][2] = 0.0;
    }
}

void FixFrozen::setup_pre_force(int)
{
    compactPairList();
}

void FixFrozen::pre_force(int)
{
    if (neighbor->ago == 0) compactPairList();
}

void FixFrozen::compactPairList()
{
    // With frozen-frozen pairs excluded, most bed atoms own no pair, yet
    // LIGGGHTS' granular pair (and its contact history) visits every atom of
    // the list's ilist each step. The atoms kept: those that own a pair, the
    // local partners of those pairs (FixContactHistory::pre_exchange stores
    // each contact on both partners and gives page space only to listed
    // atoms), and the last atom listed (it takes ilist[inum-1]+1 as the
    // number of local atoms the list was built over). The order stays
    // ascending, as built.
    Pair* pair = force->pair;
    if (!pair || !pair->list) return;
    NeighList* list = pair->list;
    const int inum = list->inum;
    double counts[2] = {0.0, static_cast<double>(inum)};
    if (inum == 0)
    {
        MPI_Allreduce(counts, listed_counts_, 2, MPI_DOUBLE, MPI_SUM, world);
        return;
    }
    int* ilist = list->ilist;
    const int last = ilist[inum - 1];
    listed_.assign(static_cast<std::size_t>(last) + 1, 0);
    for (int ii = 0; ii < inum; ++ii)
    {
        const int i = ilist[ii];
        const int n = list->numneigh[i];
        if (n == 0) continue;
        listed_[i] = 1;
        const int* jlist = list->firstneigh[i];
        for (int jj = 0; jj < n; ++jj)
        {
            const int j = jlist[jj] & NEIGHMASK;
            if (j <= last) listed_[j] = 1;
        }
    }
    listed_[last] = 1;
    int kept = 0;
    for (int ii = 0; ii < inum; ++ii)
        if (listed_[ilist[ii]]) ilist[kept++] = ilist[ii];
    list->inum = kept;
    // lists that copy the pair's (a fix's or compute's perpetual granular
    // request, e.g. bedflow/contactforce) share its ilist but took its inum
    // at the build: they follow
    for (int k = 0; k < neighbor->nlist; ++k)
        if (neighbor->lists[k] && neighbor->lists[k]->listcopy == list) neighbor->lists[k]->inum = kept;
    counts[0] = kept;
    MPI_Allreduce(counts, listed_counts_, 2, MPI_DOUBLE, MPI_SUM, world);
}

double FixFrozen::compute_vector(int i)
{
    return (i == 0 || i == 1) ? listed_counts_[i] : 0.0;
}

}  // namespace bedflow

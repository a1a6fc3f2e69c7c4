#include "fixes/fix_holdup_grid.h"

#include "common/argument_reader.h"
#include "common/csv_file.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "update.h"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <vector>

namespace bedflow
{

using namespace LAMMPS_NS;
using namespace FixConst;

namespace
{
const char* const styleName = "fix bedflow/holdupgrid";
}

FixHoldupGrid::FixHoldupGrid(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg)
{
    ArgumentReader args(lmp, styleName, id, narg, arg, 3);
    nevery = 0;
    while (!args.done())
    {
        const std::string key = args.keyword();
        if (key == "grid")
            for (int& n : n_) n = static_cast<int>(args.integerAtLeast("grid", 1));
        else if (key == "every")
            nevery = static_cast<int>(args.integerAtLeast(key, 1));
        else if (key == "folder")
            folder_ = args.word(key);
        else if (key == "bounds")
        {
            for (int d = 0; d < 3; ++d)
            {
                lo_[d] = args.real("bounds");
                hi_[d] = args.real("bounds");
                if (!(hi_[d] > lo_[d]))
                    args.fail("bounds", csvNumber(hi_[d]), "upper bound above the lower one (" + csvNumber(lo_[d]) + ")");
            }
            boxBounds_ = false;
        }
        else
            args.unknown(key, "grid, every, folder, bounds");
    }
    if (n_[0] == 0) args.failMessage("keyword 'grid' is required (nx ny nz)");
    if (nevery <= 0) args.failMessage("keyword 'every' is required (output interval in steps, >= 1)");
    if (folder_.empty()) args.failMessage("keyword 'folder' is required (where the VTK files go)");
    if (comm->me == 0)
    {
        std::error_code ec;
        std::filesystem::create_directories(folder_, ec);
        if (ec) args.fail("folder", folder_, "a folder that can be created (" + ec.message() + ")");
    }
}

int FixHoldupGrid::setmask()
{
    return END_OF_STEP;
}

void FixHoldupGrid::setup(int)
{
    write();
}

void FixHoldupGrid::end_of_step()
{
    write();
}

void FixHoldupGrid::write()
{
    if (update->ntimestep == lastStep_) return;
    lastStep_ = update->ntimestep;
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d)
    {
        lo[d] = boxBounds_ ? domain->boxlo[d] : lo_[d];
        hi[d] = boxBounds_ ? domain->boxhi[d] : hi_[d];
    }
    const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    std::vector<double> local(cells, 0.0), total(cells, 0.0);
    for (int i = 0; i < atom->nlocal; ++i)
    {
        if (!(atom->mask[i] & groupbit)) continue;
        int c[3];
        bool inside = true;
        for (int d = 0; d < 3 && inside; ++d)
        {
            const double s = (atom->x[i][d] - lo[d]) / (hi[d] - lo[d]);
            inside = s >= 0.0 && s < 1.0;
            c[d] = static_cast<int>(s * n_[d]);
        }
        if (!inside) continue;
        const double r = atom->radius[i];
        local[(static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0]] += 4.0 / 3.0 * M_PI * r * r * r;
    }
    MPI_Reduce(local.data(), total.data(), static_cast<int>(cells), MPI_DOUBLE, MPI_SUM, 0, world);
    if (comm->me != 0) return;
    double h[3];
    for (int d = 0; d < 3; ++d) h[d] = (hi[d] - lo[d]) / n_[d];
    const double cellVolume = h[0] * h[1] * h[2];
    const std::string path = folder_ + "/holdup_" + std::to_string(static_cast<long>(update->ntimestep)) + ".vtk";
    // written under another name and renamed when whole: an interrupted run leaves no half file
    const std::string partial = path + ".partial";
    std::FILE* f = std::fopen(partial.c_str(), "w");
    if (!f)
    {
        error->one(FLERR, (std::string(styleName) + " (id " + id + "): cannot write " + partial).c_str());
        return;
    }
    std::fprintf(f, "# vtk DataFile Version 3.0\nbedflow hold-up [vol %%] of group %s at t = %.9g s\nASCII\n"
                    "DATASET STRUCTURED_POINTS\nDIMENSIONS %d %d %d\nORIGIN %.9g %.9g %.9g\nSPACING %.9g %.9g %.9g\n"
                    "CELL_DATA %zu\nSCALARS holdUp double 1\nLOOKUP_TABLE default\n",
                 group->names[igroup], update->get_cur_time(), n_[0] + 1, n_[1] + 1, n_[2] + 1, lo[0], lo[1], lo[2], h[0],
                 h[1], h[2], cells);
    for (std::size_t k = 0; k < cells; ++k) std::fprintf(f, "%.9g\n", 100.0 * total[k] / cellVolume);
    const bool written = std::ferror(f) == 0;
    if (std::fclose(f) != 0 || !written || std::rename(partial.c_str(), path.c_str()) != 0)
        error->one(FLERR, (std::string(styleName) + " (id " + id + "): cannot write " + path).c_str());
}

}  // namespace bedflow

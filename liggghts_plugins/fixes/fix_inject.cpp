#include "fixes/fix_inject.h"

#include "bed/static_obstacle.h"
#include "common/argument_reader.h"
#include "common/restart_clock.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "region.h"
#include "update.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace bedflow
{

using namespace LAMMPS_NS;
using namespace FixConst;

namespace
{
const char* const styleName = "fix bedflow/inject";
const int triesPerParticle = 200;

//- A hexfloat written by write_restart (operator>> of libstdc++ does not read them)
double readDouble(std::istream& in)
{
    std::string word;
    in >> word;
    return std::strtod(word.c_str(), nullptr);
}
}

FixInject::FixInject(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg)
{
    ArgumentReader args(lmp, styleName, id, narg, arg, 3);
    const char* keywords =
        "region, type, density, seed, count_rate, mass_rate, mass_flux, area, diameters, velocity, every, start, stop";
    bool haveSeed = false, haveRate = false, haveVelocity = false;
    double flux = -1.0, area = -1.0;
    while (!args.done())
    {
        const std::string key = args.keyword();
        if (key == "region")
        {
            const std::string name = args.word(key);
            const int r = domain->find_region(name.c_str());
            if (r < 0) args.fail(key, name, "the id of a defined region");
            region_ = domain->regions[r];
            if (!region_->bboxflag) args.fail(key, name, "a region with a bounding box (block, cylinder, sphere, ...)");
        }
        else if (key == "type")
        {
            const long t = args.integerAtLeast(key, 1);
            if (t > atom->ntypes) args.fail(key, std::to_string(t), "an atom type 1.." + std::to_string(atom->ntypes));
            type_ = static_cast<int>(t);
        }
        else if (key == "density")
            density_ = args.positive(key);
        else if (key == "seed")
        {
            random_.seed(static_cast<std::uint64_t>(args.integerAtLeast(key, 1)));
            haveSeed = true;
        }
        else if (key == "count_rate" || key == "mass_rate" || key == "mass_flux")
        {
            if (haveRate) args.fail(key, "(a second rate)", "exactly one of count_rate, mass_rate, mass_flux");
            haveRate = true;
            kind_ = key == "count_rate" ? RateKind::Count : RateKind::Mass;
            if (key == "mass_flux")
                flux = args.positive(key);
            else
                rate_ = args.positive(key);
        }
        else if (key == "area")
            area = args.positive(key);
        else if (key == "diameters")
        {
            const long n = args.integerAtLeast("diameters (count)", 1);
            double total = 0.0;
            for (long i = 0; i < n; ++i)
            {
                diameters_.push_back(args.positive("diameters (diameter)"));
                total += args.positive("diameters (weight)");
                cumulativeWeights_.push_back(total);
            }
            for (double& w : cumulativeWeights_) w /= total;
        }
        else if (key == "velocity")
        {
            for (double& v : velocity_) v = args.real(key);
            haveVelocity = true;
        }
        else if (key == "every")
            batchPeriod_ = args.nonNegative(key);
        else if (key == "start")
            start_ = args.nonNegative(key);
        else if (key == "stop")
            stop_ = args.positive(key);
        else
            args.unknown(key, keywords);
    }
    if (!region_) args.failMessage("keyword 'region' is required (the region particles are injected into)");
    if (density_ <= 0.0) args.failMessage("keyword 'density' is required (particle density, kg/m3, > 0)");
    if (!haveSeed) args.failMessage("keyword 'seed' is required (an integer >= 1: injection is deterministic by seed)");
    if (!haveRate) args.failMessage("one of count_rate, mass_rate, mass_flux is required");
    if (flux > 0.0)
    {
        if (area <= 0.0) args.failMessage("mass_flux needs keyword 'area' (inlet area, m2, > 0)");
        rate_ = flux * area;
    }
    else if (area > 0.0)
        args.fail("area", std::to_string(area), "only together with mass_flux");
    if (diameters_.empty()) args.failMessage("keyword 'diameters' is required (n d1 w1 ... dn wn)");
    if (!haveVelocity) args.failMessage("keyword 'velocity' is required (vx vy vz in m/s)");
    if (stop_ > 0.0 && stop_ <= start_)
        args.fail("stop", std::to_string(stop_), "a time after start (" + std::to_string(start_) + " s)");
    if (!atom->radius_flag || !atom->rmass_flag)
        args.failMessage("needs atom_style granular (per-particle radius and mass)");

    force_reneighbor = 1;
    next_reneighbor = -1;
    vector_flag = 1;
    size_vector = 2;
    global_freq = 1;
    extvector = 1;
    restart_global = 1;  // what was injected and the random stream: a restart continues them
}

void FixInject::write_restart(FILE* fp)
{
    // text, doubles as hexfloats (exact): count, mass, unplaced, the pending
    // diameters and the generator's state; the same on every rank
    std::ostringstream out;
    out << std::hexfloat << count_ << ' ' << mass_ << ' ' << unplaced_ << ' ' << pending_.size();
    for (double d : pending_) out << ' ' << d;
    out << ' ' << random_;
    const SavedClock clock = clockNow(*update);
    out << " clock " << clock.time << ' ' << clock.step;
    const std::string text = out.str();
    if (comm->me != 0) return;
    const int size = static_cast<int>(text.size() + 1);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(text.c_str(), 1, text.size() + 1, fp);
}

void FixInject::restart(char* buf)
{
    std::istringstream in(buf);
    std::size_t nPending = 0;
    in >> count_;
    mass_ = readDouble(in);
    in >> unplaced_ >> nPending;
    pending_.clear();
    for (std::size_t k = 0; k < nPending && in; ++k) pending_.push_back(readDouble(in));
    in >> random_;
    if (!in) error->all(FLERR, (std::string(styleName) + " (id " + id + "): the restart file's injection state is unreadable").c_str());
    std::string word;
    if (in >> word && word == "clock")  // restart files written before the clock was kept have none
    {
        SavedClock clock;
        clock.time = readDouble(in);
        clock.step = readDouble(in);
        restoreClock(*update, clock);
    }
}

int FixInject::setmask()
{
    return PRE_EXCHANGE;
}

void FixInject::init()
{
    if (!region_) error->all(FLERR, "fix bedflow/inject: region vanished");
    // a feed region that does not reach into the simulation box would let
    // nothing be created while the counters rose
    const Region& r = *region_;
    const double* lo = domain->boxlo;
    const double* hi = domain->boxhi;
    if (r.extent_xhi <= lo[0] || r.extent_xlo >= hi[0] || r.extent_yhi <= lo[1] || r.extent_ylo >= hi[1] ||
        r.extent_zhi <= lo[2] || r.extent_zlo >= hi[2])
    {
        char text[512];
        std::snprintf(text, sizeof text,
                      "%s (id %s): the region '%s' (x %g..%g, y %g..%g, z %g..%g) lies outside the simulation box "
                      "(x %g..%g, y %g..%g, z %g..%g): no particle could be created. Allowed: a region that "
                      "reaches into the box",
                      styleName, id, r.id, r.extent_xlo, r.extent_xhi, r.extent_ylo, r.extent_yhi, r.extent_zlo,
                      r.extent_zhi, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
        error->all(FLERR, text);
    }
}

double FixInject::now() const
{
    return update->get_cur_time();
}

double FixInject::uniform()
{
    return static_cast<double>(random_() >> 11) * 0x1.0p-53;  // [0, 1), identical on every rank
}

double FixInject::drawDiameter()
{
    const double u = uniform();
    for (std::size_t i = 0; i < diameters_.size(); ++i)
        if (u < cumulativeWeights_[i]) return diameters_[i];
    return diameters_.back();
}

double FixInject::massOf(double d) const
{
    return density_ * M_PI / 6.0 * d * d * d;
}

double FixInject::injectionSpeed() const
{
    return std::sqrt(velocity_[0] * velocity_[0] + velocity_[1] * velocity_[1] + velocity_[2] * velocity_[2]);
}

long FixInject::dueAt(double t)
{
    double end = t;
    if (stop_ > 0.0) end = std::min(end, stop_);
    const double elapsed = end - start_;
    if (elapsed < 0.0) return 0;
    if (kind_ == RateKind::Count)
    {
        // tiny relative slack: rate x t that is a whole number in exact arithmetic
        const long target = static_cast<long>(std::floor(rate_ * elapsed * (1.0 + 1e-12)));
        return std::max(0L, target - count_);
    }
    const double targetMass = rate_ * elapsed * (1.0 + 1e-12);
    long n = 0;
    double mass = mass_;
    for (;;)
    {
        if (static_cast<std::size_t>(n) >= pending_.size()) pending_.push_back(drawDiameter());
        const double m = massOf(pending_[n]);
        if (mass + m > targetMass) break;
        mass += m;
        ++n;
    }
    return n;
}

void FixInject::setup_pre_exchange()
{
    if (dueAt(now()) > 0)
        next_reneighbor = update->ntimestep + 1;
    else
        scheduleNext();
}

void FixInject::scheduleNext()
{
    // the time at which the next particle falls due (batches: the next batch time)
    double tNext;
    if (kind_ == RateKind::Count)
        tNext = start_ + static_cast<double>(count_ + 1) / rate_;
    else
    {
        if (pending_.empty()) pending_.push_back(drawDiameter());
        tNext = start_ + (mass_ + massOf(pending_.front())) / rate_;
    }
    if (unplaced_ > 0) tNext = now();  // retry at once
    if (batchPeriod_ > 0.0)
        tNext = start_ + std::ceil((tNext - start_) / batchPeriod_ - 1e-9) * batchPeriod_;
    if (stop_ > 0.0 && tNext > stop_ + 1e-12 * stop_)
    {
        next_reneighbor = -1;
        return;
    }
    const double t0 = now();
    const bigint steps = static_cast<bigint>(std::ceil((tNext - t0) / update->dt - 1e-9));
    next_reneighbor = update->ntimestep + std::max<bigint>(1, steps);
}

void FixInject::pre_exchange()
{
    if (next_reneighbor != update->ntimestep) return;
    const long due = dueAt(now());
    if (due > 0) insert(due);
    scheduleNext();
}

void FixInject::insert(long n)
{
    // every rank draws the same candidates; overlap is checked against each
    // rank's own particles and agreed with one reduction per round
    while (static_cast<long>(pending_.size()) < n) pending_.push_back(drawDiameter());
    double maxDiameter = 0.0;
    for (long i = 0; i < n; ++i) maxDiameter = std::max(maxDiameter, pending_[i]);

    Region& r = *region_;
    std::vector<int> nearby;  // local particles that could touch a candidate
    for (int i = 0; i < atom->nlocal; ++i)
    {
        const double* x = atom->x[i];
        const double reach = atom->radius[i] + maxDiameter;
        if (x[0] > r.extent_xlo - reach && x[0] < r.extent_xhi + reach && x[1] > r.extent_ylo - reach &&
            x[1] < r.extent_yhi + reach && x[2] > r.extent_zlo - reach && x[2] < r.extent_zhi + reach)
            nearby.push_back(i);
    }

    // beads that are not atoms (bedflow/staticbed) are obstacles too
    std::vector<const StaticObstacle*> obstacles;
    for (int f = 0; f < modify->nfix; ++f)
        if (auto* o = dynamic_cast<const StaticObstacle*>(modify->fix[f])) obstacles.push_back(o);

    std::vector<double> placed;  // x, y, z, radius of this batch
    long inserted = 0;
    long created = 0;  // on this rank
    for (int f = 0; f < modify->nfix; ++f)
        if (modify->fix[f]->create_attribute) modify->fix[f]->pre_set_arrays();

    for (long k = 0; k < n; ++k)
    {
        const double radius = 0.5 * pending_[inserted];
        bool ok = false;
        double x[3];
        for (int attempt = 0; attempt < triesPerParticle && !ok; ++attempt)
        {
            x[0] = r.extent_xlo + uniform() * (r.extent_xhi - r.extent_xlo);
            x[1] = r.extent_ylo + uniform() * (r.extent_yhi - r.extent_ylo);
            x[2] = r.extent_zlo + uniform() * (r.extent_zhi - r.extent_zlo);
            if (!region_->match(x)) continue;
            // only inside the box does a rank own the position and create it
            const double* blo = domain->boxlo;
            const double* bhi = domain->boxhi;
            if (x[0] < blo[0] || x[0] >= bhi[0] || x[1] < blo[1] || x[1] >= bhi[1] || x[2] < blo[2] || x[2] >= bhi[2])
                continue;
            int clash = 0;
            for (std::size_t p = 0; p < placed.size() && !clash; p += 4)
            {
                const double dx = x[0] - placed[p], dy = x[1] - placed[p + 1], dz = x[2] - placed[p + 2];
                const double s = radius + placed[p + 3];
                clash = dx * dx + dy * dy + dz * dz < s * s;
            }
            for (std::size_t q = 0; q < nearby.size() && !clash; ++q)
            {
                const double* y = atom->x[nearby[q]];
                const double dx = x[0] - y[0], dy = x[1] - y[1], dz = x[2] - y[2];
                const double s = radius + atom->radius[nearby[q]];
                clash = dx * dx + dy * dy + dz * dz < s * s;
            }
            for (const StaticObstacle* o : obstacles)
                clash = clash || o->overlaps(x, radius);
            int anyClash = 0;
            MPI_Allreduce(&clash, &anyClash, 1, MPI_INT, MPI_MAX, world);
            ok = !anyClash;
        }
        if (!ok) break;  // no room now: the rest stays due
        placed.insert(placed.end(), {x[0], x[1], x[2], radius});
        if (domain->is_in_subdomain(x))
        {
            ++created;
            atom->avec->create_atom(type_, x);
            const int m = atom->nlocal - 1;
            atom->mask[m] = 1 | groupbit;
            atom->v[m][0] = velocity_[0];
            atom->v[m][1] = velocity_[1];
            atom->v[m][2] = velocity_[2];
            atom->omega[m][0] = atom->omega[m][1] = atom->omega[m][2] = 0.0;
            atom->radius[m] = radius;
            if (atom->density) atom->density[m] = density_;
            atom->rmass[m] = massOf(2.0 * radius);
            for (int f = 0; f < modify->nfix; ++f)
                if (modify->fix[f]->create_attribute) modify->fix[f]->set_arrays(m);
        }
        ++inserted;
    }
    // the counters count what was created, on some rank, exactly once
    long createdAll = 0;
    MPI_Allreduce(&created, &createdAll, 1, MPI_LONG, MPI_SUM, world);
    if (createdAll != inserted)
    {
        char text[256];
        std::snprintf(text, sizeof text, "%s (id %s): placed %ld particles but the ranks created %ld "
                      "(a position no subdomain owns)", styleName, id, inserted, createdAll);
        error->all(FLERR, text);
    }
    unplaced_ = n - inserted;
    for (long k = 0; k < inserted; ++k)
    {
        mass_ += massOf(pending_[k]);
        ++count_;
    }
    pending_.erase(pending_.begin(), pending_.begin() + inserted);

    if (inserted > 0 && atom->tag_enable)
    {
        atom->tag_extend();
        atom->natoms += static_cast<double>(inserted);
        if (atom->map_style)
        {
            atom->nghost = 0;
            atom->map_init();
            atom->map_set();
        }
    }
}

void FixInject::post_run()
{
    if (comm->me != 0) return;
    char line[256];
    std::snprintf(line, sizeof line, "%s (id %s): injected %ld particles, %.6g kg (%s%s)\n", styleName, id, count_, mass_,
                  unplaced_ > 0 ? "" : "all due particles placed",
                  unplaced_ > 0 ? (std::to_string(unplaced_) + " due particles found no room yet").c_str() : "");
    if (screen) std::fputs(line, screen);
    if (logfile) std::fputs(line, logfile);
}

double FixInject::max_rad(int type)
{
    return type == type_ ? 0.5 * *std::max_element(diameters_.begin(), diameters_.end()) : 0.0;
}

double FixInject::min_rad(int type)
{
    return type == type_ ? 0.5 * *std::min_element(diameters_.begin(), diameters_.end()) : 0.0;
}

double FixInject::compute_vector(int i)
{
    return i == 0 ? static_cast<double>(count_) : mass_;
}

}  // namespace bedflow

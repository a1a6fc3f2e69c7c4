#include "fixes/fix_advisor.h"

#include "bed/static_obstacle.h"

#include "advisor/injection_source.h"
#include "advisor/terminal_speed.h"
#include "advisor/time_step_advice.h"
#include "common/argument_reader.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_wall_gran.h"
#include "fix_mesh_surface.h"
#include "modify.h"
#include "update.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace bedflow
{

using namespace LAMMPS_NS;

namespace
{
const char* const styleName = "fix bedflow/advisor";
const double standardGravity = 9.81;  // [m/s2], used with fall_height
}

FixAdvisor::FixAdvisor(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg)
{
    ArgumentReader args(lmp, styleName, id, narg, arg, 3);
    const char* keywords = "mode, min_steps, max_overlap, impact_speed, terminal_speed, fall_height, gas, expect";
    while (!args.done())
    {
        const std::string key = args.keyword();
        if (key == "mode")
            warnOnly_ = args.choice(key, {"error", "warn"}) == "warn";
        else if (key == "min_steps")
            minSteps_ = static_cast<double>(args.integerAtLeast(key, 1));
        else if (key == "max_overlap")
            maxOverlap_ = args.fraction(key);
        else if (key == "impact_speed")
            impactSpeed_ = args.positive(key);
        else if (key == "terminal_speed")
            terminalSpeed_ = args.nonNegative(key);
        else if (key == "fall_height")
            fallHeight_ = args.nonNegative(key);
        else if (key == "gas")
        {
            gasDensity_ = args.positive("gas (density)");
            gasViscosity_ = args.positive("gas (viscosity)");
        }
        else if (key == "expect")
        {
            const long type = args.integerAtLeast("expect (type)", 1);
            if (type > atom->ntypes)
                args.fail("expect (type)", std::to_string(type), "an atom type 1.." + std::to_string(atom->ntypes));
            TypeSample s;
            s.diameter = args.positive("expect (diameter)");
            const double density = args.positive("expect (density)");
            s.mass = density * M_PI / 6.0 * s.diameter * s.diameter * s.diameter;
            expected_[static_cast<int>(type)] = s;
        }
        else
            args.unknown(key, keywords);
    }
}

int FixAdvisor::setmask()
{
    return 0;  // acts at set-up only
}

void FixAdvisor::reportVoigtLaw(bool isWall, double** stiffness, double** restitution, bool allowTension)
{
    Law& law = isWall ? wallLaw_ : pairLaw_;
    bool& have = isWall ? haveWallLaw_ : havePairLaw_;
    // several walls: count the no-tension (shorter) contact if any has it
    law.allowTension = have ? (law.allowTension && allowTension) : allowTension;
    law.stiffness = stiffness;
    law.restitution = restitution;
    have = true;
}

std::map<int, FixAdvisor::TypeSample> FixAdvisor::sampleTypes() const
{
    const int ntypes = atom->ntypes;
    std::vector<double> minDiameter(ntypes + 1, HUGE_VAL), minMass(ntypes + 1, HUGE_VAL);
    std::vector<long> count(ntypes + 1, 0), allCount(ntypes + 1, 0);
    for (int i = 0; i < atom->nlocal; ++i)
    {
        const int t = atom->type[i];
        ++count[t];
        minDiameter[t] = std::min(minDiameter[t], 2.0 * atom->radius[i]);
        minMass[t] = std::min(minMass[t], atom->rmass[i]);
    }
    std::vector<double> allDiameter(ntypes + 1), allMass(ntypes + 1);
    MPI_Allreduce(minDiameter.data(), allDiameter.data(), ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
    MPI_Allreduce(minMass.data(), allMass.data(), ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
    MPI_Allreduce(count.data(), allCount.data(), ntypes + 1, MPI_LONG, MPI_SUM, world);
    std::map<int, TypeSample> types = expected_;
    for (int t = 1; t <= ntypes; ++t)
    {
        if (allDiameter[t] < HUGE_VAL)
        {
            TypeSample& s = types[t];
            s.diameter = s.diameter > 0.0 ? std::min(s.diameter, allDiameter[t]) : allDiameter[t];
            s.mass = s.mass > 0.0 ? std::min(s.mass, allMass[t]) : allMass[t];
            s.count = allCount[t];
        }
    }
    return types;
}

std::vector<int> FixAdvisor::frozenTypes(const std::map<int, TypeSample>& types) const
{
    // a type is frozen when all its atoms are in the group of a `fix freeze`
    // (bedflow/frozen adds one), which makes LIGGGHTS use m* = m_other
    int freezeBit = 0;
    for (int i = 0; i < modify->nfix; ++i)
        if (std::strcmp(modify->fix[i]->style, "freeze") == 0) freezeBit = modify->fix[i]->groupbit;
    const int ntypes = atom->ntypes;
    std::vector<long> mobile(ntypes + 1, 0), total(ntypes + 1, 0);
    for (int i = 0; i < atom->nlocal; ++i)
        if (!(atom->mask[i] & freezeBit)) ++mobile[atom->type[i]];
    MPI_Allreduce(mobile.data(), total.data(), ntypes + 1, MPI_LONG, MPI_SUM, world);
    std::vector<int> frozen;
    for (const auto& t : types)
        if (freezeBit && total[t.first] == 0 && !expected_.count(t.first)) frozen.push_back(t.first);
    return frozen;
}

std::vector<int> FixAdvisor::wallTypes() const
{
    std::vector<int> walls;
    for (int i = 0; i < modify->nfix; ++i)
    {
        if (std::strncmp(modify->fix[i]->style, "wall/gran", 9) != 0) continue;
        auto* wall = static_cast<FixWallGran*>(modify->fix[i]);
        if (wall->is_mesh_wall())
            for (int m = 0; m < wall->n_meshes(); ++m) walls.push_back(wall->mesh_list()[m]->atomTypeWall());
        else
            walls.push_back(wall->atom_type_wall());
    }
    std::sort(walls.begin(), walls.end());
    walls.erase(std::unique(walls.begin(), walls.end()), walls.end());
    return walls;
}

double FixAdvisor::impactSpeed(const std::map<int, TypeSample>& types, const std::vector<int>& frozen) const
{
    if (impactSpeed_ > 0.0) return impactSpeed_;
    double local = 0.0;
    for (int i = 0; i < atom->nlocal; ++i)
    {
        const double* v = atom->v[i];
        local = std::max(local, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    double speed = 0.0;
    MPI_Allreduce(&local, &speed, 1, MPI_DOUBLE, MPI_MAX, world);
    for (int i = 0; i < modify->nfix; ++i)
        if (auto* source = dynamic_cast<InjectionSource*>(modify->fix[i]))
            speed = std::max(speed, source->injectionSpeed());
    speed = std::max(speed, terminalSpeed_);
    if (gasDensity_ > 0.0)
        for (const auto& t : types)
        {
            if (std::find(frozen.begin(), frozen.end(), t.first) != frozen.end()) continue;
            const double d = t.second.diameter;
            const double density = t.second.mass / (M_PI / 6.0 * d * d * d);
            speed = std::max(speed, advisor::terminalSpeed(d, density, gasDensity_, gasViscosity_));
        }
    speed = std::max(speed, std::sqrt(2.0 * standardGravity * fallHeight_));
    return speed;
}

void FixAdvisor::setup(int)
{
    std::map<int, TypeSample> types = sampleTypes();
    std::vector<int> frozen = frozenTypes(types);
    // the spheres of a static bed (no atoms): partners of infinite mass
    std::vector<int> statics;
    for (int f = 0; f < modify->nfix; ++f)
        if (auto* o = dynamic_cast<const StaticObstacle*>(modify->fix[f]))
            for (const auto& td : o->typeDiameters())
            {
                TypeSample& s = types[td.first];
                s.diameter = s.diameter > 0.0 ? std::min(s.diameter, td.second) : td.second;
                if (s.mass <= 0.0) s.mass = HUGE_VAL;
                s.count = std::max(s.count, 2L);
                if (std::find(frozen.begin(), frozen.end(), td.first) == frozen.end()) frozen.push_back(td.first);
                statics.push_back(td.first);
            }
    auto isStatic = [&](int t) { return std::find(statics.begin(), statics.end(), t) != statics.end(); };
    auto isFrozen = [&](int t) { return std::find(frozen.begin(), frozen.end(), t) != frozen.end(); };
    const std::vector<int> walls = wallTypes();
    advisor::Limits limits{update->dt, impactSpeed(types, frozen), minSteps_, maxOverlap_};

    std::ostringstream table, problems;
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s (id %s): dt %.4g s, impact speed %.4g m/s, limits: >= %.0f steps per contact, "
                  "peak overlap <= %.3g of the smaller diameter\n"
                  "  %-12s %10s %10s %10s %8s %8s %11s %8s %11s %9s  %s\n",
                  styleName, id, limits.timeStep, limits.impactSpeed, minSteps_, maxOverlap_, "pair",
                  "d_min[m]", "m*[kg]", "K[N/m]", "e", "tension", "t_c[s]", "steps", "overlap[m]",
                  "overlap/d", "verdict");
    table << line;
    double proposedDt = HUGE_VAL, proposedKmin = 0.0, proposedKmax = HUGE_VAL;
    int checked = 0;

    auto check = [&](const std::string& name, int ti, int tj, double meff, double diameter, const Law& law) {
        advisor::ContactPair pair{law.stiffness[ti][tj], law.restitution[ti][tj], meff, diameter, law.allowTension};
        const advisor::Advice a = advisor::advise(pair, limits);
        ++checked;
        const bool speedKnown = limits.impactSpeed > 0.0;
        const bool overlapOk = !speedKnown || a.overlapOk;
        std::snprintf(line, sizeof line, "  %-12s %10.4g %10.4g %10.4g %8.4g %8s %11.4g %8.3g %11.4g %9.4g  %s\n",
                      name.c_str(), diameter, meff, pair.stiffness, pair.restitution,
                      law.allowTension ? "on" : "off", a.duration, a.stepsPerContact, a.peakOverlap,
                      a.overlapFraction, (a.stepsOk && overlapOk) ? "ok" : "REFUSED");
        table << line;
        proposedDt = std::min(proposedDt, a.maxTimeStep);
        proposedKmax = std::min(proposedKmax, a.maxStiffness);
        if (speedKnown) proposedKmin = std::max(proposedKmin, a.minStiffness);
        if (!a.stepsOk)
        {
            std::snprintf(line, sizeof line,
                          "contact %s lasts %.4g s (K %.4g N/m, e %.4g, m* %.4g kg%s), only %.3g steps of "
                          "dt %.4g s; at least %.0f steps per contact are needed (min_steps). ",
                          name.c_str(), a.duration, pair.stiffness, pair.restitution, meff,
                          law.allowTension ? "" : ", tension off", a.stepsPerContact, limits.timeStep, minSteps_);
            problems << line;
        }
        if (speedKnown && !a.overlapOk)
        {
            std::snprintf(line, sizeof line,
                          "contact %s at %.4g m/s overlaps %.4g m = %.3g %% of the diameter %.4g m; at most "
                          "%.3g %% allowed (max_overlap). ",
                          name.c_str(), limits.impactSpeed, a.peakOverlap, 100.0 * a.overlapFraction, diameter,
                          100.0 * maxOverlap_);
            problems << line;
        }
    };

    if (havePairLaw_)
    {
        for (auto i = types.begin(); i != types.end(); ++i)
            for (auto j = i; j != types.end(); ++j)
            {
                const int ti = i->first, tj = j->first;
                if (isFrozen(ti) && isFrozen(tj)) continue;  // never in contact
                // a lone particle of a type meets no other of its type
                if (ti == tj && i->second.count < 2 && !expected_.count(ti)) continue;
                double meff = i->second.mass * j->second.mass / (i->second.mass + j->second.mass);
                if (isFrozen(ti)) meff = j->second.mass;
                if (isFrozen(tj)) meff = i->second.mass;
                check(std::to_string(ti) + "-" + std::to_string(tj) +
                          (isStatic(ti) || isStatic(tj) ? "(static)" : isFrozen(ti) || isFrozen(tj) ? "(frozen)" : ""),
                      ti, tj, meff, std::min(i->second.diameter, j->second.diameter), pairLaw_);
            }
    }
    if (haveWallLaw_)
    {
        for (const auto& t : types)
        {
            if (isFrozen(t.first)) continue;
            for (int w : walls)
                check(std::to_string(t.first) + "-wall" + std::to_string(w), t.first, w, t.second.mass,
                      t.second.diameter, wallLaw_);
        }
    }
    if (limits.impactSpeed <= 0.0)
        table << "  impact speed is 0 (particles at rest, no injection): overlap not checked; "
                 "give impact_speed, terminal_speed or fall_height\n";
    if (checked == 0)
        table << "  no voigt contact between known particle types: nothing checked\n";

    const std::string issues = problems.str();
    if (!issues.empty())
    {
        std::snprintf(line, sizeof line,
                      "  proposal: dt <= %.4g s for %.0f steps per contact; at dt %.4g s K must lie in "
                      "[%.4g, %.4g] N/m%s\n",
                      proposedDt, minSteps_, limits.timeStep, proposedKmin, proposedKmax,
                      proposedKmin > proposedKmax ? " (empty: no K passes at this dt, lower dt)" : "");
        table << line;
    }
    if (comm->me == 0)
    {
        if (screen) std::fputs(table.str().c_str(), screen);
        if (logfile) std::fputs(table.str().c_str(), logfile);
    }
    havePairLaw_ = haveWallLaw_ = false;  // the contact models report again at the next run's init
    if (!issues.empty())
    {
        std::snprintf(line, sizeof line, "proposal: dt <= %.4g s; or K in [%.4g, %.4g] N/m at dt %.4g s%s.",
                      proposedDt, proposedKmin, proposedKmax, limits.timeStep,
                      proposedKmin > proposedKmax ? " (empty range: lower dt)" : "");
        const std::string message = std::string(styleName) + " (id " + id + "): " + issues + line;
        if (warnOnly_)
            error->warning(FLERR, message.c_str());
        else
            error->all(FLERR, (message + " Use mode warn to run anyway.").c_str());
    }
}

}  // namespace bedflow

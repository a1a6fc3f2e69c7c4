// fix ID all bedflow/advisor [keyword value ...]
//
// Time-step advisor, run at the set-up of every `run`: for every pair of
// particle types present (or declared with `expect`) and every granular wall,
// the voigt contact's duration from K, e and m*, the steps per contact, and
// the peak overlap at the impact speed; prints a table, and stops the run
// (mode error) or warns (mode warn) when a pair has fewer than min_steps
// steps per contact or a peak overlap above max_overlap of the smaller
// diameter.  It proposes the time step and the stiffness range that pass.
//
// Keywords (defaults):
//   mode error|warn          (error)
//   min_steps N              (20)     integer >= 1
//   max_overlap F            (0.05)   fraction of the smaller diameter, 0 < F < 1
//   impact_speed V           (auto)   [m/s] > 0; auto = largest of the particles'
//                                     present speeds, the injection speeds of
//                                     bedflow/inject fixes, terminal_speed and
//                                     sqrt(2 g fall_height)
//   terminal_speed V         (none)   [m/s] >= 0, counted by auto
//   gas RHO MU               (none)   gas density [kg/m3] and viscosity [Pa s]:
//                                     auto also counts each type's terminal
//                                     speed (Schiller-Naumann; frozen types excluded)
//   fall_height H            (none)   [m] >= 0, counted by auto with g = 9.81
//   expect TYPE D RHO        (none)   particles of TYPE, diameter D [m] and
//                                     density RHO [kg/m3] not yet inserted
#ifndef BEDFLOW_FIX_ADVISOR_H
#define BEDFLOW_FIX_ADVISOR_H

#include "fix.h"

#include "advisor/contact_law_listener.h"

#include <map>
#include <string>
#include <vector>

namespace bedflow
{

class FixAdvisor : public LAMMPS_NS::Fix, public ContactLawListener
{
public:
    FixAdvisor(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void setup(int) override;

    void reportVoigtLaw(bool isWall, double** stiffness, double** restitution, bool allowTension) override;

private:
    struct TypeSample
    {
        double diameter = 0.0;  //- smallest diameter of the type [m]
        double mass = 0.0;      //- smallest mass of the type [kg]
        long count = 0;         //- particles of the type present
    };
    struct Law
    {
        double** stiffness = nullptr;
        double** restitution = nullptr;
        bool allowTension = true;
    };

    std::map<int, TypeSample> sampleTypes() const;
    std::vector<int> frozenTypes(const std::map<int, TypeSample>& types) const;
    std::vector<int> wallTypes() const;
    double impactSpeed(const std::map<int, TypeSample>& types, const std::vector<int>& frozen) const;

    bool warnOnly_ = false;
    double minSteps_ = 20.0;
    double maxOverlap_ = 0.05;
    double impactSpeed_ = -1.0;  //- < 0: auto
    double terminalSpeed_ = 0.0;
    double fallHeight_ = 0.0;
    double gasDensity_ = 0.0;    //- <= 0: no gas given
    double gasViscosity_ = 0.0;
    std::map<int, TypeSample> expected_;

    bool havePairLaw_ = false;
    bool haveWallLaw_ = false;
    Law pairLaw_;
    Law wallLaw_;
};

}  // namespace bedflow

#endif

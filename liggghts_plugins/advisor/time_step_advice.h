// Time-step advice for one contact pair of the voigt law (pure maths, no
// LIGGGHTS): contact duration, steps per contact, peak overlap at an impact
// speed, and the time step and stiffness range that would pass.
//
// Both the contact duration and the peak overlap scale as 1/sqrt(K) at fixed
// e and m*, so the limits follow from the values at the current K:
//   steps >= N       <=>  K <= K (t_c / (N dt))^2
//   overlap <= f d   <=>  K >= K (u_max / (f d))^2
#ifndef BEDFLOW_TIME_STEP_ADVICE_H
#define BEDFLOW_TIME_STEP_ADVICE_H

#include "contact/voigt_law.h"

namespace bedflow
{
namespace advisor
{

struct ContactPair
{
    double stiffness;      //- K [N/m]
    double restitution;    //- e
    double effectiveMass;  //- m* [kg]
    double diameter;       //- the smaller diameter of the pair [m]
    bool allowTension;     //- voigt `tension on`
};

struct Limits
{
    double timeStep;            //- dt [s]
    double impactSpeed;         //- [m/s]
    double minStepsPerContact;  //- e.g. 20
    double maxOverlapFraction;  //- of the smaller diameter, e.g. 0.05
};

struct Advice
{
    double duration;         //- [s], the no-tension one when tension is off
    double stepsPerContact;  //- duration / dt
    double peakOverlap;      //- [m] at the impact speed
    double overlapFraction;  //- peakOverlap / diameter
    bool stepsOk;
    bool overlapOk;
    double maxTimeStep;      //- [s] largest dt giving minStepsPerContact
    double maxStiffness;     //- [N/m] largest K giving minStepsPerContact at dt
    double minStiffness;     //- [N/m] smallest K keeping the overlap limit (0 if speed 0)
};

inline Advice advise(const ContactPair& c, const Limits& l)
{
    using namespace bedflow::contact;
    Advice a;
    a.duration = voigtImpactDuration(c.stiffness, c.restitution, c.effectiveMass, c.allowTension);
    a.stepsPerContact = a.duration / l.timeStep;
    a.peakOverlap = voigtPeakOverlap(c.stiffness, c.restitution, c.effectiveMass, l.impactSpeed);
    a.overlapFraction = a.peakOverlap / c.diameter;
    a.stepsOk = a.stepsPerContact >= l.minStepsPerContact;
    a.overlapOk = a.overlapFraction <= l.maxOverlapFraction;
    a.maxTimeStep = a.duration / l.minStepsPerContact;
    const double stepRatio = a.duration / (l.minStepsPerContact * l.timeStep);
    a.maxStiffness = c.stiffness * stepRatio * stepRatio;
    const double overlapRatio = a.peakOverlap / (l.maxOverlapFraction * c.diameter);
    a.minStiffness = c.stiffness * overlapRatio * overlapRatio;
    return a;
}

}  // namespace advisor
}  // namespace bedflow

#endif

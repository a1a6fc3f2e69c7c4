// A fix that inserts particles (bedflow/inject): its speed is counted by the
// time-step advisor as an impact speed, its totals by the mass balance.
#ifndef BEDFLOW_INJECTION_SOURCE_H
#define BEDFLOW_INJECTION_SOURCE_H

namespace bedflow
{

class InjectionSource
{
public:
    virtual ~InjectionSource() = default;
    //- Speed [m/s] given to injected particles.
    virtual double injectionSpeed() const = 0;
    //- Particles injected so far (all ranks).
    virtual long injectedCount() const = 0;
    //- Mass injected so far [kg] (all ranks).
    virtual double injectedMass() const = 0;
};

}  // namespace bedflow

#endif

// A fix that inserts particles at a known speed (bedflow/inject), so that
// the time-step advisor can count that speed as an impact speed.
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
};

}  // namespace bedflow

#endif

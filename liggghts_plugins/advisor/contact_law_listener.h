// How a bedflow contact model tells the time-step advisor which law it runs.
// The voigt model calls every listener (fix bedflow/advisor) when LIGGGHTS
// connects it to its properties (at the init of every run), for the pair
// style and for each granular wall.
#ifndef BEDFLOW_CONTACT_LAW_LISTENER_H
#define BEDFLOW_CONTACT_LAW_LISTENER_H

namespace LAMMPS_NS
{
class Modify;
}

namespace bedflow
{

class ContactLawListener
{
public:
    virtual ~ContactLawListener() = default;

    //- stiffness[i][j] K [N/m] and restitution[i][j] for types 1..ntypes.
    virtual void reportVoigtLaw(bool isWall, double** stiffness, double** restitution, bool allowTension) = 0;
};

//- Calls reportVoigtLaw of every fix of `modify` that is a listener.
void reportVoigtLawToListeners(LAMMPS_NS::Modify& modify, bool isWall, double** stiffness,
                               double** restitution, bool allowTension);

}  // namespace bedflow

#endif

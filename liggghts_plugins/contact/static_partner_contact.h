// A contact law between a moving particle (a LIGGGHTS atom) and a static
// sphere that is not an atom (a bead of bedflow/staticbed): the very
// contact model of the granular pair style (LIGGGHTS' ContactModel of the
// same normal x tangential x cohesion x rolling x surface combination),
// evaluated as the pair evaluates a pair whose partner is frozen (partner
// at rest, m* = the particle's mass, its share of the force dropped).
//
// One implementation per registered combination (registration/
// style_table.cpp adds it next to the pair and wall variants); a fix asks
// for the one of a hash code.
#ifndef BEDFLOW_STATIC_PARTNER_CONTACT_H
#define BEDFLOW_STATIC_PARTNER_CONTACT_H

#include <cstdint>

namespace LAMMPS_NS
{
class LAMMPS;
}

namespace bedflow
{

//- A sphere at rest that takes part in contacts.
struct StaticSphere
{
    double x[3];
    double radius;
    int type;   //- LIGGGHTS atom type (for the per-type-pair properties)
    long id;    //- 1-based index in its file, unique
};

class StaticPartnerContact
{
public:
    virtual ~StaticPartnerContact() = default;

    //- The settings of the contact model, exactly as pair_style gran takes
    //  them (`model voigt tangential history tension off ...`).
    virtual void settings(int narg, char** arg) = 0;

    //- Doubles of history per contact (e.g. 3 for tangential history).
    virtual int historySize() const = 0;

    //- Connects the model to its properties (at the init of every run).
    virtual void init() = 0;

    //- Adds to force/torque of local atom i the contact with `sphere` when
    //  they overlap (returns true then). `history` holds historySize()
    //  doubles of this contact; it is advanced when `updateHistory`
    //  (false during LIGGGHTS' set-up, as the pair does).
    virtual bool addContact(int i, const StaticSphere& sphere, double* history, bool updateHistory,
                            double* force, double* torque) = 0;
};

using StaticPartnerContactCreator = StaticPartnerContact* (*)(LAMMPS_NS::LAMMPS* lmp);

//- Registers the implementation of contact-model hash code `hash`.
void addStaticPartnerContact(std::int64_t hash, StaticPartnerContactCreator creator);

//- A new implementation for `hash`, or nullptr when none is registered.
StaticPartnerContact* createStaticPartnerContact(LAMMPS_NS::LAMMPS* lmp, std::int64_t hash);

}  // namespace bedflow

#endif

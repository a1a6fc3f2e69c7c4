// THE registration table of bedflow's LIGGGHTS styles: one row per style,
// keyword and creator (after LAMMPS' gran_sub_mod_register.cpp).  Adding a
// contact law or a fix is one header plus one row here.
//
// Contact models are compiled per combination (normal x tangential x
// cohesion x rolling x surface), so every combination an input may use has
// its own row; any other combination with a bedflow normal model is refused
// with a message listing the registered ones.
#include "registration/register_styles.h"

#include "registration/liggghts_private_access.h"

#include "contact/normal_model_voigt.h"
#include "contact/rolling_model_contact_circle.h"
#include "contact/static_partner_contact_model.h"
#include "fixes/fix_advisor.h"
#include "fixes/fix_contact_force.h"
#include "fixes/fix_frozen.h"
#include "fixes/fix_holdup_grid.h"
#include "fixes/fix_holdup.h"
#include "fixes/fix_inject.h"
#include "fixes/fix_mass_balance.h"
#include "fixes/fix_sensor_planes.h"
#include "fixes/fix_static_bed.h"

#include "comm.h"
#include "error.h"
#include "fix_wall_gran.h"
#include "granular_pair_style.h"
#include "granular_wall.h"
#include "lammps.h"
#include "modify.h"
#include "pair_gran_base.h"
#include "fix_wall_gran_base.h"

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <set>
#include <sstream>

namespace bedflow
{

namespace
{

using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;
using LAMMPS_NS::LAMMPS;

enum class StyleFamily
{
    NormalModel,          //- keyword after `model`
    RollingModel,         //- keyword after `rolling_friction`
    GranularCombination,  //- a compiled pair_style gran / fix wall/gran variant
    Fix                   //- a fix style
};

struct StyleRow
{
    StyleFamily family;
    const char* keyword;
    void (*add)(LAMMPS* lmp, const StyleRow& row);
    std::int64_t hashcode;  //- contact-model hash for GranularCombination rows, else 0
};

// ---------------------------------------------------------------- creators

template<int Id>
void addNormalModel(LAMMPS*, const StyleRow& row)
{
    ContactModels::Factory::instance().addNormalModel(row.keyword, Id);
}

template<int Id>
void addRollingModel(LAMMPS*, const StyleRow& row)
{
    ContactModels::Factory::instance().addRollingModel(row.keyword, Id);
}

template<class Style>
PairStyles::IGranularPairStyle* createPair(LAMMPS* lmp, LAMMPS_NS::PairGran* parent, std::int64_t hash)
{
    return new PairStyles::Granular<ContactModel<Style>>(lmp, parent, hash);
}

template<class Style>
Walls::IGranularWall* createWall(LAMMPS* lmp, LAMMPS_NS::FixWallGran* parent, std::int64_t hash)
{
    return new Walls::Granular<ContactModel<Style>>(lmp, parent, hash);
}

template<class Style>
void addGranular(LAMMPS*, const StyleRow&)
{
    PairStyles::Factory::instance().addStyle("gran", Style::HASHCODE, &createPair<Style>);
    Walls::Factory::instance().addStyle("gran", Style::HASHCODE, &createWall<Style>);
    addStaticPartnerContact(Style::HASHCODE, &createStaticPartnerContactModel<Style>);
}

template<class FixType>
LAMMPS_NS::Fix* createFix(LAMMPS* lmp, int narg, char** arg)
{
    return new FixType(lmp, narg, arg);
}

template<class FixType>
void addFix(LAMMPS* lmp, const StyleRow& row)
{
    addFixStyle(*lmp->modify, row.keyword, &createFix<FixType>);
}

template<int Normal, int Tangential, int Cohesion = COHESION_OFF, int Rolling = ROLLING_OFF>
constexpr StyleRow granularRow(const char* keyword)
{
    using Style = GranStyle<Normal, Tangential, Cohesion, Rolling, SURFACE_DEFAULT>;
    return StyleRow{StyleFamily::GranularCombination, keyword, &addGranular<Style>, Style::HASHCODE};
}

// ------------------------------------------------------------------- table

const StyleRow styleTable[] = {
    {StyleFamily::NormalModel, "voigt", &addNormalModel<VOIGT>, 0},
    {StyleFamily::RollingModel, "contact_circle", &addRollingModel<ROLLING_CONTACT_CIRCLE>, 0},
    granularRow<VOIGT, TANGENTIAL_HISTORY>("model voigt tangential history"),
    granularRow<VOIGT, TANGENTIAL_NO_HISTORY>("model voigt tangential no_history"),
    granularRow<VOIGT, TANGENTIAL_HISTORY, COHESION_OFF, ROLLING_CONTACT_CIRCLE>(
        "model voigt tangential history rolling_friction contact_circle"),
    {StyleFamily::Fix, "bedflow/advisor", &addFix<FixAdvisor>, 0},
    {StyleFamily::Fix, "bedflow/frozen", &addFix<FixFrozen>, 0},
    {StyleFamily::Fix, "bedflow/inject", &addFix<FixInject>, 0},
    {StyleFamily::Fix, "bedflow/holdup", &addFix<FixHoldup>, 0},
    {StyleFamily::Fix, "bedflow/massbalance", &addFix<FixMassBalance>, 0},
    {StyleFamily::Fix, "bedflow/sensors", &addFix<FixSensorPlanes>, 0},
    {StyleFamily::Fix, "bedflow/contactforce", &addFix<FixContactForce>, 0},
    {StyleFamily::Fix, "bedflow/holdupgrid", &addFix<FixHoldupGrid>, 0},
    {StyleFamily::Fix, "bedflow/staticbed", &addFix<FixStaticBed>, 0},
};

//- Normal models of the table (the ones whose unregistered combinations we refuse).
const int bedflowNormalModels[] = {VOIGT};

// ------------------------------------------------ unregistered combinations

struct ModelName
{
    int id;
    const char* name;
};

const ModelName tangentialNames[] = {
    {TANGENTIAL_OFF, "off"},
#define TANGENTIAL_MODEL(IDENT, NAME, ID) {ID, #NAME},
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
};
const ModelName cohesionNames[] = {
    {COHESION_OFF, "off"},
#define COHESION_MODEL(IDENT, NAME, ID) {ID, #NAME},
#include "style_cohesion_model.h"
#undef COHESION_MODEL
};
const ModelName rollingNames[] = {
    {ROLLING_OFF, "off"},
#define ROLLING_MODEL(IDENT, NAME, ID) {ID, #NAME},
#include "style_rolling_model.h"
#undef ROLLING_MODEL
    {ROLLING_CONTACT_CIRCLE, "contact_circle"},
};
const ModelName surfaceNames[] = {
#define SURFACE_MODEL(IDENT, NAME, ID) {ID, #NAME},
#include "style_surface_model.h"
#undef SURFACE_MODEL
};

template<std::size_t N>
const char* nameOf(const ModelName (&names)[N], int id)
{
    for (const ModelName& n : names)
    {
        if (n.id == id)
        {
            return n.name;
        }
    }
    return "?";
}

std::string describeCombination(std::int64_t hash)
{
    const int mask = (1 << 6) - 1;
    std::ostringstream s;
    s << "model " << (static_cast<int>(hash & mask) == VOIGT ? "voigt" : "?")
      << " tangential " << nameOf(tangentialNames, static_cast<int>((hash >> 6) & mask));
    const int cohesion = static_cast<int>((hash >> 12) & mask);
    const int rolling = static_cast<int>((hash >> 18) & mask);
    const int surface = static_cast<int>((hash >> 24) & mask);
    if (cohesion != COHESION_OFF)
    {
        s << " cohesion " << nameOf(cohesionNames, cohesion);
    }
    if (rolling != ROLLING_OFF)
    {
        s << " rolling_friction " << nameOf(rollingNames, rolling);
    }
    if (surface != SURFACE_DEFAULT)
    {
        s << " surface " << nameOf(surfaceNames, surface);
    }
    return s.str();
}

[[noreturn]] void refuse(LAMMPS* lmp, const char* where, std::int64_t hash)
{
    std::ostringstream msg;
    msg << where << ": contact model combination '" << describeCombination(hash)
        << "' is not registered in liggghts-bedflow. Registered combinations are:";
    for (const StyleRow& row : styleTable)
    {
        if (row.family == StyleFamily::GranularCombination)
        {
            msg << " '" << row.keyword << "'";
        }
    }
    msg << " (add a row to liggghts_plugins/registration/style_table.cpp)";
    lmp->error->all(FLERR, msg.str().c_str());
    std::abort();  // not reached: error->all ends the run
}

PairStyles::IGranularPairStyle* refusePair(LAMMPS* lmp, LAMMPS_NS::PairGran*, std::int64_t hash)
{
    refuse(lmp, "pair_style gran", hash);
}

Walls::IGranularWall* refuseWall(LAMMPS* lmp, LAMMPS_NS::FixWallGran*, std::int64_t hash)
{
    refuse(lmp, "fix wall/gran", hash);
}

void addRefusals()
{
    std::set<std::int64_t> registered;
    for (const StyleRow& row : styleTable)
    {
        if (row.family == StyleFamily::GranularCombination)
        {
            registered.insert(row.hashcode);
        }
    }
    for (int normal : bedflowNormalModels)
        for (const ModelName& t : tangentialNames)
            for (const ModelName& c : cohesionNames)
                for (const ModelName& r : rollingNames)
                    for (const ModelName& s : surfaceNames)
                    {
                        const std::int64_t hash = Utils::generate_gran_hashcode(normal, t.id, c.id, r.id, s.id);
                        if (registered.count(hash) == 0)
                        {
                            PairStyles::Factory::instance().addStyle("gran", hash, &refusePair);
                            Walls::Factory::instance().addStyle("gran", hash, &refuseWall);
                        }
                    }
}

}  // namespace

void registerStyles(LAMMPS* lmp)
{
    // Contact models live in process-wide LIGGGHTS factories: fill them once
    // per process.  Fixes belong to each LIGGGHTS instance.
    static std::once_flag contactModelsAdded;
    std::call_once(contactModelsAdded, [lmp]() {
        for (const StyleRow& row : styleTable)
        {
            if (row.family == StyleFamily::NormalModel || row.family == StyleFamily::RollingModel ||
                row.family == StyleFamily::GranularCombination)
            {
                row.add(lmp, row);
            }
        }
        addRefusals();
    });
    for (const StyleRow& row : styleTable)
    {
        if (row.family == StyleFamily::Fix)
        {
            row.add(lmp, row);
        }
    }
}

}  // namespace bedflow

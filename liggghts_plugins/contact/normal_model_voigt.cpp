// Parameter reading and checking of the `voigt` normal model.
#include "contact/normal_model_voigt.h"

#include "advisor/contact_law_listener.h"

#include "error.h"
#include "fix_property_global.h"
#include "global_properties.h"
#include "property_registry.h"

#include <sstream>
#include <string>

namespace LIGGGHTS
{
namespace ContactModels
{

namespace
{

const char* const styleName = "model voigt";

//- Reads a per-type-pair property and refuses values outside (lo, hi],
//  naming the type pair, the value and what is allowed.
MatrixProperty* readChecked(PropertyRegistry& registry, const char* name, const char* unit,
                             double lo, double hi, const char* allowed)
{
    LAMMPS* lmp = registry.getLAMMPS();
    const int maxType = registry.max_type();
    MatrixProperty* matrix = new MatrixProperty(maxType + 1, maxType + 1);
    FixPropertyGlobal* property = registry.getGlobalProperty(
        name, "property/global", "peratomtypepair", maxType, maxType, styleName);
    for (int i = 1; i <= maxType; ++i)
    {
        for (int j = 1; j <= maxType; ++j)
        {
            const double value = property->compute_array(i - 1, j - 1);
            if (!(value > lo && value <= hi))
            {
                std::ostringstream msg;
                msg << styleName << ": property '" << name << "' of type pair (" << i << "," << j
                    << ") is " << value << (unit[0] ? " " : "") << unit << "; allowed: " << allowed;
                lmp->error->all(FLERR, msg.str().c_str());
            }
            matrix->data[i][j] = value;
        }
    }
    return matrix;
}

MatrixProperty* createStiffness(PropertyRegistry& registry, const char*, bool)
{
    return readChecked(registry, "kn", "N/m", 0.0, HUGE_VAL, "kn > 0 (a spring constant in N/m)");
}

MatrixProperty* createTangentialStiffness(PropertyRegistry& registry, const char*, bool)
{
    return readChecked(registry, "kt", "N/m", 0.0, HUGE_VAL, "kt > 0 (a spring constant in N/m)");
}

MatrixProperty* createRestitution(PropertyRegistry& registry, const char*, bool)
{
    return readChecked(registry, "coefficientRestitution", "", 0.0, 1.0, "0 < coefficientRestitution <= 1");
}

//- 2 zeta(e) per type pair, so that eta = 2 zeta sqrt(m* K) costs one sqrt.
MatrixProperty* createTwiceDampingRatio(PropertyRegistry& registry, const char* caller, bool checks)
{
    MatrixProperty* matrix = createRestitution(registry, caller, checks);
    for (int i = 1; i < matrix->rows; ++i)
    {
        for (int j = 1; j < matrix->cols; ++j)
        {
            matrix->data[i][j] = 2.0 * bedflow::contact::voigtDampingRatio(matrix->data[i][j]);
        }
    }
    return matrix;
}

}  // namespace

void NormalModel<VOIGT>::postSettings(IContactHistorySetup*, ContactModelBase*)
{
    // The settings parser of LIGGGHTS reports a bad value without naming the
    // contact model or the allowed values: complete its message (it is
    // raised by the caller right after this call).
    if (settings_ && !settings_->error_message.empty())
    {
        settings_->error_message = std::string(cmb_->is_wall() ? "fix wall/gran " : "pair_style gran ")
            + styleName + ": " + settings_->error_message
            + ". Allowed settings: tension on|off, use_kt on|off, tangential_damping on|off"
              " (and those of the other selected sub-models)";
    }
    settings_ = nullptr;
}

void NormalModel<VOIGT>::connectToProperties(PropertyRegistry& registry)
{
    registry.registerProperty("bedflow_voigt_kn", &createStiffness);
    registry.registerProperty("bedflow_voigt_2zeta", &createTwiceDampingRatio);
    registry.connect("bedflow_voigt_kn", stiffness_, styleName);
    registry.connect("bedflow_voigt_2zeta", twiceDampingRatio_, styleName);
    registry.registerProperty("bedflow_voigt_e", &createRestitution);
    registry.connect("bedflow_voigt_e", restitution_, styleName);
    if (useKt_)
    {
        registry.registerProperty("bedflow_voigt_kt", &createTangentialStiffness);
        registry.connect("bedflow_voigt_kt", tangentialStiffness_, styleName);
    }
    if (force->cg_active())
    {
        error->cg(FLERR, styleName);
    }
    bedflow::reportVoigtLawToListeners(*modify, cmb_->is_wall(), stiffness_, restitution_, allowTension_);
}

}  // namespace ContactModels
}  // namespace LIGGGHTS

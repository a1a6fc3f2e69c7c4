#include "contact/rolling_model_contact_circle.h"

#include "error.h"
#include "fix_property_global.h"
#include "property_registry.h"

#include <sstream>

namespace LIGGGHTS
{
namespace ContactModels
{

namespace
{
MatrixProperty* createAlpha(PropertyRegistry& registry, const char*, bool)
{
    const char* style = "rolling_friction contact_circle";
    LAMMPS* lmp = registry.getLAMMPS();
    const int n = registry.max_type();
    MatrixProperty* matrix = new MatrixProperty(n + 1, n + 1);
    FixPropertyGlobal* p = registry.getGlobalProperty("coefficientRollingFriction", "property/global",
                                                      "peratomtypepair", n, n, style);
    for (int i = 1; i <= n; ++i)
        for (int j = 1; j <= n; ++j)
        {
            const double v = p->compute_array(i - 1, j - 1);
            if (!(v >= 0.0))
            {
                std::ostringstream msg;
                msg << style << ": property 'coefficientRollingFriction' of type pair (" << i << "," << j << ") is "
                    << v << "; allowed: alpha >= 0";
                lmp->error->all(FLERR, msg.str().c_str());
            }
            matrix->data[i][j] = v;
        }
    return matrix;
}
}  // namespace

void RollingModel<ROLLING_CONTACT_CIRCLE>::connectToProperties(PropertyRegistry& registry)
{
    registry.registerProperty("bedflow_rolling_alpha", &createAlpha);
    registry.connect("bedflow_rolling_alpha", alpha_, "rolling_friction contact_circle");
}

}  // namespace ContactModels
}  // namespace LIGGGHTS

// LIGGGHTS rolling model `contact_circle`: the study's rolling resistance
// M_r = 3/8 alpha r_c |F_n| (contact/rolling_resistance_law.h), opposing the
// tangential part of the relative angular velocity.
//
//   pair_style gran model voigt tangential history rolling_friction contact_circle
// Property: coefficientRollingFriction (peratomtypepair, alpha >= 0).
// Like every constant-torque (type A) rolling model it flips sign when the
// rolling velocity passes zero; it is meant for rolling, not for resting
// contacts at large time steps.
#ifndef BEDFLOW_ROLLING_MODEL_CONTACT_CIRCLE_H
#define BEDFLOW_ROLLING_MODEL_CONTACT_CIRCLE_H

#include "contact_models.h"
#include "rolling_model_base.h"

#include "contact/rolling_resistance_law.h"

namespace LIGGGHTS
{
namespace ContactModels
{

//- Identifier of `contact_circle` in the contact-model hash (unused by LIGGGHTS' own: 1-6).
static const int ROLLING_CONTACT_CIRCLE = 30;

template<>
class RollingModel<ROLLING_CONTACT_CIRCLE> : public RollingModelBase
{
public:
    RollingModel(LAMMPS* lmp, IContactHistorySetup* hsetup, ContactModelBase* cmb)
        : RollingModelBase(lmp, hsetup, cmb)
    {}

    void registerSettings(Settings&) {}
    void postSettings(IContactHistorySetup*, ContactModelBase*) {}
    void connectToProperties(PropertyRegistry& registry);

    void surfacesIntersect(SurfacesIntersectData& sidata, ForceData& iForces, ForceData& jForces)
    {
        const double* en = sidata.en;
        double w[3];
        if (sidata.is_wall)
        {
            w[0] = sidata.wr1;
            w[1] = sidata.wr2;
            w[2] = sidata.wr3;
        }
        else
        {
            // the pair's own copies (a static partner of bedflow/staticbed
            // is no atom: its omega_j is zero)
            const double* wi = sidata.omega_i;
            const double* wj = sidata.omega_j;
            w[0] = wi[0] - wj[0];
            w[1] = wi[1] - wj[1];
            w[2] = wi[2] - wj[2];
        }
        // rolling = the tangential part of the relative angular velocity
        const double wn = w[0] * en[0] + w[1] * en[1] + w[2] * en[2];
        w[0] -= wn * en[0];
        w[1] -= wn * en[1];
        w[2] -= wn * en[2];
        const double wMag = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        if (wMag <= 0.0) return;
        const double rc = bedflow::contact::contactCircleRadius(sidata.radi, sidata.is_wall ? 0.0 : sidata.radj,
                                                                sidata.deltan);
        const double m = bedflow::contact::rollingResistanceTorque(alpha_[sidata.itype][sidata.jtype], rc, sidata.Fn);
        const double s = m / wMag;
        iForces.delta_torque[0] -= s * w[0];
        iForces.delta_torque[1] -= s * w[1];
        iForces.delta_torque[2] -= s * w[2];
        jForces.delta_torque[0] += s * w[0];
        jForces.delta_torque[1] += s * w[1];
        jForces.delta_torque[2] += s * w[2];
    }

    void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
    void endPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
    void surfacesClose(SurfacesCloseData&, ForceData&, ForceData&) {}

private:
    double** alpha_ = nullptr;  //- rolling friction coefficient per type pair
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif

// LIGGGHTS normal model `voigt`: the study's linear spring-dashpot, a thin
// adapter around the pure law in voigt_law.h.
//
//   pair_style gran model voigt tangential history [tension on|off] [use_kt on|off] [tangential_damping on|off]
//   fix ID all wall/gran model voigt tangential history ... (primitive or mesh)
//
// Properties (fix property/global ... peratomtypepair n v11 v12 ...):
//   kn                      spring constant K [N/m], > 0
//   coefficientRestitution  e, 0 < e <= 1; damping eta = 2 zeta(e) sqrt(m* K)
//   kt                      tangential spring [N/m], > 0, only with use_kt on
//   coefficientFriction     Coulomb slider (read by `tangential history`)
// Settings:
//   tension on (default)    F_n may become tensile at the end of the contact:
//                           the law's exact restitution e
//   tension off             F_n clipped at 0: shorter contact, higher rebound
//   use_kt off (default)    tangential spring = K (the study's form)
//   tangential_damping on   tangential dashpot = eta (the study's form)
#ifndef BEDFLOW_NORMAL_MODEL_VOIGT_H
#define BEDFLOW_NORMAL_MODEL_VOIGT_H

#include "contact_models.h"
#include "normal_model_base.h"
#include "settings.h"

#include "contact/voigt_law.h"

namespace LIGGGHTS
{
namespace ContactModels
{

//- Model identifier of `voigt` in LIGGGHTS' contact-model hash (6 bits,
//  unused by the shipped models, which take 0-12).
static const int VOIGT = 40;

template<>
class NormalModel<VOIGT> : public NormalModelBase
{
public:
    NormalModel(LAMMPS* lmp, IContactHistorySetup* hsetup, ContactModelBase* cmb)
        : NormalModelBase(lmp, hsetup, cmb), cmb_(cmb)
    {}

    void registerSettings(Settings& settings)
    {
        settings.registerOnOff("tension", allowTension_, true);
        settings.registerOnOff("use_kt", useKt_, false);
        settings.registerOnOff("tangential_damping", tangentialDamping_, true);
        settings_ = &settings;
    }

    void postSettings(IContactHistorySetup*, ContactModelBase*);

    void connectToProperties(PropertyRegistry& registry);

    double stressStrainExponent() { return 1.0; }

    inline void surfacesIntersect(SurfacesIntersectData& sidata, ForceData& iForces, ForceData& jForces)
    {
        if (sidata.contact_flags)
        {
            *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
        }
        const int itype = sidata.itype;
        const int jtype = sidata.jtype;
        const double stiffness = stiffness_[itype][jtype];
        const double damping = twiceDampingRatio_[itype][jtype] * std::sqrt(sidata.meff * stiffness);

        const bedflow::contact::VoigtNormalForce fn = bedflow::contact::voigtNormalForce(
            stiffness, damping, sidata.deltan, -sidata.vn, allowTension_);

        sidata.Fn = fn.total;
        sidata.kn = stiffness;
        sidata.gamman = damping;
        sidata.kt = useKt_ ? tangentialStiffness_[itype][jtype] : stiffness;
        sidata.gammat = tangentialDamping_ ? damping : 0.0;

        if (sidata.is_wall)
        {
            const double f = fn.total * sidata.area_ratio;
            iForces.delta_F[0] += f * sidata.en[0];
            iForces.delta_F[1] += f * sidata.en[1];
            iForces.delta_F[2] += f * sidata.en[2];
        }
        else
        {
            const double fx = fn.total * sidata.en[0];
            const double fy = fn.total * sidata.en[1];
            const double fz = fn.total * sidata.en[2];
            iForces.delta_F[0] += fx;
            iForces.delta_F[1] += fy;
            iForces.delta_F[2] += fz;
            jForces.delta_F[0] -= fx;
            jForces.delta_F[1] -= fy;
            jForces.delta_F[2] -= fz;
        }
    }

    void surfacesClose(SurfacesCloseData& scdata, ForceData&, ForceData&)
    {
        if (scdata.contact_flags)
        {
            *scdata.contact_flags |= CONTACT_NORMAL_MODEL;
        }
    }

    void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
    void endPass(SurfacesIntersectData&, ForceData&, ForceData&) {}

private:
    ContactModelBase* cmb_;
    Settings* settings_ = nullptr;  //- alive from registerSettings to postSettings only

    double** stiffness_ = nullptr;            //- K per type pair [N/m]
    double** twiceDampingRatio_ = nullptr;    //- 2 zeta(e) per type pair [-]
    double** restitution_ = nullptr;          //- e per type pair [-] (for the advisor)
    double** tangentialStiffness_ = nullptr;  //- kt per type pair [N/m], use_kt only

    bool allowTension_ = true;
    bool useKt_ = false;
    bool tangentialDamping_ = true;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif

// StaticPartnerContact for one compiled contact-model combination: LIGGGHTS'
// ContactModel<Style>, fed as pair_style gran (LIGGGHTS 3.8,
// pair_gran_base.h) feeds it a pair whose partner j is in the freeze group:
// same SurfacesIntersectData fields, v_j = omega_j = 0, m* = m_i, and only
// the particle's share of the force kept. Included by the registration
// table only (one instantiation per registered combination).
#ifndef BEDFLOW_STATIC_PARTNER_CONTACT_MODEL_H
#define BEDFLOW_STATIC_PARTNER_CONTACT_MODEL_H

#include "contact/static_partner_contact.h"

#include "atom.h"
#include "contact_interface.h"
#include "contact_models.h"
#include "error.h"
#include "force.h"
#include "pointers.h"
#include "settings.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

namespace bedflow
{

template<class Style>
class StaticPartnerContactModel : public StaticPartnerContact,
                                  private LAMMPS_NS::Pointers,
                                  private LIGGGHTS::IContactHistorySetup
{
public:
    explicit StaticPartnerContactModel(LAMMPS_NS::LAMMPS* lmp)
        : LAMMPS_NS::Pointers(lmp),
          model_(lmp, this, false /* evaluated as a pair, not as a wall */, Style::HASHCODE)
    {
        std::memset(static_cast<void*>(&sidata_), 0, sizeof sidata_);
        sidata_.area_ratio = 1.0;
        sidata_.is_wall = false;
        sidata_.computeflag = 1;
    }

    void settings(int narg, char** arg) override
    {
        ::Settings parsed(lmp);
        model_.registerSettings(parsed);
        const bool ok = parsed.parseArguments(narg, arg);
        model_.postSettings(this);
        if (!ok) error->all(FLERR, parsed.error_message.c_str());
    }

    int historySize() const override { return historySize_; }

    void init() override { model_.connectToProperties(force->registry); }

    bool addContact(int i, const StaticSphere& sphere, double* history, bool updateHistory, double* f,
                    double* torque) override
    {
        LIGGGHTS::ContactModels::SurfacesIntersectData& sd = sidata_;
        const double* xi = atom->x[i];
        const double delx = xi[0] - sphere.x[0];
        const double dely = xi[1] - sphere.x[1];
        const double delz = xi[2] - sphere.x[2];
        const double rsq = delx * delx + dely * dely + delz * delz;
        const double radi = atom->radius[i];
        const double radsum = radi + sphere.radius;
        if (!(rsq < radsum * radsum)) return false;

        sd.i = i;
        sd.j = -1;  // no atom: a model that reads atom arrays at j is not registered for static partners
        sd.radi = radi;
        sd.radj = sphere.radius;
        sd.delta[0] = delx;
        sd.delta[1] = dely;
        sd.delta[2] = delz;
        sd.rsq = rsq;
        sd.radsum = radsum;
        sd.contact_flags = &contactFlags_;
        sd.contact_history = history;
        sd.v_i = atom->v[i];
        sd.v_j = zero_;
        sd.itype = atom->type[i];
        sd.jtype = sphere.type;
        sd.shearupdate = updateHistory ? 1 : 0;
        iForces_.reset();
        jForces_.reset();
        if (!model_.checkSurfaceIntersect(sd)) return false;

        const double r = std::sqrt(rsq);
        const double rinv = 1.0 / r;
        const double mi = atom->rmass ? atom->rmass[i] : atom->mass[sd.itype];
        sd.r = r;
        sd.rinv = rinv;
        sd.meff = mi;  // the partner never moves: m* = m_i
        sd.mi = mi;
        sd.mj = mi;
        sd.en[0] = delx * rinv;
        sd.en[1] = dely * rinv;
        sd.en[2] = delz * rinv;
        sd.omega_i = atom->omega[i];
        sd.omega_j = zero_;

        model_.surfacesIntersect(sd, iForces_, jForces_);
        model_.endSurfacesIntersect(sd, nullptr, iForces_, jForces_);
        for (int k = 0; k < 3; ++k)
        {
            f[k] += iForces_.delta_F[k];
            torque[k] += iForces_.delta_torque[k];
        }
        return true;
    }

private:
    int add_history_value(std::string, std::string) override { return historySize_++; }

    int historySize_ = 0;  // counted by the model's constructor: declared before model_
    LIGGGHTS::ContactModels::SurfacesIntersectData sidata_;
    LIGGGHTS::ContactModels::ForceData iForces_;
    LIGGGHTS::ContactModels::ForceData jForces_;
    LIGGGHTS::ContactModels::ContactModel<Style> model_;
    int contactFlags_ = 0;
    double zero_[3] = {0.0, 0.0, 0.0};
};

template<class Style>
StaticPartnerContact* createStaticPartnerContactModel(LAMMPS_NS::LAMMPS* lmp)
{
    return new StaticPartnerContactModel<Style>(lmp);
}

}  // namespace bedflow

#endif

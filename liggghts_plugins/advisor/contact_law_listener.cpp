#include "advisor/contact_law_listener.h"

#include "fix.h"
#include "modify.h"

namespace bedflow
{

void reportVoigtLawToListeners(LAMMPS_NS::Modify& modify, bool isWall, double** stiffness,
                               double** restitution, bool allowTension)
{
    for (int i = 0; i < modify.nfix; ++i)
    {
        if (auto* listener = dynamic_cast<ContactLawListener*>(modify.fix[i]))
        {
            listener->reportVoigtLaw(isWall, stiffness, restitution, allowTension);
        }
    }
}

}  // namespace bedflow

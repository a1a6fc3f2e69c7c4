#include "contact/static_partner_contact.h"

#include <map>

namespace bedflow
{

namespace
{
std::map<std::int64_t, StaticPartnerContactCreator>& creators()
{
    static std::map<std::int64_t, StaticPartnerContactCreator> table;
    return table;
}
}  // namespace

void addStaticPartnerContact(std::int64_t hash, StaticPartnerContactCreator creator)
{
    creators()[hash] = creator;
}

StaticPartnerContact* createStaticPartnerContact(LAMMPS_NS::LAMMPS* lmp, std::int64_t hash)
{
    const auto it = creators().find(hash);
    return it == creators().end() ? nullptr : it->second(lmp);
}

}  // namespace bedflow

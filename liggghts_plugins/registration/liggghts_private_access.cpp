// See liggghts_private_access.h for why this file exists.
//
// The standard explicit-instantiation access idiom: access checking does not
// apply to the template arguments of an explicit instantiation, so
// `&Modify::fix_map` may be named there; the instantiated template hands the
// member pointer out through a friend function.
#include "registration/liggghts_private_access.h"

#include "modify.h"

namespace bedflow
{

namespace
{

using FixMap = std::map<std::string, FixCreator>;

struct FixMapTag
{
    using type = FixMap* LAMMPS_NS::Modify::*;
    friend type memberPointer(FixMapTag);
};

template<class Tag, typename Tag::type Member>
struct ExportMember
{
    friend typename Tag::type memberPointer(Tag) { return Member; }
};

template struct ExportMember<FixMapTag, &LAMMPS_NS::Modify::fix_map>;

}  // namespace

void addFixStyle(LAMMPS_NS::Modify& modify, const std::string& keyword, FixCreator creator)
{
    (*(modify.*memberPointer(FixMapTag{})))[keyword] = creator;
}

}  // namespace bedflow

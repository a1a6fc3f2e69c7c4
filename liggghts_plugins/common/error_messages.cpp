#include "common/error_messages.h"

#include "lammps.h"
#include "universe.h"

#include <cstring>

namespace bedflow
{

void withoutSpecialMessages(LAMMPS_NS::LAMMPS& lmp)
{
    // in place: the same length, in LIGGGHTS' own buffer
    char* word = lmp.universe->version ? std::strstr(lmp.universe->version, "PUBLIC") : nullptr;
    if (word) std::memcpy(word, "Public", 6);
}

}  // namespace bedflow

// LIGGGHTS' error messages without the "special messages".
//
// LIGGGHTS 3.8 adds, at random to one error in five, a "Comment from the
// off" or a "Tip of the day" after the message, which it prints from a
// std::string that has already been destroyed (SpecialMessages::
// generate_message returns msg.c_str() of a local): a second error line of
// garbage bytes, a read of freed memory that AddressSanitizer reports. It
// does so only when the version string names the PUBLIC edition, so the
// drivers of bedflow spell that word differently in it. Restart files carry
// the version; LIGGGHTS only warns when a file's differs, and reads the
// version numbers, which stay.
#ifndef BEDFLOW_ERROR_MESSAGES_H
#define BEDFLOW_ERROR_MESSAGES_H

namespace LAMMPS_NS
{
class LAMMPS;
}

namespace bedflow
{

//- Call once per LIGGGHTS instance, right after it is made.
void withoutSpecialMessages(LAMMPS_NS::LAMMPS& lmp);

}  // namespace bedflow

#endif

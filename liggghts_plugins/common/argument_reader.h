// Reads the arguments of a bedflow fix or compute, one keyword at a time,
// and refuses anything wrong with a message naming the style, the keyword,
// the bad value and what is allowed.  Unknown keywords are errors.
#ifndef BEDFLOW_ARGUMENT_READER_H
#define BEDFLOW_ARGUMENT_READER_H

#include <initializer_list>
#include <string>

namespace LAMMPS_NS
{
class LAMMPS;
}

namespace bedflow
{

class ArgumentReader
{
public:
    //- `style` is e.g. "fix bedflow/advisor", `id` the fix/compute id;
    //  reading starts at arg[first].
    ArgumentReader(LAMMPS_NS::LAMMPS* lmp, std::string style, std::string id, int narg, char** arg, int first);

    bool done() const { return next_ >= narg_; }

    //- The next keyword (advances).
    std::string keyword();

    //- The value of `key`, checked; each advances by one argument.
    double real(const std::string& key);                    // any finite number
    double positive(const std::string& key);                // > 0
    double nonNegative(const std::string& key);             // >= 0
    double fraction(const std::string& key);                // 0 < x < 1
    long integerAtLeast(const std::string& key, long lo);   // integer >= lo
    std::string word(const std::string& key);               // any word
    std::string choice(const std::string& key, std::initializer_list<const char*> allowed);
    bool onOff(const std::string& key);                     // on|off|yes|no

    [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& allowed) const;
    [[noreturn]] void unknown(const std::string& key, const std::string& allowedKeywords) const;
    [[noreturn]] void failMessage(const std::string& message) const;

    //- "fix bedflow/advisor (id adv)"
    std::string where() const;

private:
    std::string take(const std::string& key, const std::string& allowed);

    LAMMPS_NS::LAMMPS* lmp_;
    std::string style_;
    std::string id_;
    int narg_;
    char** arg_;
    int next_;
};

}  // namespace bedflow

#endif

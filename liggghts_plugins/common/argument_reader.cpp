#include "common/argument_reader.h"

#include "error.h"
#include "lammps.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace bedflow
{

ArgumentReader::ArgumentReader(LAMMPS_NS::LAMMPS* lmp, std::string style, std::string id, int narg,
                               char** arg, int first)
    : lmp_(lmp), style_(std::move(style)), id_(std::move(id)), narg_(narg), arg_(arg), next_(first)
{}

std::string ArgumentReader::where() const
{
    return style_ + " (id " + id_ + ")";
}

void ArgumentReader::failMessage(const std::string& message) const
{
    lmp_->error->all(FLERR, (where() + ": " + message).c_str());
    std::abort();  // not reached: error->all ends the run
}

void ArgumentReader::fail(const std::string& key, const std::string& value, const std::string& allowed) const
{
    failMessage("keyword '" + key + "' has value '" + value + "'; allowed: " + allowed);
}

void ArgumentReader::unknown(const std::string& key, const std::string& allowedKeywords) const
{
    failMessage("unknown keyword '" + key + "'; allowed keywords: " + allowedKeywords);
}

std::string ArgumentReader::keyword()
{
    return arg_[next_++];
}

std::string ArgumentReader::take(const std::string& key, const std::string& allowed)
{
    if (next_ >= narg_)
    {
        failMessage("keyword '" + key + "' needs a value (missing); allowed: " + allowed);
    }
    return arg_[next_++];
}

namespace
{
bool parseReal(const std::string& text, double& value)
{
    errno = 0;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return !text.empty() && end && *end == '\0' && errno == 0 && std::isfinite(value);
}
}  // namespace

double ArgumentReader::real(const std::string& key)
{
    const std::string allowed = "a finite number";
    const std::string text = take(key, allowed);
    double value;
    if (!parseReal(text, value)) fail(key, text, allowed);
    return value;
}

double ArgumentReader::positive(const std::string& key)
{
    const std::string allowed = "a number > 0";
    const std::string text = take(key, allowed);
    double value;
    if (!parseReal(text, value) || !(value > 0.0)) fail(key, text, allowed);
    return value;
}

double ArgumentReader::nonNegative(const std::string& key)
{
    const std::string allowed = "a number >= 0";
    const std::string text = take(key, allowed);
    double value;
    if (!parseReal(text, value) || !(value >= 0.0)) fail(key, text, allowed);
    return value;
}

double ArgumentReader::fraction(const std::string& key)
{
    const std::string allowed = "a number between 0 and 1 (exclusive)";
    const std::string text = take(key, allowed);
    double value;
    if (!parseReal(text, value) || !(value > 0.0 && value < 1.0)) fail(key, text, allowed);
    return value;
}

long ArgumentReader::integerAtLeast(const std::string& key, long lo)
{
    const std::string allowed = "an integer >= " + std::to_string(lo);
    const std::string text = take(key, allowed);
    errno = 0;
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno != 0 || value < lo) fail(key, text, allowed);
    return value;
}

std::string ArgumentReader::word(const std::string& key)
{
    return take(key, "a word");
}

std::string ArgumentReader::choice(const std::string& key, std::initializer_list<const char*> allowed)
{
    std::ostringstream list;
    bool first = true;
    for (const char* a : allowed)
    {
        list << (first ? "" : "|") << a;
        first = false;
    }
    const std::string text = take(key, list.str());
    for (const char* a : allowed)
    {
        if (text == a) return text;
    }
    fail(key, text, list.str());
}

bool ArgumentReader::onOff(const std::string& key)
{
    const std::string v = choice(key, {"on", "off", "yes", "no"});
    return v == "on" || v == "yes";
}

}  // namespace bedflow

#include "bedflow/coupling/drag/DragLaw.hpp"

#include <cmath>
#include <stdexcept>

namespace bedflow::coupling {

double particleReynolds(const DragInput& in)
{
    return in.gasDensity * in.slipSpeed * in.diameter / in.gasViscosity;
}

double schillerNaumannCd(double reynolds)
{
    if (!(reynolds > 0.0)) {
        throw std::invalid_argument(
            "schillerNaumannCd: Reynolds number must be > 0, got "
            + std::to_string(reynolds));
    }
    if (reynolds > 1000.0) {
        return 0.44;
    }
    return 24.0 / reynolds * (1.0 + 0.15 * std::pow(reynolds, 0.687));
}

double DragLaw::forceMagnitude(const DragInput& in) const
{
    const double volume = M_PI * in.diameter * in.diameter * in.diameter / 6.0;
    return in.voidFraction * beta(in) * volume * in.slipSpeed;
}

std::unique_ptr<DragLaw> DragLawRegistry::create(const std::string& name) const
{
    const auto it = creators_.find(name);
    if (it == creators_.end()) {
        std::string valid;
        for (const auto& n : names()) {
            valid += (valid.empty() ? "" : ", ") + n;
        }
        throw std::invalid_argument(
            "Unknown drag law type " + name + ". Valid types are: " + valid);
    }
    return it->second();
}

std::vector<std::string> DragLawRegistry::names() const
{
    std::vector<std::string> out;
    for (const auto& kv : creators_) {
        out.push_back(kv.first);
    }
    return out;
}

void DragLawRegistry::add(const std::string& name, Creator creator)
{
    creators_[name] = std::move(creator);
}

}  // namespace bedflow::coupling

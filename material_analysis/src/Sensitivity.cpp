#include "bedflow/material/Sensitivity.hpp"

#include "bedflow/material/Smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace bedflow::material {
namespace {

double slope(const std::vector<std::pair<double, double>>& xy) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(xy.size());
    for (const auto& [x, y] : xy) { sx += x; sy += y; sxx += x * x; sxy += x * y; }
    const double det = n * sxx - sx * sx;
    return det > 0 ? (n * sxy - sx * sy) / det : std::nan("");
}

bool distinct(const std::vector<std::pair<double, double>>& xy) {
    for (const auto& p : xy)
        if (std::abs(p.first - xy.front().first) > 1e-12 * (1 + std::abs(p.first))) return true;
    return false;
}

} // namespace

SensitivityResult computeSensitivities(const std::vector<TrueCurve>& curves, const std::vector<double>& strains) {
    SensitivityResult r;
    for (double e : strains) {
        std::map<double, std::vector<std::pair<double, double>>> byTemperature, byRate;
        for (const auto& c : curves) {
            if (c.trueStrain.empty() || e < c.trueStrain.front() || e > c.trueStrain.back()) {
                r.notes.push_back(c.name + " does not reach true strain " + std::to_string(e) + "; left out there");
                continue;
            }
            // Local quadratic smoothing around e (about 1 % of the points each side).
            const SmoothedSeries sm = smoothQuadratic(c.trueStrain, c.trueStress, std::max<std::size_t>(2, c.trueStrain.size() / 100));
            const double s = interpolate(c.trueStrain, sm.value, e);
            // Group keys rounded so that 2.8e-4 written twice is one group.
            const double tKey = std::round(c.temperature * 1e6) / 1e6;
            const double rKey = std::exp(std::round(std::log(c.strainRate) * 1e9) / 1e9);
            byTemperature[tKey].emplace_back(std::log(c.strainRate), std::log(s));
            byRate[rKey].emplace_back(c.temperature, s);
        }
        for (const auto& [T, xy] : byTemperature)
            if (xy.size() >= 2 && distinct(xy)) r.rateSensitivity.push_back({T, e, slope(xy), xy.size()});
        for (const auto& [rate, xy] : byRate)
            if (xy.size() >= 2 && distinct(xy)) r.temperatureSensitivity.push_back({rate, e, slope(xy), xy.size()});
    }
    return r;
}

} // namespace bedflow::material

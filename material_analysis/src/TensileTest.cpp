#include "bedflow/material/TensileTest.hpp"

#include "bedflow/material/InputError.hpp"
#include "bedflow/material/Smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedflow::material {
namespace {

// Trapezoidal integral of s de from the first point to strain `upTo`.
double energyTo(const std::vector<double>& e, const std::vector<double>& s, double upTo) {
    double w = 0.5 * s.front() * e.front(); // from the origin to the first point
    for (std::size_t k = 1; k < e.size(); ++k) {
        if (e[k] <= upTo) {
            w += 0.5 * (s[k] + s[k - 1]) * (e[k] - e[k - 1]);
            continue;
        }
        const double sUp = interpolate(e, s, upTo);
        w += 0.5 * (sUp + s[k - 1]) * (upTo - e[k - 1]);
        break;
    }
    return w;
}

} // namespace

TensileTestResult analyseTensileTest(const std::vector<double>& e, const std::vector<double>& s,
                                     const TensileTestOptions& o, const std::string& name) {
    const std::size_t n = e.size();
    if (n < 10 || s.size() != n)
        throw InputError::atLine(name, 0, "", std::to_string(n) + " rows",
                                 "at least 10 rows of engineering strain and stress");
    for (std::size_t k = 1; k < n; ++k)
        if (!(e[k] > e[k - 1]))
            throw InputError(name + ": engineering strain must increase from row to row; row " +
                             std::to_string(k + 1) + " has " + std::to_string(e[k]) +
                             " after " + std::to_string(e[k - 1]) +
                             " (sort the data or cut the unloading part)");
    const std::size_t h = o.smoothingHalfWidth ? o.smoothingHalfWidth : std::max<std::size_t>(3, n / 100);
    const SmoothedSeries smooth = smoothQuadratic(e, s, h);

    TensileTestResult r;
    const auto itMax = std::max_element(smooth.value.begin(), smooth.value.end());
    const std::size_t iU = static_cast<std::size_t>(itMax - smooth.value.begin());
    r.ultimateTensileStrength = *itMax;
    r.uniformElongation = e[iU];
    r.totalElongation = e.back();
    if (!(r.ultimateTensileStrength > 0.0))
        throw InputError(name + ": the largest smoothed stress is " +
                         std::to_string(r.ultimateTensileStrength) +
                         " MPa; allowed: a tensile curve with positive stress (tension positive)");

    if (o.elasticModulus) {
        if (!(*o.elasticModulus > 0.0 && std::isfinite(*o.elasticModulus)))
            throw InputError::atKey(name, "modulus", std::to_string(*o.elasticModulus),
                                    "a finite modulus > 0 (MPa)");
        r.elasticModulus = *o.elasticModulus;
    } else {
        // Slope of the loading line between 10 % and 50 % of UTS, before the UTS.
        double sx = 0, sy = 0, sxx = 0, sxy = 0, c = 0;
        for (std::size_t k = 0; k < iU; ++k) {
            if (s[k] < 0.1 * r.ultimateTensileStrength) continue;
            if (s[k] > 0.5 * r.ultimateTensileStrength) break;
            sx += e[k]; sy += s[k]; sxx += e[k] * e[k]; sxy += e[k] * s[k]; c += 1;
        }
        const double det = c * sxx - sx * sx;
        if (c < 3 || !(det > 0))
            throw InputError(name + ": cannot estimate the elastic modulus (fewer than 3 points "
                             "between 10 % and 50 % of UTS); allowed: give --modulus (MPa)");
        r.elasticModulus = (c * sxy - sx * sy) / det;
        r.modulusEstimated = true;
    }
    // Proof stress: first crossing of the lightly smoothed curve with the offset line.
    const SmoothedSeries light = smoothQuadratic(e, s, 2);
    r.proofStress = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 1; k < n; ++k) {
        const double d0 = light.value[k - 1] - r.elasticModulus * (e[k - 1] - o.proofOffset);
        const double d1 = light.value[k] - r.elasticModulus * (e[k] - o.proofOffset);
        if (d0 > 0 && d1 <= 0) {
            const double t = d0 / (d0 - d1);
            r.proofStress = light.value[k - 1] + t * (light.value[k] - light.value[k - 1]);
            break;
        }
    }
    for (double strain : o.energyStrains)
        r.energyAt.emplace_back(strain, strain <= e.back() ? energyTo(e, s, strain)
                                                           : std::numeric_limits<double>::quiet_NaN());
    r.energyToFracture = energyTo(e, s, e.back());
    r.ecoIndexEnergyToNecking = energyTo(e, s, r.uniformElongation);
    r.ecoIndexUtsTimesUniformElongation = r.ultimateTensileStrength * r.uniformElongation;

    for (std::size_t k = 0; k <= iU; ++k) {
        if (e[k] <= -1.0) continue;
        const double epsT = std::log1p(e[k]);
        const double sigT = s[k] * (1.0 + e[k]);
        r.trueStrain.push_back(epsT);
        r.trueStress.push_back(sigT);
        r.plasticStrain.push_back(epsT - sigT / r.elasticModulus);
    }
    if (r.trueStrain.size() >= 3)
        r.workHardeningRate = smoothQuadratic(r.trueStrain, r.trueStress, h).derivative;
    else
        r.workHardeningRate.assign(r.trueStrain.size(), 0.0);
    return r;
}

} // namespace bedflow::material

#include "bedflow/material/FlowCurve.hpp"

#include "bedflow/material/InputError.hpp"

#include <cmath>

namespace bedflow::material {

FlowCurve window(const FlowCurve& curve, double minPlasticStrain, double maxPlasticStrain) {
    FlowCurve out;
    out.name = curve.name;
    out.strainRate = curve.strainRate;
    out.temperature = curve.temperature;
    for (std::size_t k = 0; k < curve.plasticStrain.size(); ++k) {
        const double e = curve.plasticStrain[k];
        if (e >= minPlasticStrain && e <= maxPlasticStrain && e > 0.0 && curve.trueStress[k] > 0.0) {
            out.plasticStrain.push_back(e);
            out.trueStress.push_back(curve.trueStress[k]);
            if (!curve.temperatureAlong.empty()) out.temperatureAlong.push_back(curve.temperatureAlong[k]);
        }
    }
    return out;
}

std::vector<std::vector<std::size_t>> testConditions(const std::vector<double>& T, const std::vector<double>& rate) {
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < T.size(); ++i) {
        bool placed = false;
        for (auto& g : groups) {
            const std::size_t j = g.front();
            if (std::abs(T[j] - T[i]) < 0.5 && std::isfinite(rate[j]) && std::isfinite(rate[i]) &&
                std::abs(std::log(rate[j] / rate[i])) < std::log(1.25)) {
                g.push_back(i);
                placed = true;
                break;
            }
        }
        if (!placed) groups.push_back({i});
    }
    return groups;
}

void applyTaylorQuinney(FlowCurve& c, double beta, double density, double specificHeat) {
    c.temperatureAlong.assign(c.plasticStrain.size(), c.temperature);
    double heat = 0; // [J/m^3]
    for (std::size_t k = 1; k < c.plasticStrain.size(); ++k) {
        const double de = c.plasticStrain[k] - c.plasticStrain[k - 1];
        if (de > 0) heat += 0.5 * (c.trueStress[k] + c.trueStress[k - 1]) * 1e6 * de;
        c.temperatureAlong[k] = c.temperature + beta * heat / (density * specificHeat);
    }
}

namespace {

struct LinearHardening {
    double A, B, sse;
};

// Weighted linear least squares of sigma = A + B x, x = eps^n, weight 1/sigma^2.
LinearHardening solveForN(const std::vector<double>& eps, const std::vector<double>& sigma,
                          double n) {
    double s00 = 0, s01 = 0, s11 = 0, b0 = 0, b1 = 0;
    for (std::size_t k = 0; k < eps.size(); ++k) {
        const double w = 1.0 / (sigma[k] * sigma[k]);
        const double x = std::pow(eps[k], n);
        s00 += w;
        s01 += w * x;
        s11 += w * x * x;
        b0 += w * sigma[k];
        b1 += w * x * sigma[k];
    }
    const double det = s00 * s11 - s01 * s01;
    if (!(std::abs(det) > 0.0)) return {b0 / s00, 0.0, std::numeric_limits<double>::infinity()};
    const double A = (b0 * s11 - b1 * s01) / det;
    const double B = (s00 * b1 - s01 * b0) / det;
    double sse = 0;
    for (std::size_t k = 0; k < eps.size(); ++k) {
        const double r = (A + B * std::pow(eps[k], n) - sigma[k]) / sigma[k];
        sse += r * r;
    }
    return {A, B, sse};
}

} // namespace

HardeningFit fitHardening(const std::vector<double>& eps, const std::vector<double>& sigma,
                          double minN, double maxN) {
    if (eps.size() < 4 || eps.size() != sigma.size())
        throw InputError("hardening fit: " + std::to_string(eps.size()) +
                         " points in the fit window is not allowed; allowed: at least 4 points "
                         "with plastic strain > 0 and stress > 0");
    const int grid = 40;
    double bestN = minN, bestSse = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= grid; ++i) {
        const double n = minN + (maxN - minN) * i / grid;
        const double sse = solveForN(eps, sigma, n).sse;
        if (sse < bestSse) {
            bestSse = sse;
            bestN = n;
        }
    }
    // Golden-section search on the bracket around the best grid point.
    const double h = (maxN - minN) / grid;
    double a = std::max(minN, bestN - h), b = std::min(maxN, bestN + h);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = solveForN(eps, sigma, c).sse, fd = solveForN(eps, sigma, d).sse;
    for (int it = 0; it < 60 && (b - a) > 1e-9; ++it) {
        if (fc < fd) {
            b = d; d = c; fd = fc; c = b - g * (b - a); fc = solveForN(eps, sigma, c).sse;
        } else {
            a = c; c = d; fc = fd; d = a + g * (b - a); fd = solveForN(eps, sigma, d).sse;
        }
    }
    const double n = 0.5 * (a + b);
    const LinearHardening lin = solveForN(eps, sigma, n);
    return {lin.A, lin.B, n, std::sqrt(lin.sse / eps.size())};
}

} // namespace bedflow::material

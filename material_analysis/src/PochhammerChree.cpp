#include "bedflow/material/PochhammerChree.hpp"

#include "bedflow/material/Smoothing.hpp"

#include <cmath>

namespace bedflow::material {
namespace {

// Frequency-equation residual / beta, radius 1: x = k a, r = c/c0; c1, c2 in c0.
double residual(double x, double r, double c1, double c2) {
    const double pb = x * std::sqrt(1.0 - r * r / (c1 * c1)); // |alpha| a
    const double q2 = x * x * (1.0 - r * r / (c2 * c2));     // -beta^2 a^2
    double A, B, scale;                                       // J1(b)/b or I1/., J0 or I0
    if (q2 > 0) {
        const double qb = std::sqrt(q2);
        A = qb > 1e-8 ? std::cyl_bessel_i(1.0, qb) / qb : 0.5;
        B = std::cyl_bessel_i(0.0, qb);
        scale = std::exp(-(pb + qb));
    } else {
        const double qt = std::sqrt(-q2);
        A = qt > 1e-8 ? std::cyl_bessel_j(1.0, qt) / qt : 0.5;
        B = std::cyl_bessel_j(0.0, qt);
        scale = std::exp(-pb);
    }
    const double I0p = std::cyl_bessel_i(0.0, pb), I1p = std::cyl_bessel_i(1.0, pb);
    const double x2 = x * x;
    return scale * (-2.0 * pb * x2 * r * r / (c2 * c2) * I1p * A - (q2 + x2) * (q2 + x2) * I0p * A +
                    4.0 * x2 * pb * I1p * B);
}

} // namespace

PochhammerChree::PochhammerChree(double c0, double nu, double radius) : c0_(c0), nu_(nu), radius_(radius) {
    // Speeds in units of c0 = sqrt(E/rho): c2^2 = 1/(2(1+nu)), c1^2 = (1-nu)/((1+nu)(1-2nu)).
    const double c2 = std::sqrt(1.0 / (2.0 * (1.0 + nu)));
    const double c1 = std::sqrt((1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu)));
    // The first-mode phase velocity falls from c0 towards the Rayleigh speed
    // (> 0.55 c0 for 0 <= nu < 0.5; it dips slightly below it before
    // approaching it): scan [0.5, previous root + 0.02] upwards for the
    // lowest sign change, then bisect.
    double previous = 1.0;
    for (int i = 0; i <= 250; ++i) {
        const double x = 0.01 + 19.99 * i / 250.0; // k a
        const int scan = 40;
        const double top = std::min(1.0 - 1e-12, previous + 0.02);
        double lo = 0.5, flo = residual(x, lo, c1, c2), root = std::nan("");
        for (int j = 1; j <= scan && std::isnan(root); ++j) {
            const double hi = 0.5 + (top - 0.5) * j / scan;
            const double fhi = residual(x, hi, c1, c2);
            if ((flo < 0) != (fhi < 0)) {
                double a = lo, b = hi, fa = flo;
                for (int it = 0; it < 50; ++it) {
                    const double m = 0.5 * (a + b);
                    const double fm = residual(x, m, c1, c2);
                    if ((fa < 0) == (fm < 0)) { a = m; fa = fm; } else { b = m; }
                }
                root = 0.5 * (a + b);
            }
            lo = hi;
            flo = fhi;
        }
        if (std::isnan(root)) root = previous; // not bracketed (does not happen for 0 <= nu < 0.5): keep the last root
        ka_.push_back(x);
        ratio_.push_back(root);
        omegaA_.push_back(x * root);
        previous = root;
    }
}

double PochhammerChree::phaseVelocity(double k) const {
    return c0_ * interpolate(ka_, ratio_, std::abs(k) * radius_);
}

double PochhammerChree::wavenumber(double omega) const {
    const double w = std::abs(omega) * radius_ / c0_; // omega a / c0
    double ka;
    if (w >= omegaA_.back())
        ka = w / ratio_.back();
    else if (w <= omegaA_.front())
        ka = w / ratio_.front(); // below the table: non-dispersive limit
    else
        ka = interpolate(omegaA_, ka_, w);
    return (omega < 0 ? -ka : ka) / radius_;
}

} // namespace bedflow::material

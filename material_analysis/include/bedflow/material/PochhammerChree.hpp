// PochhammerChree: first longitudinal mode of an elastic solid cylinder
// (Pochhammer 1876, Chree 1889), the dispersion the bar-wave correction uses.
//
// Frequency equation (Graff, Wave Motion in Elastic Solids, 8.2), radius a,
// wavenumber k, phase velocity c, dilatational and shear speeds c1, c2,
// alpha^2 = (w/c1)^2 - k^2, beta^2 = (w/c2)^2 - k^2:
//
//   (2 alpha/a)(beta^2 + k^2) J1(alpha a) J1(beta a)
//     - (beta^2 - k^2)^2 J0(alpha a) J1(beta a) - 4 k^2 alpha beta J1(alpha a) J0(beta a) = 0
//
// For the first mode c < c0 < c1, so alpha is imaginary (modified Bessel
// functions); beta is real above c2 and imaginary below. The equation is
// divided by beta (removing the trivial root at c = c2) and solved for the
// lowest root in c with everything in real arithmetic.
//
// c -> c0 = sqrt(E/rho) as k a -> 0 and -> the Rayleigh speed as k a -> inf.
// The phase velocity is tabulated in k a once and interpolated.
#pragma once

#include <vector>

namespace bedflow::material {

class PochhammerChree {
public:
    //- c0 = bar wave speed [m/s], nu = Poisson's ratio, radius [m].
    PochhammerChree(double barWaveSpeed, double poissonRatio, double radius);

    //- First-mode phase velocity [m/s] at wavenumber k [1/m].
    double phaseVelocity(double wavenumber) const;
    //- Wavenumber [1/m] of the first mode at angular frequency omega [rad/s]
    //- (omega may be negative: k is odd in omega).
    double wavenumber(double omega) const;

private:
    double c0_, nu_, radius_;
    std::vector<double> ka_, ratio_; //- table of k a and c/c0
    std::vector<double> omegaA_;      //- omega a / c0 = k a c/c0 (increasing)
};

} // namespace bedflow::material

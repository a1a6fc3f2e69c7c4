// JohnsonCookFracture: the Johnson-Cook (1985) fracture strain
//   eps_f = [D1 + D2 exp(D3 eta)] [1 + D4 ln(epsdot/epsdot0)] [1 + D5 T*]
// (eta = stress triaxiality, T* homologous, clamped at 0 below T0) fitted to
// failure strains, with what the data can and cannot identify said.
//
// D1, D2, D3 need at least three triaxialities: uniaxial tension alone
// (eta = 1/3) fixes only the bracket D1 + D2 exp(D3/3), and two
// triaxialities only its two values. Then the bracket is fitted once per
// triaxiality ("levels") and D1-D3 are reported unidentifiable. D4 needs two
// strain rates, D5 two temperatures of which one above T0; without them
// they are held at 0. A fitted parameter whose relative standard error (from
// s^2 (J^T J)^-1, relative residuals) exceeds maxRelativeStandardError is
// reported unidentifiable too.
#pragma once

#include "bedflow/material/JohnsonCookLaw.hpp"

#include <array>
#include <string>
#include <vector>

namespace bedflow::material {

struct FailurePoint {
    double triaxiality = 1.0 / 3.0;
    double strainRate = 1.0;   //- [1/s]
    double temperature = 293;  //- [K]
    double failureStrain = 0;  //- equivalent plastic strain at failure [-]
};

struct FractureEstimate {
    double value = 0.0;
    double standardError = 0.0;
    bool identifiable = false;
    std::string note; //- why not identifiable, or how it was found
};

struct FractureLevel {
    double triaxiality = 0.0;
    FractureEstimate bracket; //- D1 + D2 exp(D3 eta) at this triaxiality
};

struct JohnsonCookFractureFit {
    std::array<FractureEstimate, 5> D;   //- D1..D5
    std::vector<FractureLevel> levels;   //- when D1-D3 cannot be found
    std::size_t triaxialities = 0, rates = 0, temperatures = 0;
    double residualStandardDeviation = 0.0; //- relative
    bool converged = false;
};

JohnsonCookFractureFit fitJohnsonCookFracture(const std::vector<FailurePoint>& points,
                                              const JohnsonCookReference& reference,
                                              double maxRelativeStandardError = 0.25);

} // namespace bedflow::material

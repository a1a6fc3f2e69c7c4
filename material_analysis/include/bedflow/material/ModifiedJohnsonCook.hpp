// ModifiedJohnsonCook (after Devotta et al.): A, B and n depend on the
// strain rate and temperature,
//
//   sigma = (A_i + B_i eps_p^n_i) (1 + C ln epsdot*) (1 - theta(T*, m))
//   X_i   = X0 + X1 ln epsdot* + X2 T* + X3 ln epsdot* T*,   X = A, B, n
//
// with epsdot* = epsdot/epsdot0 and T*, theta as in JohnsonCookLaw.
// Units: A_k, B_k [MPa]; n_k, C, m [-].
//
// Fit: C and m come from the original Johnson-Cook fit (held, m possibly
// unidentifiable); per curve (A_i, B_i, n_i) of sigma / ((1+C L)(1-theta));
// the 4 coefficients of each regressed on (1, L, T*, L T*); then a global
// least-squares refinement of the 12 coefficients (Ceres, autodiff).
// Needs at least two rates and two temperatures (else the regression is
// rank-deficient and an InputError says so).
#pragma once

#include "bedflow/material/JohnsonCookFit.hpp"

#include <array>

namespace bedflow::material {

struct ModifiedJohnsonCookParameters {
    std::array<double, 4> A{}; //- [MPa]
    std::array<double, 4> B{}; //- [MPa]
    std::array<double, 4> n{}; //- [-]
    double C = 0.0;
    double m = 1.0;
    bool mIdentifiable = true;

    double flowStress(double plasticStrain, double logRate, double homologous,
                      BelowReference rule) const;
};

struct ModifiedJohnsonCookFitResult {
    ModifiedJohnsonCookParameters parameters;
    ModifiedJohnsonCookParameters regression; //- before the global refinement
    std::vector<HardeningFit> perCurve;        //- (A_i, B_i, n_i) of each curve
    std::vector<CurveFitError> curves;
    JohnsonCookFitSummary summary;
};

ModifiedJohnsonCookFitResult fitModifiedJohnsonCook(const std::vector<FlowCurve>& curves,
                                                    const JohnsonCookReference& reference,
                                                    const JohnsonCookFitResult& original,
                                                    const JohnsonCookFitOptions& options = {});

} // namespace bedflow::material

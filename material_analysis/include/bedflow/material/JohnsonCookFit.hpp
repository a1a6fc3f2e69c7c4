// JohnsonCookFit: staged estimate, then bounded global least squares (Ceres),
// then an identifiability check from the covariance.
//
// Shape after ceres::TinySolver: Options in, Summary out with a Status that
// says why the solver stopped. The residual of point k of curve i is relative,
//   r = (sigma_JC(eps_k, epsdot_i, T_i) - sigma_k) / sigma_k,
// which matches multiplicative (percent) measurement noise.
//
// Identifiability: the covariance of the relative parameters (p_j / |p_j|) is
// s^2 (J^T J)^+ with J scaled by |p_j|. A parameter whose relative standard
// error exceeds Options::maxRelativeStandardError, or that lies in the
// numerical null space of J^T J, is reported as unidentifiable; C and m are
// then held at Options::heldC / heldM and the fit is repeated without them.
// A held parameter is never reported as fitted.
#pragma once

#include "bedflow/material/FlowCurve.hpp"
#include "bedflow/material/JohnsonCookLaw.hpp"

#include <array>
#include <functional>
#include <optional>
#include <limits>
#include <string>
#include <vector>

namespace bedflow::material {

struct JohnsonCookFitOptions {
    double minPlasticStrain = 0.002;                                 //- fit window [-]
    double maxPlasticStrain = std::numeric_limits<double>::infinity(); //- fit window [-]
    int maxIterations = 200;
    double functionTolerance = 1e-12;
    double parameterTolerance = 1e-12;
    double gradientTolerance = 1e-14;
    //- Above this relative standard error a parameter is unidentifiable.
    double maxRelativeStandardError = 0.25;
    double confidenceZ = 1.96; //- two-sided 95 % normal quantile
    double heldC = 0.0;        //- value used when C cannot be determined
    double heldM = 1.0;        //- value used when m cannot be determined
    //- C and m held from the start (at heldC / heldM), and whether the fit
    //- may hold more from its covariance (off for bootstrap resamples, which
    //- keep the full fit's choice).
    bool holdC = false, holdM = false;
    bool judgeIdentifiability = true;
    //- Bounds for A [MPa], B [MPa], n, C, m.
    std::array<double, 5> lower{1e-3, 0.0, 0.01, -0.2, 0.05};
    std::array<double, 5> upper{1e5, 1e6, 2.0, 1.0, 10.0};
};

enum class FitStatus {
    Converged,        //- a Ceres convergence tolerance was met
    MaxIterations,    //- stopped at Options::maxIterations
    Failed            //- the solver failed (see Summary::message)
};
std::string toString(FitStatus s);

struct ParameterEstimate {
    double value = 0.0;
    double standardError = 0.0; //- asymptotic, from the covariance (inf if singular)
    double lower95 = 0.0;       //- value - z * standardError
    double upper95 = 0.0;
    bool identifiable = true;
    bool held = false;          //- not fitted: held at Options::heldC / heldM
};

struct CurveFitError {
    std::string name;
    double strainRate = 0.0;   //- [1/s]
    double temperature = 0.0;  //- [K]
    std::size_t points = 0;    //- points in the fit window
    double relativeError = 0.0; //- mean |sigma_model - sigma| / sigma
};

struct JohnsonCookFitSummary {
    FitStatus status = FitStatus::Failed;
    std::string message;
    int iterations = 0;
    double initialCost = 0.0; //- 0.5 sum r^2 at the staged estimate
    double finalCost = 0.0;
    double residualStandardDeviation = 0.0; //- of the relative residuals
    std::size_t points = 0;
};

struct JohnsonCookFitResult {
    JohnsonCookParameters parameters; //- held parameters carry their held value
    JohnsonCookParameters staged;     //- the staged (pre-refinement) estimate
    std::array<ParameterEstimate, 5> estimates;
    std::vector<std::string> unidentifiable; //- names, e.g. {"m"}
    std::vector<CurveFitError> curves;
    JohnsonCookFitSummary summary;
};

//- Throws InputError on unusable data (fewer than 2 points in a window, T >= Tm, ...).
JohnsonCookFitResult fitJohnsonCook(const std::vector<FlowCurve>& curves,
                                    const JohnsonCookReference& reference,
                                    const JohnsonCookFitOptions& options = {});

//- Intervals that hold when specimens scatter: a cluster bootstrap. The
//- curves are grouped into test conditions (same temperature within 0.5 K,
//- strain rates within a factor 1.25); each resample draws, within every
//- condition, as many curves as it has, with replacement, and refits with
//- the full fit's held set. Percentile intervals about the full fit,
//- widened by sqrt(k/(k-1)) (k the mean number of curves per resampled
//- condition; the bootstrap's variance of a mean of k is (k-1)/k of the
//- truth). A free parameter is identifiable when its bootstrap relative
//- standard error is at most maxRelativeStandardError. Not possible when no
//- condition has two curves: then specimen scatter cannot be estimated.
struct BootstrapOptions {
    int resamples = 200;
    unsigned seed = 1;
};

struct BootstrapInterval {
    double lower95 = 0.0, upper95 = 0.0, standardError = 0.0;
    bool identifiable = true;
    bool held = false;
};


//- The same resampling for any fit: `refit` returns the parameters fitted to
//- a resample (nullopt: the fit failed), `best` those of the full data.
struct ClusterBootstrap {
    bool possible = false;
    std::string reason;
    int resamples = 0, failedResamples = 0;
    std::size_t conditions = 0, replicatedConditions = 0;
    double widening = 1.0;
    std::vector<BootstrapInterval> intervals; //- one per parameter of `best`
};
ClusterBootstrap clusterBootstrap(const std::vector<FlowCurve>& curves, const std::vector<double>& best,
                                  const std::function<std::optional<std::vector<double>>(const std::vector<FlowCurve>&)>& refit,
                                  const BootstrapOptions& bootstrap, double maxRelativeStandardError);

//- Options that refit a resample as the full fit was made: its held C and
//- m, and no new identifiability decisions.
JohnsonCookFitOptions resampleOptions(const JohnsonCookFitOptions& options, const JohnsonCookFitResult& full);

//- Intervals of A, B, n, C, m (held ones: held, not identifiable).
using JohnsonCookBootstrap = ClusterBootstrap;
JohnsonCookBootstrap bootstrapJohnsonCook(const std::vector<FlowCurve>& curves,
                                          const JohnsonCookReference& reference,
                                          const JohnsonCookFitOptions& options,
                                          const JohnsonCookFitResult& full,
                                          const BootstrapOptions& bootstrap = {});

//- Mean relative error of a law on a curve (window applied by the caller).
double meanRelativeError(const FlowCurve& curve, const double* parameters,
                         const JohnsonCookReference& reference);

} // namespace bedflow::material

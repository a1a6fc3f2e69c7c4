#include "bedflow/material/JohnsonCookFit.hpp"

#include "bedflow/material/InputError.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace bedflow::material {

std::string toString(FitStatus s) {
    switch (s) {
    case FitStatus::Converged: return "converged";
    case FitStatus::MaxIterations: return "max_iterations";
    case FitStatus::Failed: return "failed";
    }
    return "failed";
}

namespace {

constexpr int kParameters = 5;
constexpr int kC = 3;
constexpr int kM = 4;

struct PreparedCurve {
    FlowCurve curve;
    double logRate;     //- ln(epsdot/epsdot0)
    double homologous;  //- T* at the test temperature
    std::vector<double> homologousAlong; //- T* per point (adiabatic), else empty
    double homologousAt(std::size_t k) const { return homologousAlong.empty() ? homologous : homologousAlong[k]; }
};

PreparedCurve prepared(const FlowCurve& c, const JohnsonCookReference& reference, const JohnsonCookFitOptions& options) {
    PreparedCurve pc{window(c, options.minPlasticStrain, options.maxPlasticStrain), reference.logRate(c.strainRate),
                     reference.homologous(c.temperature), {}};
    for (double T : pc.curve.temperatureAlong) pc.homologousAlong.push_back(reference.homologous(T));
    return pc;
}

// Relative residuals of one curve with analytic derivatives.
class CurveResidual final : public ceres::CostFunction {
public:
    CurveResidual(const PreparedCurve& c, BelowReference rule) : c_(c), rule_(rule) {
        set_num_residuals(static_cast<int>(c.curve.plasticStrain.size()));
        for (int j = 0; j < kParameters; ++j) mutable_parameter_block_sizes()->push_back(1);
    }
    bool Evaluate(double const* const* p, double* r, double** J) const override {
        const double params[kParameters] = {p[0][0], p[1][0], p[2][0], p[3][0], p[4][0]};
        double g[kParameters];
        const auto& eps = c_.curve.plasticStrain;
        const auto& sig = c_.curve.trueStress;
        for (std::size_t k = 0; k < eps.size(); ++k) {
            const double s = JohnsonCookLaw::evaluate(params, eps[k], c_.logRate, c_.homologousAt(k),
                                                      rule_, J ? g : nullptr);
            r[k] = (s - sig[k]) / sig[k];
            if (J)
                for (int j = 0; j < kParameters; ++j)
                    if (J[j]) J[j][k] = g[j] / sig[k];
        }
        return true;
    }

private:
    const PreparedCurve& c_;
    BelowReference rule_;
};

JohnsonCookParameters stagedEstimate(const std::vector<PreparedCurve>& curves,
                                     const JohnsonCookFitOptions& options) {
    // Reference curve: nearest to (ln rate = 0, T* = 0).
    double maxL = 1e-12, maxT = 1e-12;
    for (const auto& c : curves) {
        maxL = std::max(maxL, std::abs(c.logRate));
        maxT = std::max(maxT, std::abs(c.homologous));
    }
    std::size_t ref = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const double score = std::abs(curves[i].logRate) / maxL + std::abs(curves[i].homologous) / maxT;
        if (score < best) {
            best = score;
            ref = i;
        }
    }
    const HardeningFit h = fitHardening(curves[ref].curve.plasticStrain, curves[ref].curve.trueStress,
                                        options.lower[2], options.upper[2]);
    // Scale of each curve relative to the reference curve's hardening law.
    std::vector<double> scale(curves.size());
    for (std::size_t i = 0; i < curves.size(); ++i) {
        double num = 0, den = 0;
        const auto& c = curves[i].curve;
        for (std::size_t k = 0; k < c.plasticStrain.size(); ++k) {
            const double f = h.A + h.B * std::pow(c.plasticStrain[k], h.n);
            num += c.trueStress[k] * f;
            den += f * f;
        }
        scale[i] = num / den;
    }
    // C from the curves at the reference curve's temperature: scale = alpha (1 + C L).
    double sL = 0, sLL = 0, sS = 0, sSL = 0, count = 0;
    for (std::size_t i = 0; i < curves.size(); ++i)
        if (std::abs(curves[i].homologous - curves[ref].homologous) < 1e-9) {
            sL += curves[i].logRate;
            sLL += curves[i].logRate * curves[i].logRate;
            sS += scale[i];
            sSL += scale[i] * curves[i].logRate;
            count += 1;
        }
    double alpha = 1.0, C = options.heldC;
    const double det = count * sLL - sL * sL;
    if (count >= 2 && det > 1e-12) {
        const double beta = (count * sSL - sL * sS) / det;
        alpha = (sS - beta * sL) / count;
        C = beta / alpha;
    } else {
        alpha = scale[ref] / (1.0 + C * curves[ref].logRate);
    }
    // m from the curves above the reference temperature: theta = T*^m.
    double sXY = 0, sXX = 0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        if (curves[i].homologous <= 0.02) continue;
        const double theta = 1.0 - scale[i] / (alpha * (1.0 + C * curves[i].logRate));
        if (theta <= 1e-6 || theta >= 1.0) continue;
        const double x = std::log(curves[i].homologous);
        sXY += x * std::log(theta);
        sXX += x * x;
    }
    const double m = sXX > 0 ? sXY / sXX : options.heldM;
    JohnsonCookParameters p{alpha * h.A, alpha * h.B, h.n, C, m};
    double* v[] = {&p.A, &p.B, &p.n, &p.C, &p.m};
    for (int j = 0; j < kParameters; ++j)
        *v[j] = std::clamp(*v[j], options.lower[j], options.upper[j]);
    return p;
}

struct Covariance {
    std::array<double, kParameters> relativeStandardError{};
};

// Relative covariance s^2 (Js^T Js)^+ of the free parameters.
Covariance covariance(const std::vector<PreparedCurve>& curves, const double* p,
                      const std::array<bool, kParameters>& freeParameter, BelowReference rule,
                      double residualVariance) {
    std::vector<int> idx;
    for (int j = 0; j < kParameters; ++j)
        if (freeParameter[j]) idx.push_back(j);
    const int q = static_cast<int>(idx.size());
    Eigen::MatrixXd JtJ = Eigen::MatrixXd::Zero(q, q);
    double g[kParameters];
    for (const auto& c : curves)
        for (std::size_t k = 0; k < c.curve.plasticStrain.size(); ++k) {
            JohnsonCookLaw::evaluate(p, c.curve.plasticStrain[k], c.logRate, c.homologousAt(k), rule, g);
            Eigen::VectorXd row(q);
            for (int a = 0; a < q; ++a) {
                const double s = std::abs(p[idx[a]]) > 1e-12 ? std::abs(p[idx[a]]) : 1.0;
                row[a] = g[idx[a]] * s / c.curve.trueStress[k];
            }
            JtJ.noalias() += row * row.transpose();
        }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(JtJ);
    const Eigen::VectorXd lambda = eig.eigenvalues();
    const Eigen::MatrixXd V = eig.eigenvectors();
    const double cutoff = std::max(lambda.maxCoeff(), 1e-300) * 1e-13;
    Covariance out;
    out.relativeStandardError.fill(std::numeric_limits<double>::infinity());
    for (int a = 0; a < q; ++a) {
        double var = 0;
        bool singular = false;
        for (int k = 0; k < q; ++k) {
            if (lambda[k] <= cutoff) {
                if (std::abs(V(a, k)) > 1e-6) singular = true;
                continue;
            }
            var += V(a, k) * V(a, k) / lambda[k];
        }
        out.relativeStandardError[idx[a]] =
            singular ? std::numeric_limits<double>::infinity() : std::sqrt(residualVariance * var);
    }
    return out;
}

} // namespace

double meanRelativeError(const FlowCurve& c, const double* p, const JohnsonCookReference& ref) {
    const double L = ref.logRate(c.strainRate);
    double sum = 0;
    for (std::size_t k = 0; k < c.plasticStrain.size(); ++k) {
        const double s = JohnsonCookLaw::evaluate(p, c.plasticStrain[k], L, ref.homologous(c.temperatureAt(k)),
                                                  ref.belowReference, nullptr);
        sum += std::abs(s - c.trueStress[k]) / c.trueStress[k];
    }
    return c.plasticStrain.empty() ? 0.0 : sum / c.plasticStrain.size();
}

JohnsonCookFitResult fitJohnsonCook(const std::vector<FlowCurve>& input,
                                    const JohnsonCookReference& reference,
                                    const JohnsonCookFitOptions& options) {
    reference.validate("jc-fit");
    if (input.empty())
        throw InputError("jc-fit: no curves given; allowed: at least one curve (two rates for C, "
                         "temperatures above the reference for m)");
    std::vector<PreparedCurve> curves;
    curves.reserve(input.size());
    std::size_t points = 0;
    for (const auto& c : input) {
        PreparedCurve pc = prepared(c, reference, options);
        if (pc.curve.plasticStrain.size() < 4)
            throw InputError(c.name + ": " + std::to_string(pc.curve.plasticStrain.size()) +
                             " points with plastic strain in [" +
                             std::to_string(options.minPlasticStrain) + ", " +
                             std::to_string(options.maxPlasticStrain) +
                             "] is not allowed; allowed: at least 4 (widen the strain window?)");
        points += pc.curve.plasticStrain.size();
        curves.push_back(std::move(pc));
    }

    JohnsonCookFitResult result;
    result.staged = stagedEstimate(curves, options);
    std::array<double, kParameters> p = result.staged.asArray();
    std::array<bool, kParameters> freeParameter{true, true, true, !options.holdC, !options.holdM};
    for (int j : {kC, kM})
        if (!freeParameter[j]) {
            p[j] = j == kC ? options.heldC : options.heldM;
            result.unidentifiable.push_back(JohnsonCookParameters::names[j]);
            result.estimates[j].held = true;
        }
    const BelowReference rule = reference.belowReference;

    ceres::Solver::Summary ceresSummary;
    Covariance cov;
    double residualVariance = 0;
    for (int pass = 0; pass < 3; ++pass) {
        ceres::Problem::Options problemOptions;
        ceres::Problem problem(problemOptions);
        for (int j = 0; j < kParameters; ++j) problem.AddParameterBlock(&p[j], 1);
        for (const auto& c : curves)
            problem.AddResidualBlock(new CurveResidual(c, rule), nullptr, &p[0], &p[1], &p[2], &p[3], &p[4]);
        for (int j = 0; j < kParameters; ++j) {
            if (!freeParameter[j]) {
                problem.SetParameterBlockConstant(&p[j]);
                continue;
            }
            problem.SetParameterLowerBound(&p[j], 0, options.lower[j]);
            problem.SetParameterUpperBound(&p[j], 0, options.upper[j]);
        }
        ceres::Solver::Options solverOptions;
        solverOptions.linear_solver_type = ceres::DENSE_QR;
        solverOptions.max_num_iterations = options.maxIterations;
        solverOptions.function_tolerance = options.functionTolerance;
        solverOptions.parameter_tolerance = options.parameterTolerance;
        solverOptions.gradient_tolerance = options.gradientTolerance;
        solverOptions.logging_type = ceres::SILENT;
        solverOptions.minimizer_progress_to_stdout = false;
        solverOptions.num_threads = 1;
        ceres::Solve(solverOptions, &problem, &ceresSummary);

        int freeCount = 0;
        for (bool f : freeParameter) freeCount += f;
        const double dof = std::max<double>(1.0, static_cast<double>(points) - freeCount);
        residualVariance = 2.0 * ceresSummary.final_cost / dof;
        cov = covariance(curves, p.data(), freeParameter, rule, residualVariance);

        // Hold the worst of C and m if the data cannot determine it, then refit.
        if (!options.judgeIdentifiability) break;
        int hold = -1;
        for (int j : {kC, kM})
            if (freeParameter[j] && cov.relativeStandardError[j] > options.maxRelativeStandardError &&
                (hold < 0 || cov.relativeStandardError[j] > cov.relativeStandardError[hold]))
                hold = j;
        if (hold < 0) break;
        freeParameter[hold] = false;
        p[hold] = hold == kC ? options.heldC : options.heldM;
        result.unidentifiable.push_back(JohnsonCookParameters::names[hold]);
        result.estimates[hold].held = true;
    }

    result.parameters = JohnsonCookParameters::fromArray(p.data());
    for (int j = 0; j < kParameters; ++j) {
        auto& e = result.estimates[j];
        e.value = p[j];
        if (!freeParameter[j]) {
            e.identifiable = false;
            e.standardError = std::numeric_limits<double>::infinity();
        } else {
            const double scale = std::abs(p[j]) > 1e-12 ? std::abs(p[j]) : 1.0;
            e.standardError = cov.relativeStandardError[j] * scale;
            e.identifiable = cov.relativeStandardError[j] <= options.maxRelativeStandardError;
            if (!e.identifiable && options.judgeIdentifiability)
                result.unidentifiable.push_back(JohnsonCookParameters::names[j]);
        }
        e.lower95 = e.value - options.confidenceZ * e.standardError;
        e.upper95 = e.value + options.confidenceZ * e.standardError;
    }
    for (const auto& c : curves)
        result.curves.push_back({c.curve.name, c.curve.strainRate, c.curve.temperature,
                                 c.curve.plasticStrain.size(),
                                 meanRelativeError(c.curve, p.data(), reference)});

    auto& s = result.summary;
    s.iterations = static_cast<int>(ceresSummary.iterations.size());
    s.initialCost = ceresSummary.initial_cost;
    s.finalCost = ceresSummary.final_cost;
    s.residualStandardDeviation = std::sqrt(residualVariance);
    s.points = points;
    s.message = ceresSummary.message;
    if (ceresSummary.termination_type == ceres::CONVERGENCE)
        s.status = FitStatus::Converged;
    else if (ceresSummary.termination_type == ceres::NO_CONVERGENCE)
        s.status = FitStatus::MaxIterations;
    else
        s.status = FitStatus::Failed;
    return result;
}

ClusterBootstrap clusterBootstrap(const std::vector<FlowCurve>& curves, const std::vector<double>& best,
                                  const std::function<std::optional<std::vector<double>>(const std::vector<FlowCurve>&)>& refit,
                                  const BootstrapOptions& bootstrap, double maxRse) {
    ClusterBootstrap out;
    out.intervals.resize(best.size());
    std::vector<double> temperatures, rates;
    for (const auto& c : curves) {
        temperatures.push_back(c.temperature);
        rates.push_back(c.strainRate);
    }
    const auto groups = testConditions(temperatures, rates);
    out.conditions = groups.size();
    double sizes = 0;
    for (const auto& g : groups)
        if (g.size() > 1) {
            ++out.replicatedConditions;
            sizes += g.size();
        }
    if (out.replicatedConditions == 0) {
        out.reason = "one curve per test condition: specimen-to-specimen scatter cannot be estimated";
        return out;
    }
    out.possible = true;
    const double k = sizes / out.replicatedConditions;
    out.widening = std::sqrt(k / (k - 1));
    std::mt19937 random(bootstrap.seed);
    std::vector<std::vector<double>> draws(best.size());
    for (int b = 0; b < bootstrap.resamples; ++b) {
        std::vector<FlowCurve> sample;
        sample.reserve(curves.size());
        for (const auto& g : groups) {
            std::uniform_int_distribution<std::size_t> pick(0, g.size() - 1);
            for (std::size_t n = 0; n < g.size(); ++n) sample.push_back(curves[g[pick(random)]]);
        }
        std::optional<std::vector<double>> p;
        try {
            p = refit(sample);
        } catch (const InputError&) {
            p.reset(); // a resample the fit refuses (e.g. too few directions) counts as failed
        }
        if (!p) {
            ++out.failedResamples;
            continue;
        }
        for (std::size_t j = 0; j < best.size(); ++j) draws[j].push_back((*p)[j]);
    }
    out.resamples = bootstrap.resamples - out.failedResamples;
    for (std::size_t j = 0; j < best.size(); ++j) {
        auto& iv = out.intervals[j];
        std::vector<double> d = draws[j];
        if (d.size() < 2) {
            iv.identifiable = false;
            iv.standardError = std::numeric_limits<double>::infinity();
            iv.lower95 = iv.upper95 = best[j];
            continue;
        }
        std::sort(d.begin(), d.end());
        auto quantile = [&d](double q) {
            const double x = q * (d.size() - 1);
            const std::size_t i = static_cast<std::size_t>(x);
            return i + 1 < d.size() ? d[i] + (x - i) * (d[i + 1] - d[i]) : d.back();
        };
        double mean = 0, ss = 0;
        for (double v : d) mean += v / d.size();
        for (double v : d) ss += (v - mean) * (v - mean);
        iv.standardError = out.widening * std::sqrt(ss / (d.size() - 1));
        iv.lower95 = best[j] + out.widening * (quantile(0.025) - best[j]);
        iv.upper95 = best[j] + out.widening * (quantile(0.975) - best[j]);
        const double scale = std::abs(best[j]) > 1e-12 ? std::abs(best[j]) : 1.0;
        iv.identifiable = iv.standardError / scale <= maxRse;
    }
    return out;
}

JohnsonCookFitOptions resampleOptions(const JohnsonCookFitOptions& options, const JohnsonCookFitResult& full) {
    JohnsonCookFitOptions o = options;
    o.holdC = full.estimates[kC].held;
    o.holdM = full.estimates[kM].held;
    o.judgeIdentifiability = false;
    return o;
}

JohnsonCookBootstrap bootstrapJohnsonCook(const std::vector<FlowCurve>& curves,
                                          const JohnsonCookReference& reference,
                                          const JohnsonCookFitOptions& options,
                                          const JohnsonCookFitResult& full,
                                          const BootstrapOptions& bootstrap) {
    const JohnsonCookFitOptions o = resampleOptions(options, full);
    const auto bestArray = full.parameters.asArray();
    const std::vector<double> best(bestArray.begin(), bestArray.end());
    JohnsonCookBootstrap out = clusterBootstrap(
        curves, best,
        [&](const std::vector<FlowCurve>& sample) -> std::optional<std::vector<double>> {
            const JohnsonCookFitResult r = fitJohnsonCook(sample, reference, o);
            if (r.summary.status == FitStatus::Failed) return std::nullopt;
            const auto p = r.parameters.asArray();
            return std::vector<double>(p.begin(), p.end());
        },
        bootstrap, options.maxRelativeStandardError);
    for (int j = 0; j < kParameters; ++j)
        if (full.estimates[j].held) {
            auto& iv = out.intervals[j];
            iv = BootstrapInterval{};
            iv.held = true;
            iv.identifiable = false;
            iv.standardError = std::numeric_limits<double>::infinity();
            iv.lower95 = iv.upper95 = best[j];
        }
    return out;
}

} // namespace bedflow::material

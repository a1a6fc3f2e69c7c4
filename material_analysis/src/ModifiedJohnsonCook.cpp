#include "bedflow/material/ModifiedJohnsonCook.hpp"

#include "bedflow/material/InputError.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <cmath>

namespace bedflow::material {
namespace {

template <typename T>
T coefficient(const T* c, double L, double Ts) {
    return c[0] + c[1] * L + c[2] * Ts + c[3] * L * Ts;
}

struct Condition {
    FlowCurve curve;
    double logRate;
    double homologous;
    double factor; //- (1 + C L)(1 - theta)
};

struct ModifiedResidual {
    const Condition* c;
    template <typename T>
    bool operator()(const T* a, const T* b, const T* n, T* r) const {
        const T A = coefficient(a, c->logRate, c->homologous);
        const T B = coefficient(b, c->logRate, c->homologous);
        const T N = coefficient(n, c->logRate, c->homologous);
        for (std::size_t k = 0; k < c->curve.plasticStrain.size(); ++k) {
            const double eps = c->curve.plasticStrain[k];
            const T s = (A + B * exp(N * std::log(eps))) * c->factor;
            r[k] = (s - c->curve.trueStress[k]) / c->curve.trueStress[k];
        }
        return true;
    }
};

} // namespace

double ModifiedJohnsonCookParameters::flowStress(double eps, double L, double Ts,
                                                 BelowReference rule) const {
    const double a = coefficient(A.data(), L, Ts), b = coefficient(B.data(), L, Ts),
                 nn = coefficient(n.data(), L, Ts);
    const double epsN = eps > 0 ? std::pow(eps, nn) : 0.0;
    return (a + b * epsN) * (1.0 + C * L) * (1.0 - thermalSoftening(Ts, m, rule).theta);
}

ModifiedJohnsonCookFitResult fitModifiedJohnsonCook(const std::vector<FlowCurve>& input,
                                                    const JohnsonCookReference& reference,
                                                    const JohnsonCookFitResult& original,
                                                    const JohnsonCookFitOptions& options) {
    ModifiedJohnsonCookFitResult out;
    auto& p = out.parameters;
    p.C = original.parameters.C;
    p.m = original.parameters.m;
    p.mIdentifiable = !original.estimates[4].held && original.estimates[4].identifiable;

    std::vector<Condition> conditions;
    for (const auto& c : input) {
        Condition k{window(c, options.minPlasticStrain, options.maxPlasticStrain),
                    reference.logRate(c.strainRate), reference.homologous(c.temperature), 1.0};
        k.factor = (1.0 + p.C * k.logRate) *
                   (1.0 - thermalSoftening(k.homologous, p.m, reference.belowReference).theta);
        conditions.push_back(std::move(k));
    }
    const int rows = static_cast<int>(conditions.size());
    Eigen::MatrixXd X(rows, 4);
    Eigen::MatrixXd Y(rows, 3);
    for (int i = 0; i < rows; ++i) {
        const auto& c = conditions[i];
        std::vector<double> reduced(c.curve.trueStress.size());
        for (std::size_t k = 0; k < reduced.size(); ++k) reduced[k] = c.curve.trueStress[k] / c.factor;
        const HardeningFit h = fitHardening(c.curve.plasticStrain, reduced, options.lower[2], options.upper[2]);
        out.perCurve.push_back(h);
        X.row(i) << 1.0, c.logRate, c.homologous, c.logRate * c.homologous;
        Y.row(i) << h.A, h.B, h.n;
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    qr.setThreshold(1e-10);
    if (qr.rank() < 4)
        throw InputError("jc-fit --model modified: the test conditions span only " +
                         std::to_string(qr.rank()) +
                         " of the 4 directions (1, ln rate*, T*, ln rate* T*); allowed: curves at "
                         "two or more strain rates and two or more temperatures");
    const Eigen::MatrixXd coef = qr.solve(Y);
    for (int k = 0; k < 4; ++k) {
        p.A[k] = coef(k, 0);
        p.B[k] = coef(k, 1);
        p.n[k] = coef(k, 2);
    }
    out.regression = p;

    ceres::Problem problem;
    std::size_t points = 0;
    for (const auto& c : conditions) {
        points += c.curve.plasticStrain.size();
        auto* cost = new ceres::AutoDiffCostFunction<ModifiedResidual, ceres::DYNAMIC, 4, 4, 4>(
            new ModifiedResidual{&c}, static_cast<int>(c.curve.plasticStrain.size()));
        problem.AddResidualBlock(cost, nullptr, p.A.data(), p.B.data(), p.n.data());
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = options.maxIterations;
    so.function_tolerance = options.functionTolerance;
    so.parameter_tolerance = options.parameterTolerance;
    so.gradient_tolerance = options.gradientTolerance;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);

    for (const auto& c : conditions) {
        double sum = 0;
        for (std::size_t k = 0; k < c.curve.plasticStrain.size(); ++k) {
            const double s = p.flowStress(c.curve.plasticStrain[k], c.logRate, c.homologous,
                                          reference.belowReference);
            sum += std::abs(s - c.curve.trueStress[k]) / c.curve.trueStress[k];
        }
        out.curves.push_back({c.curve.name, c.curve.strainRate, c.curve.temperature,
                              c.curve.plasticStrain.size(), sum / c.curve.plasticStrain.size()});
    }
    auto& s = out.summary;
    s.iterations = static_cast<int>(summary.iterations.size());
    s.initialCost = summary.initial_cost;
    s.finalCost = summary.final_cost;
    s.points = points;
    s.residualStandardDeviation = std::sqrt(2.0 * summary.final_cost / std::max<double>(1.0, points - 12.0));
    s.message = summary.message;
    s.status = summary.termination_type == ceres::CONVERGENCE      ? FitStatus::Converged
               : summary.termination_type == ceres::NO_CONVERGENCE ? FitStatus::MaxIterations
                                                                   : FitStatus::Failed;
    return out;
}

} // namespace bedflow::material

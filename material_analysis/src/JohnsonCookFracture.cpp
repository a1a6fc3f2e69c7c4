#include "bedflow/material/JohnsonCookFracture.hpp"

#include "bedflow/material/InputError.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>

namespace bedflow::material {
namespace {

// Distinct values (relative tolerance), sorted.
std::vector<double> distinct(std::vector<double> v, double tolerance) {
    std::sort(v.begin(), v.end());
    std::vector<double> out;
    for (double x : v)
        if (out.empty() || std::abs(x - out.back()) > tolerance * std::max(1.0, std::abs(x))) out.push_back(x);
    return out;
}

// Levenberg-Marquardt on relative residuals, numeric Jacobian.
bool levenbergMarquardt(Eigen::VectorXd& p, const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& residuals,
                        Eigen::MatrixXd& J) {
    double lambda = 1e-3;
    auto jacobian = [&](const Eigen::VectorXd& x) {
        const Eigen::VectorXd r0 = residuals(x);
        Eigen::MatrixXd out(r0.size(), x.size());
        for (int j = 0; j < x.size(); ++j) {
            Eigen::VectorXd y = x;
            const double h = 1e-7 * std::max(1.0, std::abs(x[j]));
            y[j] += h;
            out.col(j) = (residuals(y) - r0) / h;
        }
        return out;
    };
    Eigen::VectorXd r = residuals(p);
    double cost = r.squaredNorm();
    for (int it = 0; it < 500; ++it) {
        J = jacobian(p);
        const Eigen::MatrixXd A = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * r;
        Eigen::MatrixXd D = A;
        D.diagonal() += lambda * A.diagonal().cwiseMax(1e-12);
        const Eigen::VectorXd step = D.ldlt().solve(-g);
        const Eigen::VectorXd trial = p + step;
        const Eigen::VectorXd rt = residuals(trial);
        const double ct = rt.squaredNorm();
        if (std::isfinite(ct) && ct < cost) {
            const bool done = (cost - ct) <= 1e-14 * cost || step.norm() <= 1e-12 * (1 + p.norm());
            p = trial;
            r = rt;
            cost = ct;
            lambda = std::max(lambda / 3, 1e-12);
            if (done) {
                J = jacobian(p);
                return true;
            }
        } else {
            lambda *= 4;
            if (lambda > 1e12) {
                J = jacobian(p);
                return g.norm() < 1e-8;
            }
        }
    }
    J = jacobian(p);
    return false;
}

} // namespace

JohnsonCookFractureFit fitJohnsonCookFracture(const std::vector<FailurePoint>& points,
                                              const JohnsonCookReference& ref, double maxRse) {
    ref.validate("jc-fracture");
    if (points.size() < 2)
        throw InputError("jc-fracture: " + std::to_string(points.size()) +
                         " failure points is not allowed; allowed: at least 2");
    std::vector<double> etas, rates, hot;
    for (const auto& q : points) {
        etas.push_back(q.triaxiality);
        rates.push_back(std::log(q.strainRate));
        if (ref.homologous(q.temperature) > 0) hot.push_back(q.temperature);
    }
    const std::vector<double> eta = distinct(etas, 1e-3);
    JohnsonCookFractureFit fit;
    fit.triaxialities = eta.size();
    fit.rates = distinct(rates, 1e-3).size();
    fit.temperatures = distinct(hot, 1e-6).size() + (hot.size() < points.size() ? 1 : 0);
    const bool shape = eta.size() >= 3;
    const bool rate = fit.rates >= 2;
    const bool temperature = !hot.empty() && fit.temperatures >= 2;

    // Parameters: [D1, D2, D3] or one bracket per triaxiality, then D4, D5.
    const int nShape = shape ? 3 : static_cast<int>(eta.size());
    const int n = nShape + (rate ? 1 : 0) + (temperature ? 1 : 0);
    auto level = [&](double e) {
        return static_cast<int>(std::min_element(eta.begin(), eta.end(), [e](double a, double b) {
                                    return std::abs(a - e) < std::abs(b - e);
                                }) - eta.begin());
    };
    auto model = [&](const Eigen::VectorXd& p, const FailurePoint& q) {
        const double bracket = shape ? p[0] + p[1] * std::exp(p[2] * q.triaxiality) : p[level(q.triaxiality)];
        int k = nShape;
        const double d4 = rate ? p[k++] : 0.0;
        const double d5 = temperature ? p[k++] : 0.0;
        return bracket * (1 + d4 * ref.logRate(q.strainRate)) * (1 + d5 * std::max(0.0, ref.homologous(q.temperature)));
    };
    auto residuals = [&](const Eigen::VectorXd& p) {
        Eigen::VectorXd r(points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
            r[i] = (model(p, points[i]) - points[i].failureStrain) / points[i].failureStrain;
        return r;
    };
    Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
    double mean = 0;
    for (const auto& q : points) mean += q.failureStrain / points.size();
    if (shape) {
        p[0] = 0.1 * mean;
        p[1] = mean;
        p[2] = -1.5;
    } else {
        for (int i = 0; i < nShape; ++i) {
            double s = 0, c = 0;
            for (const auto& q : points)
                if (level(q.triaxiality) == i) s += q.failureStrain, c += 1;
            p[i] = s / c;
        }
    }
    if (static_cast<int>(points.size()) <= n)
        throw InputError("jc-fracture: " + std::to_string(points.size()) + " failure points for " + std::to_string(n) +
                         " parameters is not allowed; allowed: more points than parameters (repeat tests)");
    Eigen::MatrixXd J;
    fit.converged = levenbergMarquardt(p, residuals, J);
    const Eigen::VectorXd r = residuals(p);
    const double s2 = r.squaredNorm() / std::max(1, static_cast<int>(points.size()) - n);
    fit.residualStandardDeviation = std::sqrt(s2);
    const Eigen::MatrixXd A = J.transpose() * J;
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
    const Eigen::MatrixXd cov = s2 * cod.pseudoInverse();
    const bool fullRank = cod.rank() == n;
    auto estimate = [&](int j, const std::string& how) {
        FractureEstimate e;
        e.value = p[j];
        e.standardError = std::sqrt(std::max(0.0, cov(j, j)));
        const double scale = std::abs(p[j]) > 1e-12 ? std::abs(p[j]) : 1.0;
        e.identifiable = fullRank && e.standardError / scale <= maxRse;
        e.note = e.identifiable ? how : "relative standard error " + std::to_string(e.standardError / scale) +
                                            " above " + std::to_string(maxRse) + " (or the data leave it undetermined)";
        return e;
    };
    const std::string few = std::to_string(eta.size()) + " triaxialit" + (eta.size() == 1 ? "y" : "ies");
    if (shape) {
        for (int j = 0; j < 3; ++j) fit.D[j] = estimate(j, "fitted (" + few + ")");
    } else {
        for (int j = 0; j < 3; ++j)
            fit.D[j] = {0.0, 0.0, false,
                        few + ": only D1 + D2 exp(D3 eta) at " + (eta.size() == 1 ? "it" : "each") +
                            " is determined (see levels); D1, D2, D3 need at least 3 triaxialities"};
        for (int i = 0; i < nShape; ++i) fit.levels.push_back({eta[i], estimate(i, "fitted")});
    }
    int k = nShape;
    fit.D[3] = rate ? estimate(k++, "fitted") : FractureEstimate{0.0, 0.0, false, "one strain rate: held at 0"};
    fit.D[4] = temperature ? estimate(k++, "fitted")
                           : FractureEstimate{0.0, 0.0, false,
                                              "no two temperatures with one above T0: held at 0 (T* clamped at 0 below T0)"};
    return fit;
}

} // namespace bedflow::material

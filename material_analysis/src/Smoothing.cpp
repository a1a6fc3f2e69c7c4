#include "bedflow/material/Smoothing.hpp"

#include <Eigen/Dense>

#include <algorithm>

namespace bedflow::material {

SmoothedSeries smoothQuadratic(const std::vector<double>& x, const std::vector<double>& y,
                               std::size_t halfWidth) {
    const std::size_t n = x.size();
    SmoothedSeries out{std::vector<double>(n), std::vector<double>(n)};
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t h = std::min({halfWidth, i, n - 1 - i});
        const std::size_t lo = i - h, hi = i + h;
        if (hi - lo < 2) {
            out.value[i] = y[i];
            const std::size_t a = i > 0 ? i - 1 : i, b = i + 1 < n ? i + 1 : i;
            out.derivative[i] = b > a ? (y[b] - y[a]) / (x[b] - x[a]) : 0.0;
            continue;
        }
        // Fit y = c0 + c1 (x - xi) + c2 (x - xi)^2 on [lo, hi].
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        for (std::size_t k = lo; k <= hi; ++k) {
            const double d = x[k] - x[i];
            const Eigen::Vector3d phi(1.0, d, d * d);
            M.noalias() += phi * phi.transpose();
            b += phi * y[k];
        }
        const Eigen::Vector3d c = M.ldlt().solve(b);
        out.value[i] = c[0];
        out.derivative[i] = c[1];
    }
    return out;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
    if (x.empty()) return 0.0;
    if (xq <= x.front()) return y.front();
    if (xq >= x.back()) return y.back();
    const auto it = std::upper_bound(x.begin(), x.end(), xq);
    const std::size_t k = static_cast<std::size_t>(it - x.begin());
    const double t = (xq - x[k - 1]) / (x[k] - x[k - 1]);
    return y[k - 1] + t * (y[k] - y[k - 1]);
}

} // namespace bedflow::material

#include "bedflow/material/BarSignal.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>

namespace bedflow::material {
namespace {

void biquad(std::vector<double>& y, const double b[3], const double a[3]) {
    double x1 = y.front(), x2 = y.front(), y1 = y.front(), y2 = y.front();
    for (double& v : y) {
        const double x0 = v;
        const double out = b[0] * x0 + b[1] * x1 + b[2] * x2 - a[1] * y1 - a[2] * y2;
        x2 = x1; x1 = x0; y2 = y1; y1 = out;
        v = out;
    }
}

} // namespace

std::vector<double> zeroPhaseLowPass(const std::vector<double>& x, double cutoff, double sampling) {
    if (x.size() < 4 || !(cutoff > 0) || cutoff >= 0.5 * sampling) return x;
    // Bilinear-transform Butterworth, 2nd order.
    const double k = std::tan(M_PI * cutoff / sampling);
    const double q = std::sqrt(2.0);
    const double norm = 1.0 / (1.0 + q * k + k * k);
    const double b[3] = {k * k * norm, 2 * k * k * norm, k * k * norm};
    const double a[3] = {1.0, 2 * (k * k - 1) * norm, (1 - q * k + k * k) * norm};
    const std::size_t pad = std::min<std::size_t>(x.size() - 1, static_cast<std::size_t>(3 * sampling / cutoff) + 10);
    std::vector<double> y;
    y.reserve(x.size() + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i) y.push_back(2 * x.front() - x[i]);
    y.insert(y.end(), x.begin(), x.end());
    for (std::size_t i = 1; i <= pad; ++i) y.push_back(2 * x.back() - x[x.size() - 1 - i]);
    biquad(y, b, a);
    std::reverse(y.begin(), y.end());
    biquad(y, b, a);
    std::reverse(y.begin(), y.end());
    return std::vector<double>(y.begin() + pad, y.begin() + pad + x.size());
}

std::vector<double> delayed(const std::vector<double>& x, double d) {
    const std::size_t n = x.size();
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double s = static_cast<double>(i) - d;
        if (s <= 0) { y[i] = x.front(); continue; }
        if (s >= n - 1) { y[i] = x.back(); continue; }
        const std::size_t k = static_cast<std::size_t>(s);
        const double t = s - k;
        y[i] = (1 - t) * x[k] + t * x[k + 1];
    }
    return y;
}

struct BarPropagator::Plan {
    std::size_t n;
    Eigen::FFT<double> fft;
};

BarPropagator::BarPropagator(std::size_t length, double dt, double distance,
                             const std::function<double(double)>& wavenumber)
    : length_(length), plan_(std::make_unique<Plan>()) {
    // Zero padding longer than the travel time (from the long-wave slowness,
    // the largest for these bars) plus a margin, so nothing wraps around.
    const double w1 = 2 * M_PI / (std::max<std::size_t>(length, 1) * dt);
    const double slowness = std::abs(wavenumber(w1) / w1);
    const double travel = std::isfinite(slowness) ? std::abs(distance) * slowness / dt : length;
    std::size_t n = 1;
    while (n < length + static_cast<std::size_t>(1.5 * travel) + 256) n *= 2;
    plan_->n = n;
    plan_->fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    transfer_.resize(n / 2 + 1);
    for (std::size_t k = 0; k <= n / 2; ++k) {
        const double kw = wavenumber(2 * M_PI * static_cast<double>(k) / (n * dt));
        transfer_[k] = std::isfinite(kw) ? std::polar(1.0, -kw * distance) : 0.0;
    }
}

BarPropagator::~BarPropagator() = default;

std::vector<double> BarPropagator::operator()(const std::vector<double>& x) const {
    std::vector<double> padded(plan_->n, 0.0);
    std::copy(x.begin(), x.begin() + std::min(x.size(), length_), padded.begin());
    std::vector<std::complex<double>> spectrum;
    plan_->fft.fwd(spectrum, padded);
    for (std::size_t k = 0; k < spectrum.size() && k < transfer_.size(); ++k) spectrum[k] *= transfer_[k];
    std::vector<double> out;
    plan_->fft.inv(out, spectrum, static_cast<Eigen::Index>(plan_->n));
    out.resize(length_);
    return out;
}

std::vector<double> propagate(const std::vector<double>& x, double dt, double distance,
                              const std::function<double(double)>& wavenumber) {
    return BarPropagator(x.size(), dt, distance, wavenumber)(x);
}

std::vector<double> propagate(const std::vector<double>& x, double dt, double distance,
                              const LoveDispersion& bar) {
    const double beta = bar.poissonRatio * bar.radius / std::sqrt(2.0);
    return propagate(x, dt, distance, [&](double w) {
        const double disc = bar.waveSpeed * bar.waveSpeed - beta * beta * w * w;
        return disc > 0 ? w / std::sqrt(disc) : std::nan("");
    });
}

double meanOf(const std::vector<double>& x, std::size_t n) {
    n = std::min(n, x.size());
    if (n == 0) return 0.0;
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += x[i];
    return s / n;
}

Pretrigger findPretrigger(const std::vector<double>& x, std::size_t margin) {
    Pretrigger p;
    if (x.size() < 16) return p;
    std::vector<double> head(x.begin(), x.begin() + 16);
    std::nth_element(head.begin(), head.begin() + 8, head.end());
    const double level = head[8];
    double hs = 0;
    for (std::size_t k = 0; k < 16; ++k) hs += (x[k] - level) * (x[k] - level);
    p.headNoise = std::sqrt(hs / 16);
    for (double v : x) p.headPeak = std::max(p.headPeak, std::abs(v - level));
    std::vector<double> y(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) y[k] = x[k] - level;
    p.start = pulseStart(y);
    p.end = p.start > margin ? p.start - margin : 0;
    if (p.end == 0) return p;
    p.offset = meanOf(x, p.end);
    double ss = 0;
    for (std::size_t k = 0; k < p.end; ++k) ss += (x[k] - p.offset) * (x[k] - p.offset);
    p.noise = std::sqrt(ss / p.end);
    for (double v : x) p.peak = std::max(p.peak, std::abs(v - p.offset));
    return p;
}

double estimateDelay(const std::vector<double>& x, const std::vector<double>& y, std::size_t riseStart,
                     double expected, double maxDeviation, std::size_t maxWindowEnd) {
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 8 || riseStart + 2 >= n) return std::nan("");
    auto slope = [](const std::vector<double>& v, std::size_t k) { return 0.5 * (v[k + 1] - v[k - 1]); };
    // The rise: from its start to where |x| first reaches 90 % of its peak
    // after it, widened by its own length on both sides.
    double peak = 0;
    for (std::size_t k = riseStart; k < n; ++k) peak = std::max(peak, std::abs(x[k]));
    std::size_t top = riseStart;
    while (top + 1 < n && std::abs(x[top]) < 0.9 * peak) ++top;
    const std::size_t length = top - riseStart + 5;
    const std::size_t from = riseStart > length + 1 ? riseStart - length : 1;
    const std::size_t to = std::min({top + length, maxWindowEnd, n - 2});
    if (to <= from + 2) return std::nan("");
    const long lo = static_cast<long>(std::floor(expected - maxDeviation));
    const long hi = static_cast<long>(std::ceil(expected + maxDeviation));
    std::vector<double> score;
    for (long d = lo; d <= hi; ++d) {
        double s = 0;
        for (std::size_t k = from; k < to; ++k) {
            const long j = static_cast<long>(k) + d;
            if (j >= 1 && j + 1 < static_cast<long>(n)) s += slope(x, k) * slope(y, static_cast<std::size_t>(j));
        }
        score.push_back(s);
    }
    const std::size_t best = static_cast<std::size_t>(std::max_element(score.begin(), score.end()) - score.begin());
    if (best == 0 || best + 1 == score.size() || !(score[best] > 0)) return std::nan("");
    const double a = score[best - 1], b = score[best], c = score[best + 1];
    const double curvature = a - 2 * b + c;
    const double offset = curvature < 0 ? 0.5 * (a - c) / curvature : 0.0;
    return static_cast<double>(lo + static_cast<long>(best)) + offset;
}

std::size_t pulseStart(const std::vector<double>& x, double fraction) {
    double peak = 0;
    for (double v : x) peak = std::max(peak, std::abs(v));
    if (!(peak > 0)) return 0;
    std::size_t i10 = 0, i50 = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::abs(x[i]) >= fraction * peak) { i10 = i; break; }
    for (std::size_t i = i10; i < x.size(); ++i)
        if (std::abs(x[i]) >= 0.5 * peak) { i50 = i; break; }
    // Extrapolate the rise between the two crossings back to zero.
    const double rise = static_cast<double>(i50 - i10);
    const double back = rise * fraction / (0.5 - fraction);
    return i10 > back ? static_cast<std::size_t>(i10 - back) : 0;
}

} // namespace bedflow::material

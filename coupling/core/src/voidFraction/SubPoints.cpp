#include "bedflow/coupling/voidFraction/SubPoints.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace bedflow::coupling {

namespace {

//- Equal-volume split of the unit sphere: nShell radial shells of equal
//  volume, each cut into nPolar polar bands of equal volume (equal ranges
//  of cos(theta)) and nAzimuth equal sectors. Each piece is represented by
//  the point at its median radius, mid cos(theta) and mid azimuth.
std::vector<SubPoint> equalVolumeSplit(int nShell, int nPolar, int nAzimuth)
{
    std::vector<SubPoint> pts;
    const double share = 1.0 / (nShell * nPolar * nAzimuth);
    for (int s = 0; s < nShell; ++s) {
        // radius enclosing the middle of the shell's volume: r^3 = (s+0.5)/n
        const double r = std::cbrt((s + 0.5) / nShell);
        for (int b = 0; b < nPolar; ++b) {
            const double cosT = -1.0 + (2.0 * b + 1.0) / nPolar;
            const double sinT = std::sqrt(1.0 - cosT * cosT);
            for (int a = 0; a < nAzimuth; ++a) {
                const double phi = 2.0 * M_PI * (a + 0.5) / nAzimuth
                                 + (b % 2) * M_PI / nAzimuth;  // stagger bands
                pts.push_back({{r * sinT * std::cos(phi), r * sinT * std::sin(phi), r * cosT}, share});
            }
        }
    }
    return pts;
}

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

//- Area and first moments (about the axis) of the disk y^2 + z^2 <= rho^2
//  cut to the rectangle [y0, y1] x [z0, z1], exactly: along y the chord
//  is clipped by z0 and z1, so the integrand is one of a few closed forms
//  between the y where the circle crosses z = z0 or z = z1
struct SliceMoments {
    double area, my, mz;
};

SliceMoments sliceMoments(double rho, double y0, double y1, double z0, double z1)
{
    SliceMoments m{0, 0, 0};
    const double a = std::max(y0, -rho), b = std::min(y1, rho);
    if (!(a < b)) return m;
    const double rho2 = rho * rho;
    std::vector<double> cuts{a, b};
    for (double z : {z0, z1}) {
        if (std::abs(z) < rho) {
            const double y = std::sqrt(rho2 - z * z);
            for (double yc : {-y, y}) {
                if (a < yc && yc < b) cuts.push_back(yc);
            }
        }
    }
    std::sort(cuts.begin(), cuts.end());
    const auto half = [rho2](double y) { return std::sqrt(std::max(rho2 - y * y, 0.0)); };
    // primitives of s(y) = sqrt(rho^2 - y^2), y s(y) and s(y)^2
    const auto S = [&](double y) {
        return 0.5 * (y * half(y) + rho2 * std::asin(std::clamp(y / rho, -1.0, 1.0)));
    };
    const auto T = [&](double y) { return -std::pow(half(y), 3) / 3.0; };
    const auto Q = [&](double y) { return rho2 * y - y * y * y / 3.0; };
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double p = cuts[i], q = cuts[i + 1];
        if (!(p < q)) continue;
        const double sMid = half(0.5 * (p + q));
        const bool hiArc = sMid < z1, loArc = -sMid > z0;
        if ((hiArc ? sMid : z1) <= (loArc ? -sMid : z0)) continue;  // chord misses
        const double dS = S(q) - S(p), dT = T(q) - T(p), dQ = Q(q) - Q(p);
        const double dy = q - p, dy2 = 0.5 * (q * q - p * p);
        m.area += (hiArc ? dS : z1 * dy) - (loArc ? -dS : z0 * dy);
        m.my += (hiArc ? dT : z1 * dy2) - (loArc ? -dT : z0 * dy2);
        m.mz += 0.5 * ((hiArc ? dQ : z1 * z1 * dy) - (loArc ? dQ : z0 * z0 * dy));
    }
    return m;
}

//- The cube [lo, lo + s]^3 cut to the unit ball: its volume, at the
//  cube's centre if that is inside the ball, else where the segment from
//  the centre to the cut piece's centroid enters the ball (the piece is
//  convex, so that point is in it, and as near the centre as the segment
//  allows). The slices across x are done exactly (sliceMoments); along x,
//  8-point Gauss-Legendre between the x where the slice changes form (the
//  circle through a corner or tangent to an edge line of the square),
//  where the integrand is smooth. Measured: the cut cubes' volumes sum to
//  the ball's within 1e-8 of it before the shares are normalised.
SubPoint cutCube(const std::array<double, 3>& lo, double s)
{
    static const double node[4] = {0.1834346424956498, 0.5255324099163290,
                                   0.7966664774136267, 0.9602898564975363};
    static const double weight[4] = {0.3626837833783620, 0.3137066661265760,
                                     0.2223810344533745, 0.1012285362903763};
    const double y0 = lo[1], y1 = lo[1] + s, z0 = lo[2], z1 = lo[2] + s;
    const double a = std::max(lo[0], -1.0), b = std::min(lo[0] + s, 1.0);
    std::vector<double> cuts{a, b};
    for (double r2 : {y0 * y0, y1 * y1, z0 * z0, z1 * z1,
                      y0 * y0 + z0 * z0, y0 * y0 + z1 * z1,
                      y1 * y1 + z0 * z0, y1 * y1 + z1 * z1}) {
        if (r2 < 1.0) {
            const double x = std::sqrt(1.0 - r2);
            for (double xc : {-x, x}) {
                if (a < xc && xc < b) cuts.push_back(xc);
            }
        }
    }
    std::sort(cuts.begin(), cuts.end());
    double v = 0, mx = 0, my = 0, mz = 0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double mid = 0.5 * (cuts[i] + cuts[i + 1]), hw = 0.5 * (cuts[i + 1] - cuts[i]);
        for (int g = 0; g < 4; ++g) {
            for (double x : {mid - hw * node[g], mid + hw * node[g]}) {
                const auto m = sliceMoments(std::sqrt(std::max(1.0 - x * x, 0.0)), y0, y1, z0, z1);
                const double w = hw * weight[g];
                v += w * m.area;
                mx += w * x * m.area;
                my += w * m.my;
                mz += w * m.mz;
            }
        }
    }
    if (!(v > 0)) return {{0, 0, 0}, 0};
    const std::array<double, 3> mid{lo[0] + 0.5 * s, lo[1] + 0.5 * s, lo[2] + 0.5 * s};
    const std::array<double, 3> g{mx / v, my / v, mz / v};
    const double mm = dot(mid, mid), gg = dot(g, g);
    constexpr double surface = 1 - 1e-6;  // a point inside, clear of round-off
    if (mm < surface * surface) return {mid, v};
    if (gg >= surface * surface) return {g, v};
    // where the segment from g to mid crosses |x| = surface
    const std::array<double, 3> d{mid[0] - g[0], mid[1] - g[1], mid[2] - g[2]};
    const double dd = dot(d, d), gd = dot(g, d), c = gg - surface * surface;
    const double t = (-gd + std::sqrt(gd * gd - dd * c)) / dd;
    return {{g[0] + t * d[0], g[1] + t * d[1], g[2] + t * d[2]}, v};
}

//- The spread set for lattice spacing s (in radii), on the lattice with
//  faces at the centre +- k s, so that the set is symmetric. Each cube's
//  volume is put at its centre, so the points in a cubic cell whose size s
//  divides are the cubes of one box as large as the cell, shifted by less
//  than s/2: the cell never gets more than its volume. Only cube centres
//  outside the sphere are moved in (points must lie in the particle, which
//  lies in the mesh); that moves a little volume across faces: 0.5 % of a
//  cell at most, measured (the cut pieces' centroids: 2 %)
std::vector<SubPoint> latticeSplit(double s)
{
    const int n = static_cast<int>(std::ceil(1.0 / s - 1e-12));
    std::vector<SubPoint> pts;
    double total = 0;
    for (int i = -n; i < n; ++i) {
        for (int j = -n; j < n; ++j) {
            for (int k = -n; k < n; ++k) {
                const std::array<double, 3> lo{i * s, j * s, k * s};
                double near2 = 0, far2 = 0;
                for (int d = 0; d < 3; ++d) {
                    const double l = lo[d], h = lo[d] + s;
                    near2 += l > 0 ? l * l : (h < 0 ? h * h : 0.0);
                    far2 += std::max(l * l, h * h);
                }
                if (near2 >= 1.0) continue;
                const std::array<double, 3> mid{lo[0] + 0.5 * s, lo[1] + 0.5 * s, lo[2] + 0.5 * s};
                const SubPoint p = far2 <= 1.0 ? SubPoint{mid, s * s * s} : cutCube(lo, s);
                if (p.share > 0) {
                    pts.push_back(p);
                    total += p.share;
                }
            }
        }
    }
    for (auto& p : pts) p.share /= total;
    return pts;
}

//- Lattice spacing (in radii) for R/dx: dx/k with k = 4, 2 or 1, the
//  largest that keeps at most 16 spacings per radius, and 1/16 once
//  R > 16 dx. k is a power of two so that the spacing also divides the
//  halved and quartered cells of a refined (snappyHexMesh) mesh next to the
//  centre cell, down to dx/k: an odd k (3) would give a half-size neighbour
//  1 or 2 layers at random, k = 1 one point carrying 8 of its volumes.
//  R/dx is first rounded down to a multiple of 2^-32, so that cell volumes
//  differing by round-off share one set. Rounding down makes the spacing at
//  most 5e-10 (relative) larger than dx/k: a cell can lose, never gain, a
//  lattice layer, and only where the offset is within that much of a face
double latticeSpacing(double radiusOverCell)
{
    constexpr int perCell = 4, maxPerRadius = 16;
    const double q = std::ldexp(std::floor(std::ldexp(radiusOverCell, 32)), -32);
    int k = perCell;
    while (k >= 1 && k * q > maxPerRadius) k /= 2;
    return k >= 1 ? 1.0 / (k * q) : 1.0 / maxPerRadius;
}

}  // namespace

VoidFractionModel voidFractionModelFromName(const std::string& name)
{
    if (name == "centre") return VoidFractionModel::centre;
    if (name == "divided") return VoidFractionModel::divided;
    if (name == "spread") return VoidFractionModel::spread;
    throw std::invalid_argument(
        "Unknown voidFraction type " + name + ". Valid types are: centre, divided, spread");
}

const std::vector<SubPoint>& subPoints(VoidFractionModel model)
{
    static const std::vector<SubPoint> centre{{{0.0, 0.0, 0.0}, 1.0}};
    // 2 shells x 4 bands x 6 sectors = 48 points
    static const std::vector<SubPoint> divided = equalVolumeSplit(2, 4, 6);
    if (model == VoidFractionModel::spread) {
        throw std::invalid_argument(
            "The spread void-fraction model needs the particle radius over the cell size");
    }
    return model == VoidFractionModel::centre ? centre : divided;
}

const std::vector<SubPoint>& subPoints(VoidFractionModel model, double radiusOverCell)
{
    if (model != VoidFractionModel::spread || 2 * radiusOverCell <= 1) {
        return subPoints(model == VoidFractionModel::spread ? VoidFractionModel::divided : model);
    }
    constexpr std::size_t maxCached = 64;
    static std::map<double, std::vector<SubPoint>> cache;
    static std::vector<SubPoint> uncached;
    const double s = latticeSpacing(radiusOverCell);
    const auto it = cache.find(s);
    if (it != cache.end()) return it->second;
    if (cache.size() < maxCached) return cache.emplace(s, latticeSplit(s)).first->second;
    uncached = latticeSplit(s);
    return uncached;
}

}  // namespace bedflow::coupling

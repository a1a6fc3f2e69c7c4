#include "bedflow/coupling/voidFraction/SubPoints.hpp"

#include <cmath>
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

}  // namespace

VoidFractionModel voidFractionModelFromName(const std::string& name)
{
    if (name == "centre") return VoidFractionModel::centre;
    if (name == "divided") return VoidFractionModel::divided;
    throw std::invalid_argument(
        "Unknown voidFraction type " + name + ". Valid types are: centre, divided");
}

const std::vector<SubPoint>& subPoints(VoidFractionModel model)
{
    static const std::vector<SubPoint> centre{{{0.0, 0.0, 0.0}, 1.0}};
    // 2 shells x 4 bands x 6 sectors = 48 points
    static const std::vector<SubPoint> divided = equalVolumeSplit(2, 4, 6);
    return model == VoidFractionModel::centre ? centre : divided;
}

}  // namespace bedflow::coupling

#include "bedflow/material/DimpleImageSynth.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace bedflow::material {

SyntheticDimpleImage synthesizeDimpleImage(const DimpleImageOptions& o) {
    SyntheticDimpleImage out;
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, o.noise);
    struct Disk { double x, y, r; };
    std::vector<Disk> disks;
    for (int attempt = 0; attempt < 100000 && static_cast<int>(disks.size()) < o.dimples; ++attempt) {
        const double r = o.minRadius + (o.maxRadius - o.minRadius) * uni(rng);
        const double x = r + 3 + (o.width - 2 * r - 6) * uni(rng);
        const double y = r + 3 + (o.height - 2 * r - 6) * uni(rng);
        bool free = true;
        for (const auto& d : disks) free = free && std::hypot(d.x - x, d.y - y) > d.r + r + 3;
        if (free) disks.push_back({x, y, r});
    }
    out.image.width = o.width;
    out.image.height = o.height;
    out.image.pixels.resize(static_cast<std::size_t>(o.width) * o.height);
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            double v = 190.0;
            for (const auto& d : disks)
                if (std::hypot(x - d.x, y - d.y) <= d.r) v = 60.0;
            out.image.pixels[static_cast<std::size_t>(y) * o.width + x] =
                static_cast<std::uint8_t>(std::clamp(v + gauss(rng), 0.0, 255.0));
        }
    for (const auto& d : disks) out.radii.push_back(d.r);
    out.provenance = {"made by material-analysis synth dimples (bedflow DimpleImageSynth)",
                      fmt::format("{} dark disks (60) radius {}..{} px on 190, non-touching; noise sd {}; seed {}",
                                  disks.size(), o.minRadius, o.maxRadius, o.noise, o.seed)};
    return out;
}

} // namespace bedflow::material

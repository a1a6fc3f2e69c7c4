#include "bedflow/material/DimpleAnalysis.hpp"

#include "bedflow/material/InputError.hpp"

#include <array>
#include <cmath>

namespace bedflow::material {

int otsuThreshold(const GrayImage& image) {
    std::array<double, 256> histogram{};
    for (std::uint8_t p : image.pixels) histogram[p] += 1;
    const double total = static_cast<double>(image.pixels.size());
    double sumAll = 0;
    for (int i = 0; i < 256; ++i) sumAll += i * histogram[i];
    double weightBelow = 0, sumBelow = 0, best = -1;
    int threshold = 0;
    for (int t = 0; t < 256; ++t) {
        weightBelow += histogram[t];
        if (weightBelow == 0) continue;
        const double weightAbove = total - weightBelow;
        if (weightAbove == 0) break;
        sumBelow += t * histogram[t];
        const double meanBelow = sumBelow / weightBelow, meanAbove = (sumAll - sumBelow) / weightAbove;
        const double between = weightBelow * weightAbove * (meanBelow - meanAbove) * (meanBelow - meanAbove);
        if (between > best) {
            best = between;
            threshold = t;
        }
    }
    return threshold; // pixels <= threshold are the dark class
}

DimpleResult analyseDimples(const GrayImage& image, const DimpleOptions& o) {
    if (!(o.micrometresPerPixel > 0 && std::isfinite(o.micrometresPerPixel)))
        throw InputError::atKey("dimples", "--scale", std::to_string(o.micrometresPerPixel),
                                "a finite image scale > 0 in micrometres per pixel");
    if (o.threshold && (*o.threshold < 0 || *o.threshold > 255))
        throw InputError::atKey("dimples", "--threshold", std::to_string(*o.threshold), "0 to 255, or 'otsu'");
    DimpleResult r;
    r.threshold = o.threshold ? *o.threshold : otsuThreshold(image);
    const int W = image.width, H = image.height;
    std::vector<int> label(static_cast<std::size_t>(W) * H, -1);
    auto inDimple = [&](int x, int y) {
        const int v = image.at(x, y);
        return o.dimplesAreDark ? v <= r.threshold : v > r.threshold;
    };
    std::vector<std::pair<int, int>> stack;
    int next = 0;
    double countedArea = 0;
    for (int y0 = 0; y0 < H; ++y0)
        for (int x0 = 0; x0 < W; ++x0) {
            const std::size_t i0 = static_cast<std::size_t>(y0) * W + x0;
            if (label[i0] >= 0 || !inDimple(x0, y0)) continue;
            int pixels = 0;
            double sx = 0, sy = 0;
            bool border = false;
            stack.assign(1, {x0, y0});
            label[i0] = next;
            while (!stack.empty()) {
                const auto [x, y] = stack.back();
                stack.pop_back();
                ++pixels;
                sx += x;
                sy += y;
                border = border || x == 0 || y == 0 || x == W - 1 || y == H - 1;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
                        const std::size_t ni = static_cast<std::size_t>(ny) * W + nx;
                        if (label[ni] >= 0 || !inDimple(nx, ny)) continue;
                        label[ni] = next;
                        stack.emplace_back(nx, ny);
                    }
            }
            ++next;
            if (border && o.excludeBorder) { ++r.leftOutAtBorder; continue; }
            if (pixels < o.minArea) { ++r.leftOutSmall; continue; }
            Dimple d;
            d.pixels = pixels;
            d.area = pixels * o.micrometresPerPixel * o.micrometresPerPixel;
            d.equivalentDiameter = 2.0 * std::sqrt(d.area / M_PI);
            d.centroidX = sx / pixels;
            d.centroidY = sy / pixels;
            countedArea += d.area;
            r.dimples.push_back(d);
        }
    const double imageArea = static_cast<double>(W) * H * o.micrometresPerPixel * o.micrometresPerPixel; // [um^2]
    for (const auto& d : r.dimples) r.meanDiameter += d.equivalentDiameter;
    if (!r.dimples.empty()) r.meanDiameter /= r.dimples.size();
    r.numberDensity = r.dimples.size() / (imageArea * 1e-6);
    r.areaFraction = countedArea / imageArea;
    return r;
}

} // namespace bedflow::material

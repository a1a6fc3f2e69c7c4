// Smoothing: local least-squares polynomial (Savitzky-Golay type) value and
// derivative on unevenly spaced data; symmetric windows, so no shift.
#pragma once

#include <vector>

namespace bedflow::material {

struct SmoothedSeries {
    std::vector<double> value;      //- smoothed y
    std::vector<double> derivative; //- smoothed dy/dx
};

//- Local quadratic fit over `halfWidth` points each side (shrinks at the ends).
SmoothedSeries smoothQuadratic(const std::vector<double>& x, const std::vector<double>& y,
                               std::size_t halfWidth);

//- Linear interpolation of y(x) at xq (x increasing); clamps outside.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq);

} // namespace bedflow::material

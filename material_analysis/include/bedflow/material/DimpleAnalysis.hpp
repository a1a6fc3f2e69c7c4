// DimpleAnalysis: fracture-surface dimples on an SEM image.
//
// threshold (Otsu by default) -> dimple pixels (dark by default: dimple
// floors image darker than their rims in secondary electrons) -> connected
// regions (8-connectivity) -> equivalent diameter d = 2 sqrt(area/pi).
// Regions touching the image border (cut dimples) and regions smaller than
// minArea pixels (noise) are left out of the sizes and the count.
// Number density = counted dimples / image area.
#pragma once

#include "bedflow/material/GrayImage.hpp"

#include <optional>
#include <vector>

namespace bedflow::material {

struct DimpleOptions {
    double micrometresPerPixel = 1.0; //- image scale [um/pixel]
    std::optional<int> threshold;     //- 0..255; Otsu if absent
    bool dimplesAreDark = true;
    int minArea = 5;                  //- [pixels]
    bool excludeBorder = true;
};

struct Dimple {
    int pixels = 0;
    double area = 0.0;                //- [um^2]
    double equivalentDiameter = 0.0;  //- [um]
    double centroidX = 0.0, centroidY = 0.0; //- [pixels]
};

struct DimpleResult {
    int threshold = 0;
    std::vector<Dimple> dimples;
    double meanDiameter = 0.0;        //- [um]
    double numberDensity = 0.0;       //- [1/mm^2]
    double areaFraction = 0.0;        //- counted dimple area / image area [-]
    int leftOutAtBorder = 0;
    int leftOutSmall = 0;
};

//- Otsu's threshold of an 8-bit histogram (maximises between-class variance).
int otsuThreshold(const GrayImage& image);

DimpleResult analyseDimples(const GrayImage& image, const DimpleOptions& options);

} // namespace bedflow::material

// DimpleImageSynth: a test image of dark disks ("dimples") of known sizes on a
// bright background, with Gaussian pixel noise; disks do not touch each other
// or the border, so their count and diameters are known exactly.
#pragma once

#include "bedflow/material/GrayImage.hpp"

#include <string>
#include <vector>

namespace bedflow::material {

struct DimpleImageOptions {
    int width = 512, height = 512;  //- [pixels]
    int dimples = 40;
    double minRadius = 4.0, maxRadius = 12.0; //- [pixels]
    double noise = 10.0;            //- gray-level sd
    unsigned seed = 1;
};

struct SyntheticDimpleImage {
    GrayImage image;
    std::vector<double> radii;      //- of the disks placed [pixels]
    std::vector<std::string> provenance;
};

SyntheticDimpleImage synthesizeDimpleImage(const DimpleImageOptions& options);

} // namespace bedflow::material

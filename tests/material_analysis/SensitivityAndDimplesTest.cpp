// sensitivity on curves with known analytic sensitivities; dimples on an
// image with known disks.
#include "MaterialTestHelpers.hpp"

#include "bedflow/material/DimpleAnalysis.hpp"
#include "bedflow/material/DimpleImageSynth.hpp"
#include "bedflow/material/Sensitivity.hpp"

#include <png.h>

#include <cmath>
#include <cstdio>

using namespace bedflow::material;

TEST(Sensitivity, RecoversAnalyticRateAndTemperatureSensitivity) {
    // Curves made here: sigma = 1200 eps^0.3 rate^0.02 (1 - 0.001 (T - 293)) MPa.
    // Reference: rate_sensitivity = 0.02 exactly; temperature_sensitivity =
    // -1.2 eps^0.3 rate^0.02 MPa/K (linear in T). Tolerance 1e-6 relative
    // (only interpolation between points spaced 1e-4 in strain).
    std::vector<TrueCurve> curves;
    for (double T : {233.0, 293.0})
        for (double rate : {2.8e-4, 350.0}) {
            TrueCurve c{"c", rate, T, {}, {}};
            for (int k = 1; k <= 3000; ++k) {
                const double e = 1e-4 * k;
                c.trueStrain.push_back(e);
                c.trueStress.push_back(1200 * std::pow(e, 0.3) * std::pow(rate, 0.02) * (1 - 0.001 * (T - 293)));
            }
            curves.push_back(c);
        }
    const SensitivityResult r = computeSensitivities(curves, {0.05, 0.2});
    ASSERT_EQ(r.rateSensitivity.size(), 4u);
    for (const auto& v : r.rateSensitivity) EXPECT_RELATIVE_NEAR(0.02, v.value, 1e-6);
    ASSERT_EQ(r.temperatureSensitivity.size(), 4u);
    for (const auto& v : r.temperatureSensitivity)
        EXPECT_RELATIVE_NEAR(-1.2 * std::pow(v.trueStrain, 0.3) * std::pow(v.groupValue, 0.02), v.value, 1e-4);
    // A strain beyond the curves is left out with a note, not extrapolated.
    EXPECT_FALSE(computeSensitivities(curves, {0.5}).notes.empty());
}

TEST(Dimples, CountsKnownDisksAndTheirDiameters) {
    // Image made by synthesizeDimpleImage: 40 dark disks, radius 4..12 px,
    // noise sd 10 gray levels, seed 3; scale 0.05 um/pixel (2000x SEM-like).
    // Reference: the disks' radii; tolerance 5 % on the mean equivalent
    // diameter (digital disks), exact count.
    DimpleImageOptions o;
    o.seed = 3;
    const SyntheticDimpleImage img = synthesizeDimpleImage(o);
    DimpleOptions d;
    d.micrometresPerPixel = 0.05;
    const DimpleResult r = analyseDimples(img.image, d);
    EXPECT_EQ(r.dimples.size(), img.radii.size());
    double mean = 0;
    for (double radius : img.radii) mean += 2 * radius * 0.05;
    mean /= img.radii.size();
    EXPECT_RELATIVE_NEAR(mean, r.meanDiameter, 0.05);
    EXPECT_RELATIVE_NEAR(img.radii.size() / (512 * 512 * 0.05 * 0.05 * 1e-6), r.numberDensity, 1e-9);
    EXPECT_GT(r.threshold, 60);
    EXPECT_LT(r.threshold, 190);
}

TEST(Dimples, ReadsPngAndPgmToTheSamePixels) {
    // A synthetic image written as PNG (libpng's simplified API) and as PGM
    // (with provenance comments) must read back to identical pixels.
    DimpleImageOptions o;
    o.width = 97;
    o.height = 61;
    o.dimples = 5;
    o.seed = 4;
    const SyntheticDimpleImage img = synthesizeDimpleImage(o);
    const std::string png = ::testing::TempDir() + "dimples_roundtrip.png";
    const std::string pgm = ::testing::TempDir() + "dimples_roundtrip.pgm";
    png_image out{};
    out.version = PNG_IMAGE_VERSION;
    out.width = o.width;
    out.height = o.height;
    out.format = PNG_FORMAT_GRAY;
    ASSERT_TRUE(png_image_write_to_file(&out, png.c_str(), 0, img.image.pixels.data(), 0, nullptr)) << out.message;
    img.image.writePgm(pgm, img.provenance);
    const GrayImage fromPng = GrayImage::read(png);
    const GrayImage fromPgm = GrayImage::read(pgm);
    EXPECT_EQ(fromPng.width, o.width);
    EXPECT_EQ(fromPng.height, o.height);
    EXPECT_EQ(fromPng.pixels, img.image.pixels);
    EXPECT_EQ(fromPgm.pixels, img.image.pixels);
    std::remove(png.c_str());
    std::remove(pgm.c_str());
}

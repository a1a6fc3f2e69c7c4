// dimples: dimple sizes and number density on a fracture-surface image;
// synth dimples: a test image with known dimples.
#include "Commands.hpp"

#include "bedflow/material/CsvTable.hpp"
#include "bedflow/material/DimpleAnalysis.hpp"
#include "bedflow/material/DimpleImageSynth.hpp"
#include "bedflow/material/InputError.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace bedflow::material::cli {
namespace {

struct DimpleSettings {
    std::string image, out, summary, threshold = "otsu";
    bool brightDimples = false, keepBorder = false;
    DimpleOptions options;
};

void run(DimpleSettings& s) {
    if (s.threshold != "otsu") {
        std::size_t used = 0;
        int t = -1;
        try { t = std::stoi(s.threshold, &used); } catch (const std::exception&) { used = 0; }
        if (used != s.threshold.size() || t < 0 || t > 255)
            throw InputError::atKey("dimples (command line)", "--threshold", s.threshold, "'otsu' or an integer 0 to 255");
        s.options.threshold = t;
    }
    if (s.options.minArea < 1)
        throw InputError::atKey("dimples (command line)", "--min-area", std::to_string(s.options.minArea), "an integer >= 1 (pixels)");
    s.options.dimplesAreDark = !s.brightDimples;
    s.options.excludeBorder = !s.keepBorder;
    if (!(s.options.micrometresPerPixel > 0 && std::isfinite(s.options.micrometresPerPixel)))
        throw InputError::atKey("dimples (command line)", "--scale", std::to_string(s.options.micrometresPerPixel),
                                "a finite image scale > 0 in micrometres per pixel");
    const GrayImage image = GrayImage::read(s.image);
    const DimpleResult r = analyseDimples(image, s.options);
    std::vector<double> id, px, area, d, cx, cy;
    for (std::size_t k = 0; k < r.dimples.size(); ++k) {
        const auto& x = r.dimples[k];
        id.push_back(static_cast<double>(k + 1));
        px.push_back(x.pixels);
        area.push_back(x.area);
        d.push_back(x.equivalentDiameter);
        cx.push_back(x.centroidX);
        cy.push_back(x.centroidY);
    }
    writeCsv(staged(s.out, "--out"), {"made by material-analysis dimples from " + s.image + ", scale " + std::to_string(s.options.micrometresPerPixel) +
                         " um/pixel, threshold " + std::to_string(r.threshold) + (s.options.threshold ? " (given)" : " (Otsu)")},
             {"dimple", "area_pixels", "area_um2", "equivalent_diameter_um", "centroid_x_pixels", "centroid_y_pixels"},
             {&id, &px, &area, &d, &cx, &cy});
    nlohmann::json j{{"image", s.image}, {"threshold", r.threshold}, {"threshold_method", s.options.threshold ? "given" : "otsu"},
                     {"dimples", r.dimples.size()}, {"mean_equivalent_diameter_um", r.meanDiameter},
                     {"number_density_per_mm2", r.numberDensity}, {"area_fraction", r.areaFraction},
                     {"left_out_touching_border", r.leftOutAtBorder}, {"left_out_below_min_area", r.leftOutSmall}};
    if (!s.summary.empty()) {
        std::ofstream out(staged(s.summary, "--summary"));
        if (!out) throw InputError(s.summary + ": cannot open the file for writing (--summary)");
        out << j.dump(2) << '\n';
    }
    std::cout << "dimples: " << r.dimples.size() << " dimples, mean equivalent diameter " << r.meanDiameter
              << " um, " << r.numberDensity << " per mm^2; wrote " << s.out << '\n';
}

struct DimpleSynthSettings {
    std::string out;
    DimpleImageOptions options;
};

} // namespace

void addDimples(CLI::App& app) {
    auto s = std::make_shared<DimpleSettings>();
    CLI::App* sub = app.add_subcommand("dimples", "Dimple sizes and number density on a fracture-surface image");
    sub->add_option("--image", s->image, "grayscale PGM (P2/P5) or PNG")->required();
    sub->add_option("--scale", s->options.micrometresPerPixel, "image scale [micrometres per pixel]")->required();
    sub->add_option("--out", s->out, "CSV, one row per dimple")->required();
    sub->add_option("--summary", s->summary, "JSON: count, mean diameter, number density");
    sub->add_option("--threshold", s->threshold, "'otsu' (default) or 0..255");
    sub->add_flag("--bright-dimples", s->brightDimples, "dimples are the bright class");
    sub->add_option("--min-area", s->options.minArea, "smallest dimple [pixels]");
    sub->add_flag("--keep-border", s->keepBorder, "count regions touching the border");
    sub->callback([s]() { run(*s); });
}

void addDimpleSynth(CLI::App& synth) {
    auto s = std::make_shared<DimpleSynthSettings>();
    CLI::App* sub = synth.add_subcommand("dimples", "A test image of dimples with known sizes (PGM)");
    sub->add_option("--out", s->out, "PGM file")->required();
    sub->add_option("--dimples", s->options.dimples, "number of disks");
    sub->add_option("--seed", s->options.seed, "random seed");
    sub->callback([s]() {
        const SyntheticDimpleImage img = synthesizeDimpleImage(s->options);
        img.image.writePgm(s->out, img.provenance);
        for (const auto& p : img.provenance) std::cout << "synth dimples: " << p << '\n';
    });
}

} // namespace bedflow::material::cli

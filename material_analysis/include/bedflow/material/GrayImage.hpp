// GrayImage: an 8-bit grayscale image read from PGM (P2/P5) or PNG.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bedflow::material {

struct GrayImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; //- row-major, 0 = black

    std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
    //- By extension-independent magic bytes; throws InputError naming the file.
    static GrayImage read(const std::string& file);
    //- Binary PGM; `comments` become '#' header lines (how the image was made).
    void writePgm(const std::string& file, const std::vector<std::string>& comments = {}) const;
};

} // namespace bedflow::material

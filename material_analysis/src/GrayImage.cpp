#include "bedflow/material/GrayImage.hpp"

#include "bedflow/material/InputError.hpp"

#include <png.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace bedflow::material {
namespace {

GrayImage readPgm(const std::string& file, const std::string& bytes) {
    std::size_t pos = 2;
    auto token = [&]() {
        while (pos < bytes.size()) {
            if (std::isspace(static_cast<unsigned char>(bytes[pos]))) { ++pos; continue; }
            if (bytes[pos] == '#') { while (pos < bytes.size() && bytes[pos] != '\n') ++pos; continue; }
            break;
        }
        std::size_t start = pos;
        while (pos < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[pos]))) ++pos;
        if (start == pos)
            throw InputError(file + ": PGM header is broken near byte " + std::to_string(start) +
                             "; allowed: 'P5' or 'P2', width, height, maxval (decimal numbers)");
        return std::stol(bytes.substr(start, pos - start));
    };
    const bool binary = bytes[1] == '5';
    const long w = token(), h = token(), maxval = token();
    if (w <= 0 || h <= 0 || w > 100000 || h > 100000 || static_cast<double>(w) * h > 4e8)
        throw InputError(file + ": image size " + std::to_string(w) + " x " + std::to_string(h) +
                         " is not allowed; allowed: 1 to 100000 pixels a side, at most 4e8 pixels");
    if (maxval <= 0 || maxval > 65535)
        throw InputError(file + ": PGM maxval " + std::to_string(maxval) + " is not allowed; allowed: 1 to 65535");
    GrayImage img;
    img.width = static_cast<int>(w);
    img.height = static_cast<int>(h);
    const std::size_t n = static_cast<std::size_t>(w) * h;
    img.pixels.resize(n);
    if (binary) {
        ++pos; // single whitespace after maxval
        const std::size_t bpp = maxval > 255 ? 2 : 1;
        if (bytes.size() < pos + n * bpp)
            throw InputError(file + ": PGM pixel data is truncated (" + std::to_string(bytes.size() - std::min(pos, bytes.size())) +
                             " bytes, need " + std::to_string(n * bpp) + ")");
        for (std::size_t i = 0; i < n; ++i) {
            const unsigned v = bpp == 1 ? static_cast<unsigned char>(bytes[pos + i])
                                        : (static_cast<unsigned char>(bytes[pos + 2 * i]) << 8) |
                                              static_cast<unsigned char>(bytes[pos + 2 * i + 1]);
            img.pixels[i] = static_cast<std::uint8_t>(255.0 * v / maxval + 0.5);
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            const long v = token();
            if (v > maxval)
                throw InputError(file + ": PGM pixel " + std::to_string(i) + " = " + std::to_string(v) +
                                 " is not allowed; allowed: 0 to maxval " + std::to_string(maxval));
            img.pixels[i] = static_cast<std::uint8_t>(255.0 * v / maxval + 0.5);
        }
    }
    return img;
}

GrayImage readPng(const std::string& file) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, file.c_str()))
        throw InputError(file + ": not a readable PNG (" + std::string(image.message) + ")");
    image.format = PNG_FORMAT_GRAY;
    GrayImage img;
    img.width = static_cast<int>(image.width);
    img.height = static_cast<int>(image.height);
    img.pixels.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, img.pixels.data(), 0, nullptr)) {
        const std::string message = image.message;
        png_image_free(&image);
        throw InputError(file + ": PNG decoding failed (" + message + ")");
    }
    return img;
}

} // namespace

GrayImage GrayImage::read(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file + ": cannot open the file for reading (does it exist?)");
    std::ostringstream s;
    s << in.rdbuf();
    const std::string bytes = s.str();
    if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2')) return readPgm(file, bytes);
    if (bytes.size() >= 8 && static_cast<unsigned char>(bytes[0]) == 0x89 && bytes.compare(1, 3, "PNG") == 0)
        return readPng(file);
    throw InputError(file + ": unknown image format (first bytes are not 'P5', 'P2' or the PNG signature); "
                     "allowed: grayscale PGM (P2/P5) or PNG");
}

void GrayImage::writePgm(const std::string& file, const std::vector<std::string>& comments) const {
    std::ofstream out(file, std::ios::binary);
    if (!out) throw InputError(file + ": cannot open the file for writing");
    out << "P5\n";
    for (const auto& c : comments) out << "# " << c << '\n';
    out << width << ' ' << height << "\n255\n";
    out.write(reinterpret_cast<const char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()));
}

} // namespace bedflow::material

#include "common/csv_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace bedflow
{

CsvFile::~CsvFile()
{
    if (file_) std::fclose(file_);
}

std::string CsvFile::open(int rank, const std::string& path, const std::string& header)
{
    if (rank != 0) return "";
    const std::filesystem::path p(path);
    if (p.has_parent_path())
    {
        std::error_code ec;
        std::filesystem::create_directories(p.parent_path(), ec);
        if (ec) return "cannot create folder '" + p.parent_path().string() + "': " + ec.message();
    }
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) return "cannot open '" + path + "' for writing: " + std::strerror(errno);
    line(header);
    return "";
}

void CsvFile::line(const std::string& text)
{
    if (!file_) return;
    std::fputs(text.c_str(), file_);
    std::fputc('\n', file_);
    std::fflush(file_);
}

std::string csvNumber(double value)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", value);
    return buf;
}

}  // namespace bedflow

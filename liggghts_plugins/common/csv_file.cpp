#include "common/csv_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>
#include <vector>

namespace bedflow
{

namespace
{
// The files the CSV outputs of this process write (on every rank, so that
// all refuse a second writer together)
std::set<std::string>& filesInUse()
{
    static std::set<std::string> files;
    return files;
}

std::string fileKey(const std::string& path)
{
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(path, ec);
    return (ec ? std::filesystem::path(path) : p).lexically_normal().string();
}
}  // namespace

CsvFile::~CsvFile()
{
    if (file_) std::fclose(file_);
    if (!key_.empty()) filesInUse().erase(key_);
}

std::string CsvFile::open(int rank, const std::string& path, const std::string& header)
{
    const std::string problem = prepare(rank, path, header);
    return problem.empty() ? begin(false, 0.0) : problem;
}

std::string CsvFile::prepare(int rank, const std::string& path, const std::string& header)
{
    rank_ = rank;
    path_ = path;
    header_ = header;
    const std::string key = fileKey(path);
    if (key != key_)
    {
        if (filesInUse().count(key))
            return "another output of this run already writes '" + path + "' (their rows would interleave)";
        if (!key_.empty()) filesInUse().erase(key_);
        filesInUse().insert(key);
        key_ = key;
    }
    if (rank != 0) return "";
    const std::filesystem::path p(path);
    if (p.has_parent_path())
    {
        std::error_code ec;
        std::filesystem::create_directories(p.parent_path(), ec);
        if (ec) return "cannot create folder '" + p.parent_path().string() + "': " + ec.message();
    }
    std::FILE* probe = std::fopen(path.c_str(), "a");  // "a": an existing file stays as it is
    if (!probe) return "cannot open '" + path + "' for writing: " + std::strerror(errno);
    std::fclose(probe);
    return "";
}

std::string CsvFile::earlierRows(std::vector<std::string>& rows) const
{
    std::ifstream in(path_);
    std::string text;
    if (!in || !std::getline(in, text)) return "";
    if (text != header_)
        return "'" + path_ + "' has another header than this run's (" + text + "): not this run's file";
    while (std::getline(in, text)) rows.push_back(text);
    return "";
}

std::string CsvFile::begin(bool resume, double before)
{
    begun_ = true;
    if (rank_ != 0) return "";
    std::vector<std::string> rows, kept;
    if (resume)
    {
        const std::string problem = earlierRows(rows);
        if (!problem.empty()) return problem;
        // rows up to the restart time are the earlier run's; the rows
        // from it on are written again
        for (const std::string& row : rows)
        {
            char* end = nullptr;
            const double t = std::strtod(row.c_str(), &end);
            if (end == row.c_str() || !(t < before - 1e-9 * std::max(std::fabs(before), 1e-3))) break;
            kept.push_back(row);
        }
    }
    return start(kept);
}

std::string CsvFile::beginKeepingRows(bool resume, std::size_t count)
{
    begun_ = true;
    if (rank_ != 0) return "";
    std::vector<std::string> rows;
    if (resume)
    {
        const std::string problem = earlierRows(rows);
        if (!problem.empty()) return problem;
        if (rows.size() < count)
            return "'" + path_ + "' holds " + std::to_string(rows.size()) + " rows, the restart file counts " +
                   std::to_string(count) + " written: not the file of the run that wrote it";
        rows.resize(count);
    }
    return start(rows);
}

std::string CsvFile::start(const std::vector<std::string>& kept)
{
    // the kept rows go to a new file that replaces the old one whole: an
    // interrupted start loses nothing
    const std::string fresh = path_ + ".new";
    file_ = std::fopen(fresh.c_str(), "w");
    if (!file_) return "cannot open '" + fresh + "' for writing: " + std::strerror(errno);
    line(header_);
    for (const std::string& row : kept) line(row);
    if (std::rename(fresh.c_str(), path_.c_str()) != 0)
    {
        const std::string why = std::strerror(errno);
        std::fclose(file_);
        file_ = nullptr;
        return "cannot replace '" + path_ + "' by '" + fresh + "': " + why;
    }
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

#include "bedflow/material/CsvTable.hpp"

#include "bedflow/material/InputError.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace bedflow::material {
namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> out;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) out.push_back(trim(field));
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
    return s;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the file for reading (does it exist?)");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Split text into (line number, content) for non-blank lines; comments separately.
struct Lines {
    std::vector<std::pair<std::size_t, std::string>> data;
    std::vector<std::string> comments;
};

Lines splitLines(const std::string& text) {
    Lines out;
    std::istringstream in(text);
    std::string line;
    std::size_t number = 0;
    while (std::getline(in, line)) {
        ++number;
        const std::string t = trim(line);
        if (t.empty()) continue;
        if (t[0] == '#') {
            out.comments.push_back(trim(t.substr(1)));
            continue;
        }
        out.data.emplace_back(number, t);
    }
    return out;
}

std::vector<std::string> checkHeader(const std::string& name, const Lines& lines,
                                     const std::vector<std::string>& required) {
    if (lines.data.empty())
        throw InputError::atLine(name, 0, "", "(empty file)",
                                 "a header line '" + joined(required) + "' followed by data rows");
    const auto header = splitFields(lines.data.front().second);
    for (const auto& r : required) {
        bool found = false;
        for (const auto& h : header) found = found || h == r;
        if (!found)
            throw InputError(name + " line " + std::to_string(lines.data.front().first) +
                             ": missing column '" + r + "' in header '" +
                             lines.data.front().second + "'; required columns: " +
                             joined(required));
    }
    for (std::size_t i = 0; i < header.size(); ++i)
        for (std::size_t j = i + 1; j < header.size(); ++j)
            if (header[i] == header[j])
                throw InputError::atLine(name, lines.data.front().first, header[i],
                                         header[i] + " (twice)", "each column name once");
    if (lines.data.size() < 2)
        throw InputError::atLine(name, lines.data.front().first + 1, "", "(no data rows)",
                                 "at least one data row after the header");
    return header;
}

} // namespace

double parseFinite(const std::string& text, const std::string& file, std::size_t line,
                   const std::string& column) {
    const std::string t = trim(text);
    const char* begin = t.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (t.empty() || end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw InputError::atLine(file, line, column, t, "a finite number");
    return v;
}

CsvTable CsvTable::read(const std::string& path, const std::vector<std::string>& required) {
    return parse(slurp(path), path, required);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& name,
                         const std::vector<std::string>& required) {
    CsvTable t;
    t.name_ = name;
    const Lines lines = splitLines(text);
    t.comments_ = lines.comments;
    t.header_ = checkHeader(name, lines, required);
    t.columns_.assign(t.header_.size(), {});
    for (std::size_t k = 1; k < lines.data.size(); ++k) {
        const auto& [number, content] = lines.data[k];
        const auto fields = splitFields(content);
        if (fields.size() != t.header_.size())
            throw InputError::atLine(name, number, "", content,
                                     std::to_string(t.header_.size()) +
                                         " comma-separated values as in the header '" +
                                         joined(t.header_) + "' (found " +
                                         std::to_string(fields.size()) + ")");
        for (std::size_t c = 0; c < fields.size(); ++c)
            t.columns_[c].push_back(parseFinite(fields[c], name, number, t.header_[c]));
        t.lines_.push_back(number);
    }
    t.rows_ = t.lines_.size();
    return t;
}

bool CsvTable::has(const std::string& column) const {
    for (const auto& h : header_)
        if (h == column) return true;
    return false;
}

const std::vector<double>& CsvTable::column(const std::string& column) const {
    for (std::size_t c = 0; c < header_.size(); ++c)
        if (header_[c] == column) return columns_[c];
    throw InputError::atLine(name_, 0, "", column, "one of the columns " + joined(header_));
}

void CsvTable::requireStrictlyIncreasing(const std::string& name) const {
    const auto& v = column(name);
    for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1])) {
            std::ostringstream s;
            s << std::setprecision(12) << v[i];
            throw InputError::atLine(name_, lines_[i], name, s.str(),
                                     "values that increase strictly from row to row "
                                     "(previous row has " +
                                         std::to_string(v[i - 1]) + ")");
        }
}

std::size_t TextTable::index(const std::string& column) const {
    for (std::size_t c = 0; c < header.size(); ++c)
        if (header[c] == column) return c;
    throw InputError::atLine(name, 0, "", column, "one of the columns " + joined(header));
}

TextTable TextTable::read(const std::string& path, const std::vector<std::string>& required) {
    TextTable t;
    t.name = path;
    const Lines lines = splitLines(slurp(path));
    t.header = checkHeader(path, lines, required);
    for (std::size_t k = 1; k < lines.data.size(); ++k) {
        const auto& [number, content] = lines.data[k];
        auto fields = splitFields(content);
        if (fields.size() != t.header.size())
            throw InputError::atLine(path, number, "", content,
                                     std::to_string(t.header.size()) +
                                         " comma-separated values as in the header '" +
                                         joined(t.header) + "'");
        t.rows.push_back(std::move(fields));
        t.lines.push_back(number);
    }
    return t;
}

void writeCsv(const std::string& path, const std::vector<std::string>& comments,
              const std::vector<std::string>& header,
              const std::vector<const std::vector<double>*>& columns) {
    std::ofstream out(path);
    if (!out) throw InputError(path + ": cannot open the file for writing");
    for (const auto& c : comments) out << "# " << c << '\n';
    out << joined(header) << '\n';
    const std::size_t n = columns.empty() ? 0 : columns.front()->size();
    out << std::setprecision(10);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < columns.size(); ++c)
            out << (c ? "," : "") << (*columns[c])[i];
        out << '\n';
    }
    if (!out) throw InputError(path + ": write failed (disk full?)");
}

} // namespace bedflow::material

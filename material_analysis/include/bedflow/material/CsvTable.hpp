// CsvTable: a numeric table read from a comma-separated file with a header.
//
// Lines starting with '#' are comments (synthetic data records how it was
// made there) and are kept in `comments`. Every value must be a finite number;
// errors name the file, the line (counted from 1), the column and what is allowed.
#pragma once

#include <string>
#include <vector>

namespace bedflow::material {

class CsvTable {
public:
    //- Read `path`; `required` columns must all be present (others are kept).
    static CsvTable read(const std::string& path, const std::vector<std::string>& required);

    //- Parse from text (for tests); `name` is used in messages.
    static CsvTable parse(const std::string& text, const std::string& name,
                          const std::vector<std::string>& required);

    const std::string& name() const { return name_; }
    const std::vector<std::string>& header() const { return header_; }
    const std::vector<std::string>& comments() const { return comments_; }
    std::size_t rows() const { return rows_; }
    bool has(const std::string& column) const;

    //- Column by name (throws InputError naming the file and the columns present).
    const std::vector<double>& column(const std::string& column) const;

    //- Line number in the file of data row `row` (for messages).
    std::size_t lineOf(std::size_t row) const { return lines_.at(row); }

    //- Check that a column increases strictly (time, strain); throws with line.
    void requireStrictlyIncreasing(const std::string& column) const;

private:
    std::string name_;
    std::vector<std::string> header_;
    std::vector<std::string> comments_;
    std::vector<std::vector<double>> columns_;
    std::vector<std::size_t> lines_;
    std::size_t rows_ = 0;
};

//- Read a CSV whose columns are text (e.g. a manifest); same error rules.
struct TextTable {
    std::string name;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::size_t> lines;
    std::size_t index(const std::string& column) const;
    static TextTable read(const std::string& path, const std::vector<std::string>& required);
};

//- Parse a finite double; throws InputError::atLine on failure.
double parseFinite(const std::string& text, const std::string& file, std::size_t line,
                   const std::string& column);

//- Write a CSV: comment lines (without '#'), header, columns of equal length.
void writeCsv(const std::string& path, const std::vector<std::string>& comments,
              const std::vector<std::string>& header,
              const std::vector<const std::vector<double>*>& columns);

} // namespace bedflow::material

// A CSV file written by MPI rank 0 only (the other ranks hold a closed one).
#ifndef BEDFLOW_CSV_FILE_H
#define BEDFLOW_CSV_FILE_H

#include <cstdio>
#include <string>

namespace bedflow
{

class CsvFile
{
public:
    CsvFile() = default;
    ~CsvFile();
    CsvFile(const CsvFile&) = delete;
    CsvFile& operator=(const CsvFile&) = delete;

    //- Opens `path` on rank 0 (creating its folder) and writes `header`;
    //  returns an empty string, or why it failed.
    std::string open(int rank, const std::string& path, const std::string& header);

    //- Writes one line (rank 0; ignored elsewhere) and flushes it.
    void line(const std::string& text);

private:
    std::FILE* file_ = nullptr;
};

//- A double in full precision for CSV output.
std::string csvNumber(double value);

}  // namespace bedflow

#endif

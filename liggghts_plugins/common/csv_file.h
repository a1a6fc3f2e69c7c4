// A CSV file written by MPI rank 0 only (the other ranks hold a closed one).
#ifndef BEDFLOW_CSV_FILE_H
#define BEDFLOW_CSV_FILE_H

#include <cstdio>
#include <string>
#include <vector>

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
    //  returns an empty string, or why it failed (also when another CsvFile
    //  of this process writes the same file).
    std::string open(int rank, const std::string& path, const std::string& header);

    //- Two steps, for a fix that may resume a run: prepare() checks that
    //  `path` can be written (creating its folder) without touching an
    //  existing file; begin() then starts it afresh (header, then rows), or,
    //  with `resume`, keeps the rows of the earlier run whose time (first
    //  column) lies before `before` [s] and appends after them (a file that
    //  does not exist yet is started afresh). Both return an empty string,
    //  or why they failed (resume: a file with another header).
    std::string prepare(int rank, const std::string& path, const std::string& header);
    std::string begin(bool resume, double before);
    //- As begin(), keeping the first `rows` rows of the earlier run (for
    //  tables not ordered by their first column); fails when it has fewer
    std::string beginKeepingRows(bool resume, std::size_t rows);
    bool begun() const { return begun_; }

    //- Writes one line (rank 0; ignored elsewhere) and flushes it.
    void line(const std::string& text);

private:
    //- Starts the file with the rows kept[0..] (header written first)
    std::string start(const std::vector<std::string>& kept);
    //- The earlier run's rows (empty when the file does not exist yet), or
    //  why it is not this run's file
    std::string earlierRows(std::vector<std::string>& rows) const;

    std::FILE* file_ = nullptr;
    int rank_ = 0;
    bool begun_ = false;
    std::string path_;
    std::string header_;
    std::string key_;  //!< path_ as registered among the files in use
};

//- A double in full precision for CSV output.
std::string csvNumber(double value);

}  // namespace bedflow

#endif

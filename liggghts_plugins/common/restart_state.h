// A fix's global restart state as LIGGGHTS reads it back: its size in bytes,
// then the bytes (here doubles). Rank 0 writes it; restart(buf) then gets
// the doubles on every rank.
#ifndef BEDFLOW_RESTART_STATE_H
#define BEDFLOW_RESTART_STATE_H

#include <cstddef>
#include <cstdio>
#include <vector>

namespace bedflow
{

inline void writeRestartDoubles(std::FILE* fp, const std::vector<double>& values)
{
    const int size = static_cast<int>(values.size() * sizeof(double));
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(values.data(), sizeof(double), values.size(), fp);
}

}  // namespace bedflow

#endif

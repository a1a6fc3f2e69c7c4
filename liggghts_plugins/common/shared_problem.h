// CsvFile finds most problems on rank 0 alone (only it opens the file);
// LIGGGHTS' error->all waits for every rank, so a problem that one rank
// knows would hang a parallel run. The text is shared first, so that every
// rank stops together with it.
#ifndef BEDFLOW_SHARED_PROBLEM_H
#define BEDFLOW_SHARED_PROBLEM_H

#include <mpi.h>

#include <string>

namespace bedflow
{

//- Rank 0's `problem` on every rank (empty: none)
inline std::string sharedProblem(std::string problem, MPI_Comm world)
{
    int n = static_cast<int>(problem.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, world);
    problem.resize(static_cast<std::size_t>(n));
    if (n > 0) MPI_Bcast(&problem[0], n, MPI_CHAR, 0, world);
    return problem;
}

}  // namespace bedflow

#endif

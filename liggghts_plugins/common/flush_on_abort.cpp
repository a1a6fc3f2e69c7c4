// LIGGGHTS 3.8 reports a rank-local error (Error::one: e.g. a file it
// cannot open, or a contact store that is full) by printing to its screen
// and calling MPI_Abort, which ends the process without flushing stdio: when
// the screen is a pipe or a file (a batch job, CI, demPimpleFoam's
// log.liggghts) the message was lost and the run just died. This library
// defines MPI_Abort through MPI's profiling interface: flush every stream,
// then abort as before. It is compiled into the libraries that the
// executables load ahead of the MPI library (liggghts-bedflow: the plugin
// library; demPimpleFoam: the LIGGGHTS coupling library), so that LIGGGHTS'
// call finds it first.
#include <mpi.h>

#include <cstdio>

extern "C" int MPI_Abort(MPI_Comm comm, int errorcode)
{
    std::fflush(nullptr);
    return PMPI_Abort(comm, errorcode);
}

// liggghts-bedflow: Debian's `liggghts` plus bedflow's styles.
//
// Same command line as `liggghts` (-in, -echo, -log, -screen, -var,
// -partition, -suffix, ...), parsed by LIGGGHTS itself; runs under mpirun.
// Two differences: `-screen none` crashes LIGGGHTS 3.8 (some styles write to
// the missing screen), so it is read as `-screen /dev/null`; and a run
// stopped by SIGINT or SIGTERM exits with 128 + the signal, where LIGGGHTS
// ends the run early and exits 0.
#include "common/error_messages.h"
#include "registration/register_styles.h"

#include "input.h"
#include "lammps.h"
#include "signal_handling.h"

#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <vector>

namespace
{
volatile std::sig_atomic_t stoppedBy = 0;

void onInterrupt(int signum)
{
    stoppedBy = signum;
    LAMMPS_NS::SignalHandler::int_handler(signum);  // LIGGGHTS ends the run at the next step
}
}  // namespace

int main(int argc, char** argv)
{
    struct sigaction interrupt = {};
    interrupt.sa_handler = onInterrupt;
    sigaction(SIGINT, &interrupt, nullptr);
    sigaction(SIGTERM, &interrupt, nullptr);  // Open MPI turns SIGINT into SIGTERM
    struct sigaction user1 = {};
    user1.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
    sigaction(SIGUSR1, &user1, nullptr);

    MPI_Init(&argc, &argv);

    static char devNull[] = "/dev/null";
    std::vector<char*> args(argv, argv + argc);
    for (std::size_t i = 1; i + 1 < args.size(); ++i)
    {
        const bool screenOption = std::strcmp(args[i], "-screen") == 0 || std::strcmp(args[i], "-sc") == 0;
        if (screenOption && std::strcmp(args[i + 1], "none") == 0)
        {
            args[i + 1] = devNull;
        }
    }
    args.push_back(nullptr);

    {
        LAMMPS_NS::LAMMPS liggghts(argc, args.data(), MPI_COMM_WORLD);
        bedflow::withoutSpecialMessages(liggghts);
        bedflow::registerStyles(&liggghts);
        liggghts.input->file();
    }

    // any rank's signal stops every rank's run; all say so in the exit code
    int local = stoppedBy, signum = 0;
    MPI_Allreduce(&local, &signum, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Finalize();
    if (signum != 0)
    {
        if (rank == 0)
        {
            std::fprintf(stderr, "liggghts-bedflow: stopped by signal %d (%s) before the input's end\n", signum,
                         signum == SIGINT ? "SIGINT" : signum == SIGTERM ? "SIGTERM" : "signal");
        }
        return 128 + signum;
    }
    return 0;
}

// liggghts-bedflow: Debian's `liggghts` plus bedflow's styles.
//
// Same command line as `liggghts` (-in, -echo, -log, -screen, -var,
// -partition, -suffix, ...), parsed by LIGGGHTS itself; runs under mpirun.
// One difference: `-screen none` crashes LIGGGHTS 3.8 (some styles write to
// the missing screen), so it is read as `-screen /dev/null`.
#include "registration/register_styles.h"

#include "input.h"
#include "lammps.h"
#include "signal_handling.h"

#include <mpi.h>

#include <csignal>
#include <cstring>
#include <vector>

int main(int argc, char** argv)
{
    struct sigaction interrupt = {};
    interrupt.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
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
        bedflow::registerStyles(&liggghts);
        liggghts.input->file();
    }

    MPI_Finalize();
    return 0;
}

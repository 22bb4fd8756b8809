#pragma once
// How many MPI ranks this process was started among, read from the launcher's environment
// (Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE, MPICH's and Slurm's PMI launchers PMI_SIZE)
// without initialising MPI, which costs every plain run its start-up: MPI is initialised
// only where there are several (initialise_mpi), or where hypre first needs it.
#include <cstdlib>
#include <string>

namespace wisp {

namespace detail {
inline int env_int(const char* name) {
    const char* v = std::getenv(name);
    return v && *v ? std::atoi(v) : -1;
}
}  // namespace detail

// MPI_Init_thread (FUNNELED: MPI is called outside the OpenMP regions) once, and
// MPI_Finalize at exit.
void initialise_mpi();

// The launcher's rank count, 1 without a launcher.
inline int launched_ranks() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
        if (const int n = detail::env_int(name); n > 0) return n;
    return 1;
}

// This process's rank among them, 0 without a launcher.
inline int launched_rank() {
    for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
        if (const int r = detail::env_int(name); r >= 0) return r;
    return 0;
}

// The one-line refusal for a command other than 'wisp run' started as `ranks` ranks.
inline std::string ranks_refusal(int ranks) {
    return "started as " + std::to_string(ranks) + " MPI ranks (mpirun -np " + std::to_string(ranks) +
           "): only 'wisp run' runs across ranks; run 'wisp check' and 'wisp info' without mpirun";
}

}  // namespace wisp

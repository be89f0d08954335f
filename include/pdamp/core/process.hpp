#pragma once
// Who this process is: its host, and its rank among the ranks of an MPI job (rank 0 of 1
// without one). Results record it (summary.json "run_by"), lock files and messages name it.
// The MPI session (study/mpi_session.hpp) sets the rank once, before any work.

#include <string>

namespace pdamp {

struct ProcessRole {
    int rank = 0;
    int ranks = 1;
    std::string host;
};

/// This process's role; the host is read once.
[[nodiscard]] const ProcessRole& process_role();

/// Sets the rank and the rank count (the MPI session, once at start).
void set_process_rank(int rank, int ranks);

/// "host:pid", and ":rank N" in an MPI job: who this process is, for lock files and messages.
[[nodiscard]] std::string process_identity();

}  // namespace pdamp

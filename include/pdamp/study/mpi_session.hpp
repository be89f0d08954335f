#pragma once
// The MPI job a `pdamp sweep` runs in, when an MPI launcher (mpirun, srun) started it with
// more than one rank: MPI initialised for the calling thread's use alone
// (MPI_THREAD_FUNNELED: the sweep's worker threads never call MPI), and the few messages the
// distributed sweep sends (study/sweep_mpi.hpp): one integer each, never blocking on a peer
// that may have died. MPI's errors return rather than abort, so that a dead rank is noticed
// by its silence and the others finish.
//
// A build without MPI (no MPI found, or PDAMP_WITH_MPI=OFF) refuses to run under a launcher
// with more than one rank rather than run the same sweep N times over.
//
//     MpiSession mpi;                     // before any work; finalises when it goes
//     if (mpi.ranks() > 1) { ... }        // distributed

#include <cstdint>
#include <optional>

namespace pdamp {

class MpiSession {
  public:
    enum class Tag : int { request = 1, assign, wait, stop, result, heartbeat };

    struct Message {
        int source = 0;
        Tag tag = Tag::heartbeat;
        std::int64_t value = 0;
    };

    /// Initialises MPI when a launcher asks for more than one rank and sets the process's rank
    /// (core/process.hpp); otherwise nothing (rank 0 of 1). InputError when a launcher asks
    /// for several ranks and this build has no MPI.
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    [[nodiscard]] int rank() const { return m_rank; }
    [[nodiscard]] int ranks() const { return m_ranks; }

    /// Sends without waiting for the peer (a dead peer never holds the sender up).
    void send(int to, Tag tag, std::int64_t value = 0);
    /// The next message that has arrived, if any; never waits.
    [[nodiscard]] std::optional<Message> poll();

    /// Says that a peer died. MPI_Finalize waits for every rank, a dead one too, and the
    /// survivors would then hang once their work is written: the session ends with MPI_Abort
    /// (exit code 1) instead, which ends every rank of the job.
    void peer_lost() { m_peer_lost = true; }

    /// Whether this build can run on MPI ranks.
    [[nodiscard]] static bool available();
    /// The rank count a launcher asks for, read from its environment (1 without one).
    [[nodiscard]] static int launcher_ranks();

  private:
    int m_rank = 0;
    int m_ranks = 1;
    bool m_initialised = false;
    bool m_peer_lost = false;
};

}  // namespace pdamp

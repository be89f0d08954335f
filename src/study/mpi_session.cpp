#include "pdamp/study/mpi_session.hpp"

#include <cstdlib>
#include <deque>
#include <string>

#include "pdamp/core/error.hpp"
#include "pdamp/core/process.hpp"

#if PDAMP_HAVE_MPI
#include <mpi.h>
#endif

namespace pdamp {
namespace {

#if PDAMP_HAVE_MPI
/// Sends in flight: their buffers must outlive them. A send to a dead peer may never complete;
/// the few such are kept (and freed by MPI at finalisation).
struct PendingSend {
    MPI_Request request = MPI_REQUEST_NULL;
    std::int64_t value = 0;
};
std::deque<PendingSend>& pending_sends() {
    static std::deque<PendingSend> pending;
    return pending;
}
#endif

}  // namespace

bool MpiSession::available() {
    return PDAMP_HAVE_MPI != 0;
}

int MpiSession::launcher_ranks() {
    // Open MPI's mpirun, MPICH/Hydra (PMI) and SLURM's srun each say how many ranks it
    // started (SLURM_STEP_NUM_TASKS exists in a job step only, not in a batch script).
    for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
        if (const char* value = std::getenv(variable)) {
            const int n = std::atoi(value);
            if (n > 0) {
                return n;
            }
        }
    }
    return 1;
}

MpiSession::MpiSession() {
    const int asked = launcher_ranks();
    if (asked <= 1) {
        return;
    }
#if PDAMP_HAVE_MPI
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    m_initialised = true;
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_ranks);
    set_process_rank(m_rank, m_ranks);
#else
    throw InputError("pdamp sweep: launched on " + std::to_string(asked) +
                     " ranks, but this build has no MPI (build with Open MPI installed, "
                     "libopenmpi-dev, and PDAMP_WITH_MPI=ON); run it without mpirun, or with "
                     "--case I for a job array");
#endif
}

MpiSession::~MpiSession() {
#if PDAMP_HAVE_MPI
    if (m_initialised && m_peer_lost) {
        MPI_Abort(MPI_COMM_WORLD, 1);
    } else if (m_initialised) {
        MPI_Finalize();
    }
#endif
}

void MpiSession::send(int to, Tag tag, std::int64_t value) {
#if PDAMP_HAVE_MPI
    std::deque<PendingSend>& pending = pending_sends();
    while (!pending.empty()) {
        int done = 0;
        MPI_Test(&pending.front().request, &done, MPI_STATUS_IGNORE);
        if (!done) {
            break;
        }
        pending.pop_front();
    }
    pending.push_back({MPI_REQUEST_NULL, value});
    MPI_Isend(&pending.back().value, 1, MPI_INT64_T, to, static_cast<int>(tag), MPI_COMM_WORLD,
              &pending.back().request);
#else
    static_cast<void>(to);
    static_cast<void>(tag);
    static_cast<void>(value);
#endif
}

std::optional<MpiSession::Message> MpiSession::poll() {
#if PDAMP_HAVE_MPI
    int arrived = 0;
    MPI_Status status;
    if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status) != MPI_SUCCESS ||
        !arrived) {
        return std::nullopt;
    }
    Message message;
    message.source = status.MPI_SOURCE;
    message.tag = static_cast<Tag>(status.MPI_TAG);
    MPI_Recv(&message.value, 1, MPI_INT64_T, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return message;
#else
    return std::nullopt;
#endif
}

}  // namespace pdamp

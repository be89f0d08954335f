#include "pdamp/study/sweep_mpi.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "pdamp/core/timing.hpp"
#include "pdamp/study/sweep_case.hpp"
#include "pdamp/study/sweep_table.hpp"
#include "sweep_pool.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Tag = MpiSession::Tag;

constexpr auto heartbeat_interval = std::chrono::seconds(1);
constexpr auto poll_interval = std::chrono::milliseconds(2);
constexpr auto retry_interval = std::chrono::milliseconds(100);
constexpr auto stop_grace = std::chrono::seconds(10);

Real seconds_between(Clock::time_point from, Clock::time_point to) {
    return std::chrono::duration<Real>(to - from).count();
}

/// What rank 0 knows of each rank.
struct RankState {
    Clock::time_point last_heard = Clock::now();
    std::set<int> running;  ///< cases assigned to it whose result has not come
    bool stopped = false;   ///< told to stop
    bool dead = false;      ///< silent past the timeout
};

/// Rank 0: prepares the sweep, runs cases on its own threads, hands the others out.
class Coordinator {
  public:
    Coordinator(const SweepConfig& sweep, const std::vector<SweepCase>& cases,
                const fs::path& sweep_dir, const SweepRunOptions& options, MpiSession& mpi,
                const DistributedSweepOptions& distributed)
        : m_sweep(sweep)
        , m_cases(cases)
        , m_sweep_dir(sweep_dir)
        , m_options(options)
        , m_mpi(mpi)
        , m_timeout_s(distributed.rank_timeout_s)
        , m_ranks(static_cast<std::size_t>(mpi.ranks())) {}

    SweepOutcome run() {
        const auto start = Clock::now();
        prepare();
        const int jobs = m_options.jobs > 0 ? m_options.jobs : default_job_count();
        std::vector<std::thread> threads;
        for (int k = 0; k < jobs; ++k) {
            threads.emplace_back([this] { m_pool->work(); });
        }
        dispatch();
        for (std::thread& thread : threads) {
            thread.join();
        }
        return m_pool->outcome(start);
    }

  private:
    /// The pool's preparation (every basis) may take minutes: it runs in a thread of its own
    /// while this one keeps the workers' heartbeat and tells them to wait.
    void prepare() {
        std::atomic<bool> ready{false};
        std::exception_ptr failure;
        std::thread preparing([&] {
            try {
                m_pool =
                    std::make_unique<detail::SweepPool>(m_sweep, m_cases, m_sweep_dir, m_options);
            } catch (...) {
                failure = std::current_exception();
            }
            ready = true;
        });
        while (!ready) {
            while (const std::optional<MpiSession::Message> message = m_mpi.poll()) {
                heard(message->source);
                if (message->tag == Tag::request) {
                    m_mpi.send(message->source, Tag::wait);
                }
            }
            keep_heartbeat();
            std::this_thread::sleep_for(poll_interval);
        }
        preparing.join();
        if (failure) {
            stop_all();
            std::rethrow_exception(failure);
        }
    }

    /// Answers the workers until every one is stopped (or dead) and the pool is drained.
    void dispatch() {
        while (true) {
            while (const std::optional<MpiSession::Message> message = m_mpi.poll()) {
                handle(*message);
            }
            keep_heartbeat();
            bury_the_silent();
            if (m_pool->stopping() && !m_stop_sent) {
                stop_all();
                m_pool->wake();
                // Stopped ranks end their cases within a step; one that does not answer soon
                // (a launcher stopping the job after a rank died) is not waited for.
                m_stop_deadline = Clock::now() + stop_grace;
            }
            if (m_stop_sent && m_stop_deadline && Clock::now() > *m_stop_deadline) {
                bury_the_silent(true);
            }
            if (workers_done() && m_pool->drained()) {
                break;
            }
            std::this_thread::sleep_for(poll_interval);
        }
    }

    void handle(const MpiSession::Message& message) {
        const int r = message.source;
        heard(r);
        RankState& rank = m_ranks[static_cast<std::size_t>(r)];
        if (message.tag == Tag::request && !rank.stopped && !rank.dead) {
            if (const std::optional<int> i = m_pool->start_next()) {
                rank.running.insert(*i);
                m_mpi.send(r, Tag::assign, *i);
            } else if (m_pool->drained()) {
                rank.stopped = true;
                m_mpi.send(r, Tag::stop);
            } else {
                m_mpi.send(r, Tag::wait);
            }
        } else if (message.tag == Tag::result) {
            const int i = static_cast<int>(message.value);
            if (rank.running.erase(i) > 0) {
                m_pool->finish(i, row_from_folder(i));
            }
        }
    }

    SweepRow row_from_folder(int i) const {
        const SweepCase& sweep_case = m_cases[static_cast<std::size_t>(i)];
        if (std::optional<SweepRow> row = read_sweep_row(sweep_case, case_folder(m_sweep_dir, i))) {
            return *row;
        }
        return failed_sweep_row(
            sweep_case, "no summary.json written in " + case_folder(m_sweep_dir, i).string());
    }

    void heard(int r) { m_ranks[static_cast<std::size_t>(r)].last_heard = Clock::now(); }

    void keep_heartbeat() {
        const auto now = Clock::now();
        if (now - m_last_heartbeat < heartbeat_interval) {
            return;
        }
        m_last_heartbeat = now;
        for (int r = 1; r < m_mpi.ranks(); ++r) {
            if (!m_ranks[static_cast<std::size_t>(r)].dead) {
                m_mpi.send(r, Tag::heartbeat);
            }
        }
    }

    /// A rank silent past the timeout (or, `all_running`, any rank still running cases) is
    /// dead: its running cases are interrupted rows.
    void bury_the_silent(bool all_running = false) {
        const auto now = Clock::now();
        for (int r = 1; r < m_mpi.ranks(); ++r) {
            RankState& rank = m_ranks[static_cast<std::size_t>(r)];
            const bool silent = seconds_between(rank.last_heard, now) > m_timeout_s;
            if (rank.dead || !(silent || (all_running && !rank.running.empty()))) {
                continue;
            }
            rank.dead = true;
            m_mpi.peer_lost();
            const std::string reason =
                silent ? fmt::format(
                             "interrupted: rank {} stopped answering (silent for over {} "
                             "s) while running this case; --resume runs it again",
                             r, m_timeout_s)
                       : fmt::format(
                             "interrupted: the sweep was stopped while rank {} ran this "
                             "case; --resume runs it again",
                             r);
            if (m_options.note) {
                m_options.note(
                    fmt::format("rank {} stopped answering; its {} running case(s) "
                                "are marked interrupted",
                                r, rank.running.size()));
            }
            for (const int i : rank.running) {
                m_pool->finish(i, interrupted_sweep_row(m_cases[static_cast<std::size_t>(i)],
                                                        case_folder(m_sweep_dir, i), reason));
            }
            rank.running.clear();
        }
    }

    void stop_all() {
        m_stop_sent = true;
        for (int r = 1; r < m_mpi.ranks(); ++r) {
            RankState& rank = m_ranks[static_cast<std::size_t>(r)];
            if (!rank.dead) {
                rank.stopped = true;
                m_mpi.send(r, Tag::stop);
            }
        }
    }

    [[nodiscard]] bool workers_done() const {
        for (int r = 1; r < m_mpi.ranks(); ++r) {
            const RankState& rank = m_ranks[static_cast<std::size_t>(r)];
            if (!rank.dead && !(rank.stopped && rank.running.empty())) {
                return false;
            }
        }
        return true;
    }

    const SweepConfig& m_sweep;
    const std::vector<SweepCase>& m_cases;
    const fs::path& m_sweep_dir;
    const SweepRunOptions& m_options;
    MpiSession& m_mpi;
    const Real m_timeout_s;
    std::vector<RankState> m_ranks;
    std::unique_ptr<detail::SweepPool> m_pool;
    Clock::time_point m_last_heartbeat;
    bool m_stop_sent = false;
    std::optional<Clock::time_point> m_stop_deadline;
};

/// A rank other than 0: runs what rank 0 assigns on its threads, reports each case's end.
class Worker {
  public:
    Worker(const std::vector<SweepCase>& cases, const fs::path& sweep_dir,
           const SweepRunOptions& options, MpiSession& mpi,
           const DistributedSweepOptions& distributed)
        : m_cases(cases)
        , m_sweep_dir(sweep_dir)
        , m_options(options)
        , m_mpi(mpi)
        , m_timeout_s(distributed.rank_timeout_s) {}

    SweepOutcome run() {
        const auto start = Clock::now();
        const int jobs = m_options.jobs > 0 ? m_options.jobs : default_job_count();
        m_idle = jobs;
        std::vector<std::thread> threads;
        for (int k = 0; k < jobs; ++k) {
            threads.emplace_back([this] { execute_assigned(); });
        }
        serve();
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            m_shutdown = true;
        }
        m_changed.notify_all();
        for (std::thread& thread : threads) {
            thread.join();
        }
        SweepOutcome outcome;
        outcome.cases = static_cast<int>(m_cases.size());
        outcome.run = m_run;
        outcome.completed = m_completed;
        outcome.failed = m_run - m_completed + (m_lost_coordinator ? 1 : 0);
        outcome.wall_time_s = seconds_since(start);
        return outcome;
    }

  private:
    /// The main thread: the only one that speaks MPI.
    void serve() {
        auto last_heard = Clock::now();
        auto last_heartbeat = Clock::now();
        auto next_request = Clock::now();
        int requested = 0;
        bool stop_received = false;
        while (true) {
            while (const std::optional<MpiSession::Message> message = m_mpi.poll()) {
                last_heard = Clock::now();
                if (message->tag == Tag::assign) {
                    --requested;
                    {
                        const std::lock_guard<std::mutex> lock(m_mutex);
                        m_assigned.push_back(static_cast<int>(message->value));
                    }
                    m_changed.notify_one();
                } else if (message->tag == Tag::wait) {
                    --requested;
                    next_request = Clock::now() + retry_interval;
                } else if (message->tag == Tag::stop) {
                    stop_received = true;
                }
            }
            const auto now = Clock::now();
            const bool signalled =
                m_options.stop_requested != nullptr && m_options.stop_requested->load();
            if (seconds_between(last_heard, now) > m_timeout_s) {
                m_lost_coordinator = true;
                m_mpi.peer_lost();
            }
            if (signalled || m_lost_coordinator) {
                m_stop_cases = true;
                stop_received = true;
            }
            int idle = 0;
            bool all_idle = false;
            for (const int i : take_finished(idle, all_idle)) {
                m_mpi.send(0, Tag::result, i);
            }
            if (stop_received && all_idle) {
                return;
            }
            if (!stop_received && now >= next_request) {
                for (; requested < idle; ++requested) {
                    m_mpi.send(0, Tag::request);
                }
            }
            if (now - last_heartbeat >= heartbeat_interval) {
                last_heartbeat = now;
                m_mpi.send(0, Tag::heartbeat);
            }
            std::this_thread::sleep_for(poll_interval);
        }
    }

    /// The cases finished since the last call; `idle`: threads with nothing assigned;
    /// `all_idle`: nothing assigned or running at all.
    std::vector<int> take_finished(int& idle, bool& all_idle) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        std::vector<int> finished(m_finished.begin(), m_finished.end());
        m_finished.clear();
        idle = m_idle - static_cast<int>(m_assigned.size());
        all_idle = m_assigned.empty() && m_busy == 0;
        return finished;
    }

    void execute_assigned() {
        while (true) {
            int i = 0;
            {
                std::unique_lock<std::mutex> lock(m_mutex);
                m_changed.wait(lock, [this] { return m_shutdown || !m_assigned.empty(); });
                if (m_assigned.empty()) {
                    return;
                }
                i = m_assigned.front();
                m_assigned.pop_front();
                --m_idle;
                ++m_busy;
            }
            // The basis is rank 0's, read from the shared cache; the bed is settled by the first
            // case that needs it (rank 0 never hands out two that would settle one bed at once).
            const std::vector<int> one = {i};
            const std::vector<CasePreparation> ready = prepare_cases(m_cases, one, {});
            const SweepRow row = execute_case(m_cases[static_cast<std::size_t>(i)], m_sweep_dir,
                                              ready[static_cast<std::size_t>(i)], &m_stop_cases);
            const std::lock_guard<std::mutex> lock(m_mutex);
            m_finished.push_back(i);
            ++m_run;
            m_completed += row.completed() ? 1 : 0;
            ++m_idle;
            --m_busy;
        }
    }

    const std::vector<SweepCase>& m_cases;
    const fs::path& m_sweep_dir;
    const SweepRunOptions& m_options;
    MpiSession& m_mpi;
    const Real m_timeout_s;
    std::atomic<bool> m_stop_cases{false};
    bool m_lost_coordinator = false;

    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<int> m_assigned;
    std::vector<int> m_finished;
    int m_idle = 0;  ///< threads not running a case
    int m_busy = 0;
    int m_run = 0;
    int m_completed = 0;
    bool m_shutdown = false;
};

}  // namespace

SweepOutcome run_sweep_on_ranks(const SweepConfig& sweep, const std::vector<SweepCase>& cases,
                                const fs::path& sweep_dir, const SweepRunOptions& options,
                                MpiSession& mpi, const DistributedSweepOptions& distributed) {
    if (mpi.rank() == 0) {
        return Coordinator(sweep, cases, sweep_dir, options, mpi, distributed).run();
    }
    return Worker(cases, sweep_dir, options, mpi, distributed).run();
}

}  // namespace pdamp

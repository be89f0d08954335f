#include "pdamp/core/process.hpp"

#include <unistd.h>

namespace pdamp {
namespace {

ProcessRole& role() {
    static ProcessRole instance = [] {
        ProcessRole r;
        char host[256] = {};
        r.host = ::gethostname(host, sizeof(host) - 1) == 0 ? host : "unknown-host";
        return r;
    }();
    return instance;
}

}  // namespace

const ProcessRole& process_role() {
    return role();
}

void set_process_rank(int rank, int ranks) {
    role().rank = rank;
    role().ranks = ranks;
}

std::string process_identity() {
    const ProcessRole& r = role();
    std::string identity = r.host + ":" + std::to_string(::getpid());
    if (r.ranks > 1) {
        identity += ":rank " + std::to_string(r.rank);
    }
    return identity;
}

}  // namespace pdamp

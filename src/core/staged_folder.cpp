#include "pdamp/core/staged_folder.hpp"

#include <atomic>
#include <string>
#include <unistd.h>

#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// A name no other staging folder of this or another process takes.
fs::path sibling(const fs::path& destination, std::string_view kind) {
    static std::atomic<unsigned> counter{0};
    const fs::path absolute = fs::absolute(destination).lexically_normal();
    const fs::path name =
        absolute.has_filename() ? absolute.filename() : absolute.parent_path().filename();
    const fs::path parent =
        absolute.has_filename() ? absolute.parent_path() : absolute.parent_path().parent_path();
    return parent / ("." + name.string() + "." + std::string(kind) + "-" +
                     std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

}  // namespace

void check_results_folder(const fs::path& folder, std::string_view option) {
    std::error_code error;
    const fs::file_status status = fs::status(folder, error);
    if (status.type() == fs::file_type::not_found) {
        return;
    }
    const std::string head = std::string(option) + " " + folder.string() + ": ";
    if (status.type() != fs::file_type::directory) {
        throw InputError(head + "exists and is not a folder");
    }
    if (fs::is_empty(folder, error)) {
        return;
    }
    for (const char* marker :
         {"case.toml", "summary.json", "modes.json", "contact.json", "sweep.csv"}) {
        if (fs::exists(folder / marker, error)) {
            return;
        }
    }
    throw InputError(head +
                     "holds files that are not pdamp results; the command replaces its results "
                     "folder as a whole: give a new or empty folder");
}

StagedFolder::StagedFolder(fs::path destination)
    : m_destination(std::move(destination)), m_staging(sibling(m_destination, "partial")) {
    std::error_code error;
    fs::create_directories(m_staging, error);
    if (error) {
        throw RunError("cannot create the results folder '" + m_staging.string() +
                       "': " + error.message());
    }
}

StagedFolder::~StagedFolder() {
    if (!m_committed) {
        std::error_code ignored;
        fs::remove_all(m_staging, ignored);
    }
}

void StagedFolder::commit() {
    std::error_code error;
    fs::path earlier;
    if (fs::exists(m_destination, error)) {
        earlier = sibling(m_destination, "replaced");
        fs::rename(m_destination, earlier, error);
        if (error) {
            throw RunError("cannot move the earlier results '" + m_destination.string() +
                           "' aside: " + error.message() + "; this run's are in " +
                           m_staging.string());
        }
    }
    fs::rename(m_staging, m_destination, error);
    if (error) {
        throw RunError("cannot move the results to '" + m_destination.string() +
                       "': " + error.message() + "; they are in " + m_staging.string() +
                       (earlier.empty() ? "" : ", the earlier ones in " + earlier.string()));
    }
    m_committed = true;
    if (!earlier.empty()) {
        fs::remove_all(earlier, error);  // only the earlier run's results: checked at start
    }
}

}  // namespace pdamp

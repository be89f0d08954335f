#pragma once
// A results folder written as a whole. A command writes its outputs into a fresh staging
// folder beside the destination; commit() then puts it in the destination's place (the earlier
// results there, if any, are removed), so a folder never mixes two runs, and a command that
// dies midway (or refuses its input after some work) leaves the earlier results as they were.
//
//     check_results_folder(out, "--out");              // before any work
//     StagedFolder folder(out);
//     write_outputs(folder.path());                    // summary.json, timeseries.csv, vtk/...
//     folder.commit();                                 // now `out` holds this run alone
//
// The staging folder is "<parent>/.<name>.partial-<pid>-<n>"; one that a killed process left
// behind holds nothing anyone reads and may be deleted.

#include <filesystem>
#include <string_view>

namespace pdamp {

/// InputError naming `option` unless `folder` is absent, an empty folder, or a folder of pdamp
/// results (it holds case.toml, summary.json, modes.json, contact.json or sweep.csv): a
/// command replaces what its folder held, and must never replace anything else.
void check_results_folder(const std::filesystem::path& folder, std::string_view option);

class StagedFolder {
  public:
    /// Creates the staging folder (RunError if it cannot).
    explicit StagedFolder(std::filesystem::path destination);
    StagedFolder(const StagedFolder&) = delete;
    StagedFolder& operator=(const StagedFolder&) = delete;
    /// Removes the staging folder unless committed.
    ~StagedFolder();

    /// Where the outputs go until commit().
    [[nodiscard]] const std::filesystem::path& path() const { return m_staging; }
    [[nodiscard]] const std::filesystem::path& destination() const { return m_destination; }

    /// Moves the staging folder to the destination, replacing what was there. RunError if a
    /// rename fails (the earlier results are then kept, under their own name).
    void commit();

  private:
    std::filesystem::path m_destination;
    std::filesystem::path m_staging;
    bool m_committed = false;
};

}  // namespace pdamp

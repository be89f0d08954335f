#include "pdamp/study/case_run.hpp"

#include <memory>
#include <mutex>
#include <optional>

#include "pdamp/core/staged_folder.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/io/run_vtk.hpp"
#include "pdamp/modal/offline_stage.hpp"

namespace pdamp {

CaseRun run_case(const CaseConfig& config, const std::filesystem::path& folder, RunOptions options,
                 const std::function<void(const std::string&)>& note,
                 const Provenance& provenance) {
    // The outputs go to a staging folder that replaces `folder` at the end: the folder never
    // mixes two runs, and an exception (a case refused after the basis) leaves it as it was.
    StagedFolder staged(folder);
    // VTK frames need the modes on the plate's top face, which the cached basis does not keep:
    // the offline stage is run again for them, one case at a time, so that CHOLMOD and the
    // BLAS (which set their thread count process-wide) never run from two sweep workers.
    std::unique_ptr<RunVtkWriter> vtk;
    if (config.output.vtk_interval > 0.0) {
        if (note) {
            note("vtk: computing the plate's surface modes");
        }
        static std::mutex offline_stage;
        std::optional<ContainerGeometry> container;
        if (config.container) {
            container = ContainerGeometry::from_config(*config.container);
        }
        {
            const std::lock_guard<std::mutex> lock(offline_stage);
            vtk = std::make_unique<RunVtkWriter>(staged.path() / "vtk",
                                                 plate_surface(compute_modes(config)), container);
        }
        options.frame_interval_s = config.output.vtk_interval;
        options.frame = [&vtk](Real time_s, const DemWorld& world, const PlateModel& plate) {
            vtk->write_frame(time_s, world, plate);
        };
    }
    CaseRun run;
    run.result = run_impact(config, options);
    run.files = write_run_outputs(staged.path(), config, run.result, provenance);
    vtk.reset();
    staged.commit();
    run.files.summary = folder / run.files.summary.filename();
    run.files.timeseries = folder / run.files.timeseries.filename();
    run.files.damping_per_cycle = folder / run.files.damping_per_cycle.filename();
    run.files.damping_vs_amplitude = folder / run.files.damping_vs_amplitude.filename();
    return run;
}

}  // namespace pdamp

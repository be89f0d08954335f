pdamp_add_module(study
    SOURCES case_run.cpp mpi_session.cpp point_comparison.cpp sweep_case.cpp sweep_config.cpp
            sweep_design.cpp sweep_mpi.cpp sweep_plan.cpp sweep_pool.cpp sweep_results.cpp
            sweep_runner.cpp sweep_summary.cpp sweep_table.cpp
    PUBLIC_DEPS pdamp::config pdamp::sim pdamp::io pdamp::analysis
    PRIVATE_DEPS tomlplusplus::tomlplusplus fmt::fmt Threads::Threads)
# MPI stays inside mpi_session.cpp: nothing else includes mpi.h.
if(MPI_CXX_FOUND)
    target_link_libraries(pdamp_study PRIVATE MPI::MPI_CXX)
    set_source_files_properties(mpi_session.cpp PROPERTIES COMPILE_DEFINITIONS PDAMP_HAVE_MPI=1)
else()
    set_source_files_properties(mpi_session.cpp PROPERTIES COMPILE_DEFINITIONS PDAMP_HAVE_MPI=0)
endif()

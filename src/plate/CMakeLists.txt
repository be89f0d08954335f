pdamp_add_module(plate
    SOURCES rigid_plate.cpp rayleigh.cpp plate_damping.cpp damped_oscillator.cpp
            impact_residual_kernel.cpp modal_plate.cpp full_plate.cpp make_plate.cpp
            effective_field.cpp surrogate_plate.cpp coupled_modes.cpp
    PUBLIC_DEPS pdamp::dem pdamp::modal)
# The sub-step interpolation has an AVX2 clone (modal_plate.cpp); no FMA contraction, so that
# every clone gives the same bits.
set_source_files_properties(modal_plate.cpp damped_oscillator.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

pdamp_add_module(dem
    SOURCES contact_law.cpp hertz.cpp time_step.cpp binary_collision.cpp
            particles.cpp neighbour_list.cpp pair_contacts.cpp wall_candidates.cpp container.cpp
            fill.cpp world.cpp detail/pair_pass.cpp detail/wall_pass.cpp settle.cpp
            rolling_stop.cpp
    PUBLIC_DEPS pdamp::core pdamp::config
    PRIVATE_DEPS fmt::fmt)
# The DEM contact passes and integrator: sqrt without errno lets the compiler share repeated
# square roots and drop the ones whose results a loop does not use (no pdamp code reads errno).
# Their loops are cloned for AVX2 and AVX-512 (with FMA): no contraction into FMA, so that
# every clone, and the scalar code, gives the same bits. Short loops that copy or fill
# lanes stay loops (not memcpy or memset calls, which cost more than a window's few lanes:
# memcpy took 1.8 % of a settled bed's step when the passes copied the history into lanes).
set_source_files_properties(world.cpp detail/pair_pass.cpp detail/wall_pass.cpp PROPERTIES
                            COMPILE_OPTIONS
                            "-fno-math-errno;-ffp-contract=off;-fno-tree-loop-distribute-patterns")
# The batched contact law (contact_forces): without trapping math GCC turns its selects into
# blends and runs the loop in SIMD lanes; neither option changes a result (IEEE values, no
# contraction into FMA: the batch equals contact_force() bit for bit). The zeros CDT stores
# into the rolling history stay in the loop (not three memset calls per batch).
set_source_files_properties(contact_law.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-fno-trapping-math;-ffp-contract=off;-fno-tree-loop-distribute-patterns")
# neighbour_list.cpp's displacement check is cloned like world.cpp's loops: no contraction, so
# that the lists are rebuilt at the same steps on every processor (pair_contacts.cpp and
# wall_candidates.cpp likewise).
set_source_files_properties(neighbour_list.cpp pair_contacts.cpp wall_candidates.cpp PROPERTIES
                            COMPILE_OPTIONS
                            "-ffp-contract=off")

# One plugin library holding every dp3d style. LAMMPS loads each '*plugin.so'
# of the directories on LAMMPS_PLUGIN_PATH; the name must end in 'plugin'.
add_library(dp3dplugin MODULE dp3d_plugin.cpp pair_dp3d.cpp fix_dp3d_box.cpp fix_dp3d_halt.cpp
            fix_dp3d_timestep.cpp fix_dp3d_mass_scale.cpp fix_dp3d_wall_affine.cpp fix_dp3d_object.cpp fix_dp3d_local_density.cpp
            fix_dp3d_velocity_reset.cpp fix_dp3d_imposed.cpp fix_dp3d_bond_reach.cpp
            compute_dp3d_state.cpp compute_dp3d_solid.cpp compute_dp3d_contacts.cpp
            compute_dp3d_kinetic_energy.cpp compute_dp3d_force_error.cpp
            compute_dp3d_material_stress.cpp compute_dp3d_particle_virial.cpp
            compute_dp3d_radical_cell.cpp pair_dp3d_bonds.cpp pair_dp3d_sinter.cpp
            fix_dp3d_viscous_solve.cpp
            compute_dp3d_bond_breaks.cpp)
set_target_properties(dp3dplugin PROPERTIES PREFIX "" SUFFIX ".so"
                      CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_VISIBILITY_PRESET default)
target_include_directories(dp3dplugin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${LAMMPS_INCLUDE_DIR} ${MPI_INCLUDE_DIR})
target_compile_definitions(dp3dplugin PRIVATE LAMMPS_SMALLBIG
                           DP3D_LAMMPS_VERSION="${DP3D_LAMMPS_VERSION}")
# -fno-math-errno: sqrt and exp need not set errno, so sqrt compiles to one instruction
# (the results are the same bits; 3 % fewer instructions in the large_dens pair)
target_compile_options(dp3dplugin PRIVATE -O3 -fno-math-errno -Wall -fno-semantic-interposition)
# Symbols of liblammps resolve when LAMMPS dlopen()s the plugin: no link needed.
install(TARGETS dp3dplugin LIBRARY DESTINATION dp3d_lmp)

# dem_lammps: the MAIC device on LAMMPS's library, one simulation over MPI ranks (issue 19;
# docs/dem_lammps.md). Built only with MAIC_WITH_LAMMPS. The engine reuses the dem engine's
# device description (Params), placement and contact coefficients; the plugin layer reuses
# dem.device's parameters, run loop and tables (maic_dem_layer), so both backends start from
# the same numbers and write the same tables.
maic_physics_plugin(dem_lammps ENGINE_LINK maic_dem_engine LAMMPS::lammps MPI::MPI_CXX
                    PLUGIN_LINK maic_dem_layer)

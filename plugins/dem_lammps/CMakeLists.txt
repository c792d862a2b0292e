# dem.lammps: the MAIC device on LAMMPS's library, one simulation over MPI ranks (issue 19;
# docs/dem_lammps.md). Built only with MAIC_WITH_LAMMPS. The engine reuses the dem engine's
# device description (Params), placement and contact coefficients, so both backends start from
# the same numbers.
maic_physics_plugin(dem_lammps ENGINE_LINK maic_dem_engine LAMMPS::lammps MPI::MPI_CXX)

# The materials library: named records of material data (density, moduli, surface energies, ...)
# in one YAML file that every plugin which reads materials shares, because plugins may not depend
# on each other (docs/architecture.md). It ships next to the plugin modules as
# <plugin dir>/materials/materials.yaml; the plugins declare it as a record file of the
# `materials` collection (Library::record_files), so that the core resolves the material keys of
# a workflow's particles: section against it, and impact reads it for its material parameters.
configure_file(materials.yaml ${MAIC_BUILD_PLUGIN_DIR}/materials/materials.yaml COPYONLY)
install(FILES materials.yaml DESTINATION ${MAIC_INSTALL_PLUGIN_DIR}/materials)

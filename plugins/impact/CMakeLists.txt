# Contact mechanics and adhesion of a guest on a host (thesis chapter 3, section 4.4.1).
maic_physics_plugin(impact ENGINE_LINK maic::contact)
if(TARGET maic_plugin_impact)
  # The materials file ships next to the plugin module.
  configure_file(materials.yaml ${MAIC_BUILD_PLUGIN_DIR}/impact/materials.yaml COPYONLY)
  install(FILES materials.yaml DESTINATION ${MAIC_INSTALL_PLUGIN_DIR}/impact)
endif()

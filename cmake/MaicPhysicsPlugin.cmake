# maic_physics_plugin(<name> [OPENMP] [SHARED_LAYER] [ENGINE_LINK <libs>...] [PLUGIN_LINK <libs>...])
# The layout every physics plugin folder follows (docs/architecture.md): engine/*.cpp become the
# static library maic_<name>_engine (plain C++, no framework includes, testable alone), and,
# once plugin.cpp exists, plugin.cpp + plugin/*.cpp become the module <name>.so on the core API.
# SHARED_LAYER: plugin/*.cpp become the static library maic_<name>_layer instead, which the
# module links and another plugin may link too (dem_lammps takes dem.device's parameters and
# tables from maic_dem_layer). PLUGIN_LINK: more libraries for the module (or the layer).
function(maic_physics_plugin name)
  cmake_parse_arguments(ARG "OPENMP;SHARED_LAYER" "" "ENGINE_LINK;PLUGIN_LINK" ${ARGN})
  file(GLOB engine_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
  if(engine_sources)
    set(engine maic_${name}_engine)
    add_library(${engine} STATIC ${engine_sources})
    target_include_directories(${engine} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_features(${engine} PUBLIC cxx_std_20)
    if(ARG_ENGINE_LINK)
      target_link_libraries(${engine} PUBLIC ${ARG_ENGINE_LINK})
    endif()
    if(ARG_OPENMP AND MAIC_WITH_OPENMP)
      target_link_libraries(${engine} PUBLIC OpenMP::OpenMP_CXX)
    endif()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin.cpp)
    file(GLOB plugin_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp)
    if(ARG_SHARED_LAYER)
      set(layer maic_${name}_layer)
      add_library(${layer} STATIC ${plugin_sources})
      target_include_directories(${layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${layer} PUBLIC maic::core maic_${name}_engine maic::schemas
                            ${ARG_PLUGIN_LINK})
      set_target_properties(${layer} PROPERTIES CXX_VISIBILITY_PRESET hidden
                            VISIBILITY_INLINES_HIDDEN ON)
      maic_add_plugin(${name} SOURCES plugin.cpp LINK ${layer})
    else()
      maic_add_plugin(${name} SOURCES plugin.cpp ${plugin_sources}
                      LINK maic_${name}_engine maic::schemas ${ARG_PLUGIN_LINK})
    endif()
  endif()
endfunction()

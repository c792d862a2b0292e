# Contact mechanics of two spheres (Hertz, DMT, JKR, Maugis–Dugdale, Maugis–Pollock) and their
# elastic constants: pure functions, no framework. One place for these equations, linked by
# every scale that needs them (impact's adhesion, md's neck estimate, coating's contact areas),
# because plugins may not depend on each other (docs/architecture.md).
add_library(maic_contact STATIC src/elastic.cpp src/spheres.cpp src/hertz_impact.cpp
            src/finite_strain.cpp src/yield.cpp src/guest_layer.cpp src/sticking.cpp
            src/impact_forces.cpp)
add_library(maic::contact ALIAS maic_contact)
target_include_directories(maic_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(maic_contact PUBLIC cxx_std_20)

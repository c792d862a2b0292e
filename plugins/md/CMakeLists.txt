# Lennard-Jones molecular dynamics of nanoparticle collisions (thesis chapter 2). The engine
# links the shared contact laws (libs/contact) for its continuum adhesion estimates (JKR, DMT,
# Maugis-Dugdale, Hamaker) instead of copying them.
maic_physics_plugin(md OPENMP ENGINE_LINK maic::contact)

# The AVX2 and AVX-512 kernels alone are compiled for their instruction sets (picked at run time
# after a CPU check, engine/core_cluster.cpp); no FMA contraction, so their rounding is what the
# source says.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(engine/cluster_kernel_avx2.cpp
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  set_source_files_properties(engine/cluster_kernel_avx512.cpp
                              PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma;-ffp-contract=off")
endif()

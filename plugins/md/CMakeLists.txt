# Lennard-Jones molecular dynamics of nanoparticle collisions (thesis chapter 2). The engine
# links the shared contact laws (libs/contact) for its continuum adhesion estimates (JKR, DMT,
# Maugis-Dugdale, Hamaker) instead of copying them.
maic_physics_plugin(md OPENMP ENGINE_LINK maic::contact)

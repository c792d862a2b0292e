maic: 1
name: md-section-2-2
doc: >
  Thesis sec. 2.2 with md.collision: two 336-molecule argon particles at rest, "4 Angstrom apart"
  read as the distance of the closest molecules (gap_between: atoms; 4e-10 m / 3.44e-10 m =
  1.1628 sigma; the D/2 spheres then overlap, docs/errata.md 5). They attract, approach and form a neck.
  Observables: history.force_x (the x force on particle 1 from particle 2; the thesis averages it
  over tau = 1 to 200: 1.35 epsilon/sigma = 7e-12 N) and history.neck_diameter at the end (thesis
  MD: 1.1 nm; JKR corrected 1.37 nm, docs/errata.md I11). 40000 steps of 0.005 tau = 200 tau.
  The node's `adhesion` table puts the continuum theories next to the measurement, computed for
  the particles' own material, the zero-temperature LJ crystal of the engine's potential (E, nu
  from its elastic constants, w = 2 gamma of its (111) facet, A = pi^2 C rho^2; meta gives the
  sources): the JKR zero-load neck (libs/contact jkr_contact_radius_zero_load; also DMT and
  Maugis-Dugdale at the Tabor parameter) next to the measured neck, and the mean attraction
  during the approach (start to the largest approach speed) next to Hamaker's A R/(12 D^2) with
  D the closest-molecule distance, as the thesis reads it.
  Run: maic run workflows/md_section_2_2.yaml -o out
seed: 1
nodes:
  attraction:
    plugin: md.collision
    params:
      molecules: 336
      velocity: 0 m/s
      gap_between: atoms
      gap_sigma: 1.1628      # 4 Angstrom between the closest molecules
      steps: 40000           # 200 tau: the thesis's averaging window tau = 1 to 200
      window_steps: 5000
      sample_every: 1        # every step: the thesis window tau = 1 to 200 may be read as steps 1-200
      max_extensions: 0      # the history is the result; the outcome is reported as reached

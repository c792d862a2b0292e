maic: 1
name: md-size-ladder
doc: >
  The MD size ladder that calibrates and tests the continuum sticking law (docs/sticking.md,
  issue 13 part 2): the head-on critical sticking velocity of two equal LJ argon nanoparticles
  at 9 sizes, 13 to 26000 molecules (D = 3.83 to 36.9 sigma, 1.32 to 12.7 nm, 9.6x; D = 2 R_max
  + sigma), each at two lattice orientations, next to Thornton & Ning's V_s for spheres of the LJ
  crystal's own E*, density and interface work of adhesion (the v_law column, libs/contact
  sticking.hpp). The event is head-on stick/bounce: full-strength LJ spheres do not bounce
  head-on (they stick until they fragment; Nietiadi & Urbassek, Sci. Rep. 12 (2022) 10486), so
  molecules of different particles interact with epsilon_12 = 0.1 epsilon (that group's device
  for head-on bouncing) and the interface work of adhesion is 0.1 w(111). The particles are
  cold (the law is for T = 0: at the thesis's 0.0125 epsilon per molecule their thermal energy
  is hundreds of times the impact energy near v_crit), so the equilibration seeds barely matter
  and the spread comes from the lattice orientation: the contact of two faceted crystals
  changes v_crit several-fold with the orientation (angle 0, the parallel lattices, gives
  facets in on-top registry and a further factor 3-20 lower; docs/sticking.md). Each
  (size, orientation) bisects on the impact speed to 10 %, from the law (v_low_law,
  v_high_law); undecided runs are no bracket end. impact.sticking_law (node fit) fits the
  prefactor and exponent on the sizes of at least 100 molecules and applies them to the
  200 nm alumina guest on PMMA.
  Long: about 45 minutes at 1 thread for the node ladder, and about 2 h 20 min of 2 cores for
  ladder_large (26000 molecules; measured 2026-12-20). Run: bench/md/sticking_ladder.sh build/maic OUT
  (ctest label long), or maic run workflows/md_size_ladder.yaml -o OUT -j 1 -t 1.
seed: 1
nodes:
  ladder:
    plugin: md.critical_velocity
    params:
      epsilon_12: 0.1      # weak cross attraction: head-on bouncing (Nietiadi & Urbassek 2022)
      target_ke: 1.0e-5    # cold particles (T ~ 7e-6 epsilon/k_B): the law is for T = 0
      seeds: 1             # cold particles: the seeds barely differ; the orientations do
      tolerance: 0.1
      v_low_law: 1.0       # first run at the law's V_s
      v_high_law: 2.0
      max_runs: 12
      dt_tau: 0.01         # gentle impacts of cold particles; the NVE drift check guards it
      steps: 8000          # contact window after the free-flight approach: 80 tau
      window_steps: 2000
      extension_steps: 4000
      max_extensions: 8
      open_brackets: report  # an orientation that never sticks is a result, not an error
    sweep:
      molecules: [13, 40, 135, 250, 430, 800, 1400, 4400]
      angle: [0.3, 0.7]    # two lattice orientations per size (rad; particle 2 at -angle)
  ladder_large:
    # The decade's end: 26000 molecules (D = 36.9 sigma, 9.6x the 13-molecule particle). Same
    # settings as the ladder but bisected to 20 %: one collision run costs ~20 CPU-minutes
    # (docs/sticking.md): this node took 9 runs, about 2 h 20 min of 2 cores. A separate node so that the ladder's
    # 16 cached instances stay reusable; io.concat joins the two tables for the fit.
    plugin: md.critical_velocity
    params:
      epsilon_12: 0.1
      target_ke: 1.0e-5
      seeds: 1
      tolerance: 0.2
      v_low_law: 1.0
      v_high_law: 2.0
      max_runs: 12
      dt_tau: 0.01
      steps: 8000
      window_steps: 2000
      extension_steps: 4000
      max_extensions: 8
      open_brackets: report
    sweep:
      molecules: [26000]
      angle: [0.3, 0.7]
  all_sizes:
    plugin: io.concat
    inputs: {first: ladder.critical_velocity, second: ladder_large.critical_velocity}
  all_seeds:
    plugin: io.concat
    inputs: {first: ladder.seeds, second: ladder_large.seeds}
  all_runs:
    plugin: io.concat
    inputs: {first: ladder.runs, second: ladder_large.runs}
  fit:
    plugin: impact.sticking_law
    params: {guest: alumina, host: pmma, guest_radius: 100 nm, host_radius: 100 um,
             fit_min_molecules: 100}
    inputs: {ladder: all_sizes.table, ladder_seeds: all_seeds.table}
  fit_csv:
    plugin: io.write_csv
    params: {path: md_size_ladder_fit.csv, precision: 6}
    inputs: {table: fit.ladder_fit}
  calibration_csv:
    plugin: io.write_csv
    params: {path: md_size_ladder_calibration.csv, precision: 6}
    inputs: {table: fit.calibration}
  law_csv:
    plugin: io.write_csv
    params: {path: md_size_ladder_guest.csv, precision: 6}
    inputs: {table: fit.critical_velocity}
  ladder_csv:
    plugin: io.write_csv
    params: {path: md_size_ladder.csv, precision: 6}
    inputs: {table: all_sizes.table}
  seeds_csv:
    plugin: io.write_csv
    params: {path: md_size_ladder_seeds.csv, precision: 6}
    inputs: {table: all_seeds.table}
  runs_csv:
    plugin: io.write_csv
    params: {path: md_size_ladder_runs.csv, precision: 6}
    inputs: {table: all_runs.table}

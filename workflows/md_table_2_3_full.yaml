maic: 1
name: md-table-2-3-full
doc: >
  Thesis Table 2.3 at the thesis's sizes: the LJ binding energies epsilon, epsilon/5,
  epsilon/10 and epsilon/100 (argon, Table 2.1; sigma and m fixed) for the six particle sizes of
  sec. 2.1 (152, 240, 312, 336, 532 and 1004 molecules per particle).
  base_velocity: the outcome of a head-on collision at the base velocity, the thesis's 1.816e11
  read as sigma/s = 62.5 m/s (docs/errata.md 5, I6), for every size and epsilon; its adhesion table
  puts the final neck next to the JKR zero-load estimate of each size.
  v_crit: the critical velocity for the 336-molecule particles (the size of sec. 2.1.2) at the
  offset at which the thesis saw separation at 10x the base velocity, 0.75 D, for each epsilon,
  3 seeds, 5 %. The same SI start (3 and 60 m/s; v_high doubles while it sticks) for every
  epsilon, so the four bisections take different paths: the engine's exact scaling v_crit ∝
  sqrt(epsilon/m) (all run inputs are reduced) then shows as v_crit(epsilon/k) sqrt(k) agreeing
  within the bisection tolerance and the seeds' band. (A high start such as 600 m/s is 37
  sqrt(epsilon/m) at epsilon/100: atoms move 0.19 sigma per step and the drift monitor stops the
  run.)
  Long: ~1 CPU hour. Run: bench/md/md_long_runs.sh build/maic table_2_3_full OUT (ctest label
  long) or maic run workflows/md_table_2_3_full.yaml -o OUT; tables: OUT/md_table_2_3_*.csv.
seed: 1
nodes:
  base_velocity:
    plugin: md.collision
    params:
      velocity: 62.5 m/s
    sweep:
      epsilon: [1.725e-21 J, 3.45e-22 J, 1.725e-22 J, 1.725e-23 J]
      molecules: [152, 240, 312, 336, 532, 1004]
  v_crit:
    plugin: md.critical_velocity
    params:
      molecules: 336
      offset: 0.75
      seeds: 3
      tolerance: 0.05
      v_low: 3 m/s        # 0.019 sqrt(epsilon/m) at epsilon, 0.19 at epsilon/100
      v_high: 60 m/s      # 0.37 at epsilon (doubled while it sticks), 3.7 at epsilon/100
      max_runs: 20
    sweep:
      epsilon: [1.725e-21 J, 3.45e-22 J, 1.725e-22 J, 1.725e-23 J]
  outcome_csv:
    plugin: io.write_csv
    params: {path: md_table_2_3_outcome.csv, precision: 6}
    inputs: {table: base_velocity.outcome}
  adhesion_csv:
    plugin: io.write_csv
    params: {path: md_table_2_3_adhesion.csv, precision: 6}
    inputs: {table: base_velocity.adhesion}
  v_crit_csv:
    plugin: io.write_csv
    params: {path: md_table_2_3_vcrit.csv, precision: 6}
    inputs: {table: v_crit.critical_velocity}
  seeds_csv:
    plugin: io.write_csv
    params: {path: md_table_2_3_seeds.csv, precision: 6}
    inputs: {table: v_crit.seeds}

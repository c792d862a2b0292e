maic: 1
name: md-vcrit-map
doc: >
  The critical sticking velocity of two argon LJ nanoparticles (thesis ch. 2) against the
  impact offset, for two of the thesis's sizes (152 and 336 molecules per particle): the map
  behind the thesis's sec. 2.1.2 findings (offset collisions separate at high velocity, head-on
  ones stick) and the sticking criterion of the coating model. Each cell bisects on the impact
  velocity for 3 equilibration seeds to 5 % and reports the mean, the band of the seeds' final
  brackets and the spread of their v_crit (docs/modelling-notes.md "MD": v_crit is a band of about +-5 %, so one
  seed is not enough). Offsets are fractions of D = 2 R_max + sigma; with the 2.5 sigma cutoff
  the particles stop interacting beyond about 1.07 D, so the thesis's 1.2 D is out of range
  here. Head-on (offset 0) collisions of these cold particles coalesce until they fragment, which
  is a different transition, and are left out. The run length of each collision adapts to the
  time needed to close the gap (md.collision "steps" is the contact window after it).
  Long: ~1-2 CPU hours. Run: bench/md/md_long_runs.sh build/maic vcrit_map OUT (ctest label long)
  or maic run workflows/md_vcrit_map.yaml -o OUT; tables: OUT/md_vcrit_map*.csv.
seed: 1
nodes:
  map:
    plugin: md.critical_velocity
    params:
      seeds: 3
      tolerance: 0.05
      v_low: 150 m/s      # halved while it does not stick
      v_high: 300 m/s     # doubled while it sticks
      max_runs: 20
    sweep:
      molecules: [152, 336]
      offset: [0.25, 0.5, 0.75, 1.0]
  map_csv:
    plugin: io.write_csv
    params: {path: md_vcrit_map.csv, precision: 6}
    inputs: {table: map.critical_velocity}
  seeds_csv:
    plugin: io.write_csv
    params: {path: md_vcrit_map_seeds.csv, precision: 6}
    inputs: {table: map.seeds}
  runs_csv:
    plugin: io.write_csv
    params: {path: md_vcrit_map_runs.csv, precision: 6}
    inputs: {table: map.runs}

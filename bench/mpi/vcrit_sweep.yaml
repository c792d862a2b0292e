maic: 1
name: vcrit-sweep-16
doc: >
  The MPI benchmark of issue 7 (bench/mpi/sweep_bench.sh): 16 md.critical_velocity instances, a
  v_crit map of 55-molecule LJ particles over 16 impact offsets from 0 to 0.75 D. Instances differ
  in cost (the bisection needs more runs at some offsets), as a real sweep does.
seed: 1
nodes:
  vcrit:
    plugin: md.critical_velocity
    params: {molecules: 55, seeds: 1, tolerance: 0.2}
    sweep:
      offset: [0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75]

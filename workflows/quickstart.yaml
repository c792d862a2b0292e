maic: 1
name: quickstart-collision-log
doc: >
  The smallest workflow, for a first run of the io plugin: read a collision log written in mixed
  units (as exported by another DEM code), check it against the shared `collisions` columns, and
  write it back in SI. The main job (the coating prediction) is workflows/maic_pmma_alumina.yaml.
  Run: maic run workflows/quickstart.yaml -o out
seed: 1
nodes:
  log:
    plugin: io.read_csv
    params:
      path: data/collision_log_sample.csv
      schema: collisions
      columns: [pair, t_start, duration, normal_velocity, max_normal_force, max_overlap,
                max_tangential_force]
  export:
    plugin: io.write_csv
    params: {path: collisions_si.csv}
    inputs: {table: log.table}

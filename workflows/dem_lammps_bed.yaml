maic: 1
name: dem-lammps-bed
doc: >
  A bed of 400 glass beads (1 mm diameter, Hertz-Mindlin) poured into a 1 x 1 x 2 cm box and
  settling under gravity, the same device on two backends: dem.device (maic's engine) and
  dem_lammps.device (LAMMPS's library, docs/dem_lammps.md), from the same placement (the same
  seed). Both write dem.device's tables; the two collision logs are exported side by side.
  The two agree in distribution, not collision by collision: a settling bed is chaotic and the
  two integrators round differently (LAMMPS damps with the half-step velocity, caps friction its
  own way). About 20 s on one core.
  Run: maic run workflows/dem_lammps_bed.yaml -o out
seed: 1
nodes:
  maic_engine:
    plugin: dem.device
    params: &device  # the device, written once: the lammps node takes the same mapping
      box: {x: 1 cm, y: 1 cm, z: 2 cm}
      species:
        - {name: glass, count: 400, radius: 0.5 mm, density: 2.5 g/cm^3, youngs_modulus: 10 MPa,
           poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
      contact_model: hertz_mindlin
      wall_youngs_modulus: 10 MPa
      wall_poisson_ratio: 0.3
      gravity: 9.81 m/s^2
      insert_height: 2 cm
      settle: 0 s
      duration: 50 ms
      time_step: 1 us
      sample_every: 5 ms
  lammps:
    plugin: dem_lammps.device
    params: *device
  export_maic:
    plugin: io.write_csv
    params: {path: collisions_maic.csv}
    inputs: {table: maic_engine.collisions}
  export_lammps:
    plugin: io.write_csv
    params: {path: collisions_lammps.csv}
    inputs: {table: lammps.collisions}

maic: 1
name: python-small
doc: >
  For the Python module's tests (tests/python): a collision log read in mixed units, a guest on a
  host riding on its host-host collisions swept over two van der Waals separations (tables with
  text and numbers, swept scalars), and the log written back. About a second.
seed: 11
nodes:
  log:
    plugin: io.read_csv
    params: {path: ../../workflows/data/collision_log_sample.csv, schema: collisions}
  bonds:
    plugin: impact.guest_host
    params: {guest: alumina, host: pmma, guest_radius: 100 nm, host_radius: 100 um,
             pairs: [host-host], force_from: dem, load_sharing: single}
    sweep:
      vdw_separation: [0.4 nm, 0.165 nm]
    inputs: {collisions: log.table}
  export:
    plugin: io.write_csv
    params: {path: log_si.csv}
    inputs: {table: log.table}

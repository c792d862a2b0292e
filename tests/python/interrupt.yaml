maic: 1
name: python-interrupt
doc: >
  For the Python module's Ctrl-C test (tests/python/test_interrupt.py): a quick node, then a
  small DEM box run for far longer than the test waits (minutes), which the interrupt cancels.
seed: 3
nodes:
  log:
    plugin: io.read_csv
    params: {path: ../../workflows/data/collision_log_sample.csv, schema: collisions}
  device:
    plugin: dem.device
    params:
      box: {x: 4 mm, y: 4 mm, z: 8 mm}
      species:
        - {name: host, count: 30, radius: 0.4 mm, density: 1.19 g/cm^3,
           restitution: 0.8, friction: 0.4, stiffness: 1000 N/m}
      duration: 100 s
      time_step: 1.5 us
      sample_every: 2 ms

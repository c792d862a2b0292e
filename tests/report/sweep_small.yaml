maic: 1
name: report-sweep
doc: >
  For the report test: swept scalars, each plotted against its swept parameters. The contact-area
  coating time of the sample collision log (milliseconds an instance) swept over three
  parameters (against host_count, one line per host_radius, one figure per window: the time
  spans decades, so both axes are logarithmic) and over two (against patch_count, a text
  parameter, one set of points per host_count; window swept with one value, the same at every
  point).
seed: 5
particles:
  host: {material: pmma}
nodes:
  log:
    plugin: io.read_csv
    params: {path: ../../workflows/data/collision_log_sample.csv, schema: collisions}
  area:
    plugin: coating.contact_area_time
    params: {force_from: dem}
    sweep:
      host_count: [10, 100, 1000, 10000]
      host_radius: [50 um, 100 um]
      window: [5 ms, 10 ms]
    inputs: {collisions: log.table}
  counts:
    plugin: coating.contact_area_time
    params: {force_from: dem, host_radius: 100 um}
    sweep:
      patch_count: [once, both]
      host_count: [100, 1000]
      window: [10 ms]
    inputs: {collisions: log.table}

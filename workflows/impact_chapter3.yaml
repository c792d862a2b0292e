maic: 1
name: impact-chapter3
doc: >
  Thesis chapter 3 (Rogers-Reed impact of an alumina guest on a PMMA host, Table 3.1) and the
  guest-host contact of section 4.4.1. The sample impact of section 3.2 in both formula modes;
  the velocity sweep behind Figs 3.4 and 3.5; guest radius sweeps at 0.001 m/s (Figs 3.6, 3.7)
  and 10 m/s (Figs 3.8, 3.9); and the bonds of a guest riding on the host-host collisions of the
  sample collision log at the two vdW separations of section 4.4.1 (4 and 1.65 Angstrom). Every
  table is also written as CSV into the output directory.
  Run: maic run workflows/impact_chapter3.yaml -o out
  At 0.001 m/s every impact is below psi = 1.14e-3 m/s, so with the corrected formulas r_p and
  H_p are zero at every guest radius; the curves of Figs 3.6 and 3.7 come from the thesis's
  squared negative root (docs/errata.md I16), which the `thesis` sweep reproduces (with warnings).
seed: 1
nodes:
  # Section 3.2: alumina 100 nm on PMMA 100 um at 1 mm/s, yield 15 MPa (the softer, PMMA).
  sample_corrected:
    plugin: impact.rogers_reed
    params: {guest: alumina, host: pmma, guest_radius: 100 nm, host_radius: 100 um,
             velocity: 1 mm/s, formulas: corrected}
  sample_thesis:
    plugin: impact.rogers_reed
    params: {guest: alumina, host: pmma, guest_radius: 100 nm, host_radius: 100 um,
             velocity: 1 mm/s, formulas: thesis}

  # Figs 3.4 and 3.5: 13 log-spaced velocities, 1e-3 to 1e3 m/s (half-decade steps).
  velocity_sweep:
    plugin: impact.rogers_reed
    params: {guest: alumina, host: pmma, guest_radius: 100 nm, host_radius: 100 um}
    sweep:
      velocity: [1e-3 m/s, 3.16228e-3 m/s, 1e-2 m/s, 3.16228e-2 m/s, 0.1 m/s, 0.316228 m/s,
                 1 m/s, 3.16228 m/s, 10 m/s, 31.6228 m/s, 100 m/s, 316.228 m/s, 1000 m/s]

  # Figs 3.6 and 3.7: guest radius 10 nm to 10 um at 0.001 m/s (corrected: all elastic).
  radius_sweep_slow:
    plugin: impact.rogers_reed
    params: {guest: alumina, host: pmma, host_radius: 100 um, velocity: 0.001 m/s}
    sweep:
      guest_radius: [10 nm, 31.6228 nm, 100 nm, 316.228 nm, 1 um, 3.16228 um, 10 um]
  radius_sweep_slow_thesis:
    plugin: impact.rogers_reed
    params: {guest: alumina, host: pmma, host_radius: 100 um, velocity: 0.001 m/s,
             formulas: thesis}
    sweep:
      guest_radius: [10 nm, 31.6228 nm, 100 nm, 316.228 nm, 1 um, 3.16228 um, 10 um]

  # Figs 3.8 and 3.9: the same radii at 10 m/s.
  radius_sweep_fast:
    plugin: impact.rogers_reed
    params: {guest: alumina, host: pmma, host_radius: 100 um, velocity: 10 m/s}
    sweep:
      guest_radius: [10 nm, 31.6228 nm, 100 nm, 316.228 nm, 1 um, 3.16228 um, 10 um]

  # Section 4.4.1: a 100 nm alumina guest on each host-host collision of the sample log, loaded
  # by the log's own peak forces as in the thesis (force_from: dem; the sample has no reduced
  # mass or radius columns to rebuild them from).
  collision_log:
    plugin: io.read_csv
    params: {path: data/collision_log_sample.csv, schema: collisions}
  bonds:
    plugin: impact.guest_host
    params: {guest: alumina, host: pmma, guest_radius: 100 nm, host_radius: 100 um,
             pairs: [host-host], force_from: dem}
    sweep:
      vdw_separation: [0.4 nm, 0.165 nm]
    inputs: {collisions: collision_log.table}

  # CSV copies for plotting.
  csv_sample_corrected:
    plugin: io.write_csv
    params: {path: impact_chapter3/sample_corrected.csv}
    inputs: {table: sample_corrected.impacts}
  csv_sample_thesis:
    plugin: io.write_csv
    params: {path: impact_chapter3/sample_thesis.csv}
    inputs: {table: sample_thesis.impacts}
  csv_velocity_sweep:
    plugin: io.write_csv
    params: {path: impact_chapter3/velocity_sweep.csv}
    inputs: {table: velocity_sweep.impacts}
  csv_radius_sweep_slow:
    plugin: io.write_csv
    params: {path: impact_chapter3/radius_sweep_slow.csv}
    inputs: {table: radius_sweep_slow.impacts}
  csv_radius_sweep_slow_thesis:
    plugin: io.write_csv
    params: {path: impact_chapter3/radius_sweep_slow_thesis.csv}
    inputs: {table: radius_sweep_slow_thesis.impacts}
  csv_radius_sweep_fast:
    plugin: io.write_csv
    params: {path: impact_chapter3/radius_sweep_fast.csv}
    inputs: {table: radius_sweep_fast.impacts}
  csv_bonds:
    plugin: io.write_csv
    params: {path: impact_chapter3/bonds.csv}
    inputs: {table: bonds.bonds}
  csv_bond_summary:
    plugin: io.write_csv
    params: {path: impact_chapter3/bond_summary.csv}
    inputs: {table: bonds.bond_summary}

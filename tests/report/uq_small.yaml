maic: 1
name: report-uq
doc: >
  For the report test: a small Saltelli design over the sticking law's calibration and a
  material's field (impact.sticking_law, milliseconds a point), with uq.sobol's indices and
  convergence, and uq.statistics's values (histogram, CDF) and grouped band.
seed: 3
particles:
  host: {material: pmma, radius: 100 um}
  guest: {material: alumina, radius: 100 nm}
sample:
  design: saltelli
  points: 16
  params:
    sticking.prefactor: {lognormal: {median: 1.0, gsd: 1.2}}
    sticking.exponent: {uniform: [-1.2, -0.7]}
    materials.alumina.surface_energy_dispersive: {uniform: [80 mJ/m^2, 120 mJ/m^2]}
nodes:
  sticking:
    plugin: impact.sticking_law
  median:
    plugin: uq.statistics
    params: {output: v_crit, where: {quantile: 0.5}, bootstrap: 50}
    inputs: {table: sticking.critical_velocity}
  sobol:
    plugin: uq.sobol
    params:
      output: v_crit
      where: {quantile: 0.5}
      bootstrap: 50
      inputs: [sticking.prefactor, sticking.exponent, materials.alumina.surface_energy_dispersive]
    inputs: {table: sticking.critical_velocity}
  band:
    plugin: uq.statistics
    params: {output: v_crit, group_by: quantile, bootstrap: 20}
    inputs: {table: sticking.critical_velocity}

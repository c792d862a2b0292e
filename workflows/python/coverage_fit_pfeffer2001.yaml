maic: 1
name: coverage-fit-pfeffer2001
doc: >
  A component written in Python (plugins/python/coverage_fit.py, docs/writing-plugins.md) on
  measured data: the coverage of 200 um PMMA hosts by 0.2 um alumina guests against MAIC
  processing time (Pfeffer et al. 2001, Fig. 20; workflows/data) fitted with the first-order
  law theta_inf (1 - exp(-t/tau)). Needs a build with the Python bridge (MAIC_WITH_PYTHON).
  A second, an instant of that.
nodes:
  measured:
    plugin: io.read_csv
    params: {path: ../data/pfeffer2001_coverage_time.csv, columns: [t, coverage]}
  fit:
    plugin: coverage_fit.first_order
    params: {coverage_column: coverage}
    inputs: {coverage: measured.table}

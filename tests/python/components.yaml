maic: 1
name: python-components
doc: >
  For the tests of components written in Python (tests/python/test_components.py): a C++ source,
  a Python component, a C++ consumer of its table, and a Python component that raises (its
  failure must leave the rest saved).
seed: 3
nodes:
  src: {plugin: testkit.source, params: {rows: 4}}
  twice: {plugin: pykit.double, params: {factor: 3}, inputs: {samples: src.samples}}
  sum: {plugin: testkit.sum, inputs: {samples: twice.samples}}

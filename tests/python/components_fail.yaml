maic: 1
name: python-component-fails
doc: A Python component that raises, beside a C++ branch that must be saved.
seed: 3
nodes:
  src: {plugin: testkit.source, params: {rows: 4}}
  bad: {plugin: pykit.fail, inputs: {samples: src.samples}}
  sum: {plugin: testkit.sum, inputs: {samples: src.samples}}

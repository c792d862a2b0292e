maic: 1
name: python-component-units
doc: >
  A Python component and a C++ one (testkit.bad_output) that both return a length column in mm
  where their schema says m: the core's error must be the same for both.
nodes:
  w: {plugin: pykit.wrong_units}
  c: {plugin: testkit.bad_output, params: {how: non_si}}

maic: 1
name: python-component-units
doc: A Python component that returns a length column in seconds.
nodes:
  w: {plugin: pykit.wrong_units}

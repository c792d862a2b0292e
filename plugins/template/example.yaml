# Chains the two components of the hello plugin: a ramp of lengths, then y = factor * x + offset.
#   maic validate example.yaml --allow-workflow-plugins   # plugin_path below: trust it
#   maic run example.yaml -o out --allow-workflow-plugins        # writes out/results.h5
#   h5dump -d /nodes/scaled/out/y out/results.h5
maic: 1
name: hello_example
seed: 1
# Relative to this file: the build directory of this project (cmake -B build).
plugin_path: [build]
nodes:
  ramp:
    plugin: hello.constant
    params:
      value: 2 mm
      rows: 4
  scaled:
    plugin: hello.scale_table
    params:
      factor: 2.5
      offset: 1 mm
    inputs:
      in: ramp.ramp

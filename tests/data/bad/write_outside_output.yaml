# expect: :7:20: error: path: '../escape.csv' leaves the output directory; give a path inside it, or set outside_output: true to allow it
# issue 16 (security): io.write_csv wrote outside the output directory
maic: 1
nodes:
  src: {plugin: testkit.source}
  out:
    params: {path: ../escape.csv}
    plugin: io.write_csv
    inputs: {table: src.samples}

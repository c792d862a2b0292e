# expect: :7:32: error: where: a mapping {column: value, ...}, got
# a `where` that is not a mapping would silently analyse every row
maic: 1
nodes:
  src: {plugin: testkit.source}
  stats:
    params: {output: x, where: 5}
    plugin: uq.statistics
    inputs: {table: src.samples}

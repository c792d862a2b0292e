# expect: :13:13: error: 'factor' is already swept upstream and comes with 'foreach: a'; sweep it in one place
maic: 1
nodes:
  s:
    plugin: testkit.source
  a:
    plugin: testkit.scale
    sweep: {factor: [1, 2]}
    inputs: {length: s.total}
  b:
    plugin: testkit.scale
    foreach: a
    sweep: {factor: [3, 4]}
    inputs: {length: a.out}

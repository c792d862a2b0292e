# expect: :5:16: error: node name 'bad\x0aname' may not contain
# issue 16 item 5: a node name with a newline validated, the DAG ran, and results.h5 could not be written
maic: 1
nodes:
  "bad\nname": {plugin: testkit.source}

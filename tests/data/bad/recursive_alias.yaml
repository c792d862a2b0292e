# expect: :4:6: error: nesting deeper than 64 levels (an alias that contains itself, or a runaway structure)
# issue 16: a recursive alias overflowed the stack (SIGSEGV)
maic: 1
doc: &d [*d]
nodes:
  a: {plugin: io.concat}

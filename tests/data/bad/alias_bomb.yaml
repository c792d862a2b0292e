# expect: :4:26: error: the document expands to more than 100000 values (aliases that multiply each other)
# issue 16: aliases of aliases (a "billion laughs" of 7 levels: 10^7 values) took 10 s and 2.3 GB
maic: 1
b0: &b0 [x,x,x,x,x,x,x,x,x,x]
b1: &b1 [*b0,*b0,*b0,*b0,*b0,*b0,*b0,*b0,*b0,*b0]
b2: &b2 [*b1,*b1,*b1,*b1,*b1,*b1,*b1,*b1,*b1,*b1]
b3: &b3 [*b2,*b2,*b2,*b2,*b2,*b2,*b2,*b2,*b2,*b2]
b4: &b4 [*b3,*b3,*b3,*b3,*b3,*b3,*b3,*b3,*b3,*b3]
b5: &b5 [*b4,*b4,*b4,*b4,*b4,*b4,*b4,*b4,*b4,*b4]
b6: &b6 [*b5,*b5,*b5,*b5,*b5,*b5,*b5,*b5,*b5,*b5]
b7: &b7 [*b6,*b6,*b6,*b6,*b6,*b6,*b6,*b6,*b6,*b6]
nodes:
  a: {plugin: io.concat}

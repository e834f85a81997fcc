(return and endsub with values, #<_value>)
G21 G90 F300
o<twice> sub
  o1 if [#1 LT 0]
    o<twice> return [0]
  o1 endif
  o<twice> return [#1 * 2]
o<twice> endsub
o<plain> sub
  G1 Z-1
o<plain> endsub [7]
o<twice> call [3]
G1 X#<_value> Y#<_value_returned>
o<twice> call [-3]
G1 X#<_value> Y#<_value_returned>
o<plain> call
G1 X#<_value> Y[#<_value_returned> + 2]
M2

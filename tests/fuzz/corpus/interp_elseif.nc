(if / elseif chains)
G21 G90 F300
#1 = 0
o20 while [#1 LT 4]
  o21 if [#1 EQ 0]
    G1 X1 Y#1
  o21 elseif [#1 EQ 1]
    G1 X2 Y#1
  o21 elseif [#1 EQ 2]
    G1 X3 Y#1
  o21 else
    G1 X4 Y#1
  o21 endif
  #1 = [#1 + 1]
o20 endwhile
M2

(break in a do loop, then break and continue in a while loop)
(rs274 2.9.0 ends a do loop on continue, and a break in a while loop leaves)
(its doing_break flag set, which ends the next do loop: neither is compared)
G21 G90 F300
#2 = 0
o63 do
  #2 = [#2 + 1]
  G1 Y#2
  o65 if [#2 EQ 3]
    o63 break
  o65 endif
o63 while [#2 LT 10]
#1 = 0
o60 while [1]
  #1 = [#1 + 1]
  o61 if [#1 EQ 2]
    o60 continue
  o61 endif
  o62 if [#1 GT 4]
    o60 break
  o62 endif
  G1 X#1
o60 endwhile
M2

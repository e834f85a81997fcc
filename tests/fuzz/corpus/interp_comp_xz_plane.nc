(cutter radius compensation in G18, the XZ plane: lines and arcs, X and Z compensated)
G21 G90 G18 F300
G0 X-10 Y5 Z0
G41 D1
G1 X0 Z0
G1 X20 Z0
G2 X30 Z-10 I0 K-10
G1 X30 Z-20
G1 X30 Z-30
G40 G1 X0 Z-30
G42 D2
G1 X0 Z10
G1 X20 Y6 Z10
G3 X40 Z10 I10 K0
G40 G1 X50 Z10
G17
M2

(G43 H from the tool table beside this program, G43.1, G43.2 H, G49, M61; rs274 2.9.0's G43 after M61 takes the old tool's length: H3 here)
(rs274 2.9.0 refuses G43.2 with axis words: Requested tool -1 not found)
G21 G90 G17 F700
T1 M6
G43 H1
G0 X1 Y1 Z5
G1 Z-1
T2 M6
G43
G0 X2 Z3
G1 Z-2 X3
G0 Y[#5400]
G43 H3
G0 Z1
G43.1 Z2.5
G0 Z0
G43.2 H1
G0 X5
G49
G0 Z1
M61 Q3
G43 H3
G0 Z2
G20
G43 H2
G0 Z0.1
G43.1 Z0.2
G0 X0.1
G21
G49 G0 Z4
T1 M6 G43 G0 Z3
M2

(cutter radius compensation in a coordinate system turned by G10 L2 R: a pocket with arcs)
G21 G90 G17 F600
G10 L2 P1 X20 Y10 R25
T1 M6
G0 X-10 Y-10 Z5
G1 Z-1
G41 D1
G1 X0 Y0
G1 X30
G3 X40 Y10 R10
G1 Y30
G2 X30 Y40 I-10 J0
G1 X0
G1 Y0
G40 G1 X-10 Y-10
G0 Z5
M2

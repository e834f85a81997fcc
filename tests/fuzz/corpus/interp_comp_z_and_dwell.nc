(cutter radius compensation: Z-only moves, dwells, feed and speed changes between compensated moves)
G21 G90 G17 F300 S1000 M3
G0 X-10 Y-10 Z1
G41 D1
G1 X0 Y0
G1 Z-1 F100
G4 P0.5
G1 X30 F400
G0 Z2
G1 Z-2
G1 X30 Y20 Z-3
G4 P1
G1 X0 S2000
G1 Y0 F200
G40 G1 X-10 Y-10
G4 P0.25
G0 Z5
M2

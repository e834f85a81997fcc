(Fanuc style M98 P L with O-numbered subprograms and M99)
G21 G90 F300
G0 X0 Y0
M98 P100 L3
M98 P0200
G1 X0 Y0
M30
O100 (three steps along X)
G91 G1 X2
G90
M99
O0200
G1 Y5
M98 P100
M99

(G84 right-hand and G74 left-hand tapping: feed in, dwell, feed out; G88: feed in, dwell, the operator retracts; G98/G99, L, G91, inches; G18/G19 tapping is refused: LinuxCNC 2.9 moves the wrong axes there)
G21 G90 G17 F100 S500 M3
G0 X0 Y0 Z5
G84 X1 Y1 Z-3 R1
X2
G98 G84 X3 Z-4 R1 P0.5
G99 G91 G84 X2 Z-3 R-2 L3
G90 G80
M4
G74 X4 Y4 Z-2 R2
G91 G74 X1 Z-3 R-1
G90 G80
M3
G88 X10 Y10 Z-2 R1 P0.2
G88 X11 Y10
G80 G0 Z5
G18 G88 X5 Y-2 Z5 R1 P1
G19 G88 Y3 Z4 X-1 R1
G17 G80
G20 G0 Z0.5
G84 X0.5 Y0.5 Z-0.2 R0.1 P0.25
G80 G21
M2

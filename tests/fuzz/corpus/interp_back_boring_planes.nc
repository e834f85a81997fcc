(G87 back boring in G18 and G19: the offsets along the plane's axes, G18 K I and G19 J K,)
(the back bore's height along its normal, G18 J and G19 I; absolute and incremental)
G21 G90 F100 M3 S1000
G18
G0 X0 Y10 Z0
G98 G87 Z5 X4 Y-3 R2 I1.5 J-1 K0.5
G99 G87 Z8 X6 Y-4 R1 I-0.5 J-2 K1.25
G80
G19
G0 X10 Y0 Z0
G98 G87 Y5 Z5 X-2 R2 I-1 J0.75 K-1.5
G91 G87 Y2 Z1 X-5 R-1 I2 J1 K1 L2
G90 G80
G17
G0 X0 Y0 Z10
G87 X5 Y5 Z-2 R2 I1 J-1.5 K-0.5
G80
M2

(cutter radius compensation with G91: steps from the programmed point, missing words from it too)
G21 G90 G17 F300
G0 X-10 Y-10 Z1
G41 D1
G1 X0 Y0
G91
G1 X20
G1 Y15
G3 X-10 Y10 I-10 J0
G1 X-10
G1 Y-25
G90
G1 Y-5
G40 G1 X-10 Y-10
M2

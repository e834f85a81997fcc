(cutter radius compensation: concave corners between lines and arcs, arcs and lines, arcs and arcs)
G21 G90 G17 F300
G0 X-10 Y0 Z1
G42 D2
G1 X0 Y0
G1 X20 Y0
(line to arc, concave)
G3 X40 Y0 I10 J0
(arc to line, concave)
G1 X40 Y-20
G1 X60 Y-20
(arc to arc, concave)
G2 X80 Y-20 I10 J0
G2 X100 Y-20 I10 J0
G1 X100 Y-40
G40 G1 X110 Y-50
G41 D1
G1 X0 Y-50
G1 X0 Y-70
G2 X20 Y-70 R10
G3 X40 Y-70 R10
G1 X40 Y-50
G40 G1 X50 Y-40
M2

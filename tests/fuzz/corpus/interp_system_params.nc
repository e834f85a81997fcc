(system parameters programs read)
G21 G90 F300
G0 X1 Y2 Z3
G1 X[#5420 + 1] Y[#5421 * 2] Z[#5422 - 1]
G1 X[#<_x> + 1] Y[#<_y> + 1] Z[#<_z> + 1]
G1 X[#5220] Y[#<_metric> + #<_imperial> * 10]
G91
G1 X[#<_incremental>] Y[#<_absolute> + 1]
G90
G1 X[#<_plane> / 10] Y[#<_motion_mode> / 10]
G18
G1 X[#<_plane> / 10]
G17
T3 M6
G1 X[#5400] Y[#<_current_tool>]
G1 X[#<_coord_system> / 100] Y[#<_feed> / 100]
S1000 M3
G1 X[#<_rpm> / 100]
M2

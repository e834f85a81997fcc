(polar coordinates: @ radius, ^ angle in degrees)
G21 G90 G17 F500
G0 @10 ^30
G1 @20
G1 ^90
G1 @5 ^-45 Z-1
G91
G1 @2
G1 ^45
G1 @-1 ^10
G90
G0 X3 Y4
G1 ^0
G55 G0 @5 ^60
G54 G20 G0 @1 ^15
G21
M2

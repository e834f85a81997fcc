(LinuxCNC's precedence, left to right within a level)
G21 G90 F300
G1 X[1 + 2 * 3 - 4 / 2] Y[10 - 2 - 3]
G1 X[2 ** 3 ** 2 / 100] Y[7 MOD 3 * 2]
G1 X[1 + 2 GT 2 AND 1] Y[2 * 3 EQ 6 OR 0]
G1 X[1 - 2 LT 0 XOR 1] Y[-2 ** 2]
G1 X[2 * [3 + 4] / [1 + 1]] Y[[[1]]]
G1 X[1 EQ 2 * 3 + 4 - 9] Y[100 / 10 / 5]
M2

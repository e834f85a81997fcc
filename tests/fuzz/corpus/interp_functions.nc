(every function; angles in degrees)
G21 G90 F300
G1 X[ABS[-3]] Y[ACOS[0.5]/10]
G1 X[ASIN[0.5]/10] Y[ATAN[1]/[1]/10]
G1 X[ATAN[-1]/[-1]/100] Y[COS[60]]
G1 X[EXP[1]] Y[FIX[-2.5]]
G1 X[FUP[-2.5]] Y[FIX[2.5]]
G1 X[FUP[2.1]] Y[ROUND[2.5]]
G1 X[ROUND[-2.5]] Y[ROUND[-2.4]]
G1 X[LN[10]] Y[SIN[30]]
G1 X[SQRT[2]] Y[TAN[45]]
G1 X[SIN[COS[SQRT[ABS[-81]]]]] Y[EXP[LN[3]]]
M2

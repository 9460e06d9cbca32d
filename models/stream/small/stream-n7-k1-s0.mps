NAME        
ROWS
 N  Obj     
 E  once_R1 
 E  once_R2 
 E  once_R3 
 E  once_R4 
 E  once_R5 
 E  once_R6 
 E  once_R7 
 L  slot_T1_A7
 L  slot_T1_B7
 L  slot_T1_A8
 L  slot_T1_B8
 L  slot_T1_A9
 L  slot_T1_B9
 L  slot_T1_A10
 L  slot_T1_B10
 L  slot_T1_A11
 L  slot_T1_B11
 L  slot_T1_A12
 L  seq_R1_R2_t16
 L  seq_R1_R2_t17
 L  seq_R1_R2_t18
 L  seq_R2_R3_t18
 L  seq_R2_R3_t19
 L  seq_R3_R4_t19
 L  seq_R3_R4_t20
 L  seq_R4_R5_t18
 L  seq_R4_R5_t19
 L  seq_R4_R5_t20
 L  seq_R4_R5_t21
 L  seq_R4_R5_t22
 L  seq_R5_R6_t16
 L  seq_R5_R6_t17
 L  seq_R5_R6_t18
 L  seq_R5_R6_t19
 L  seq_R5_R6_t20
 L  seq_R5_R6_t21
 L  seq_R5_R6_t22
 L  seq_R5_R6_t23
 L  seq_R6_R7_t17
 L  seq_R6_R7_t18
 L  seq_R6_R7_t19
 L  seq_R6_R7_t20
 L  seq_R6_R7_t21
 L  seq_R6_R7_t22
 L  seq_R6_R7_t23
 L  seq_R6_R7_t24
 L  seq_R6_R7_t25
 L  cap_T1_A9
 L  cap_T1_B8
 L  cap_T1_B9
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R1_T1_A5  Obj       1486.6299445156792
    x_R1_T1_A5  once_R1   1
    x_R1_T1_B5  Obj       1886.6829389672471
    x_R1_T1_B5  once_R1   1
    x_R1_T1_A6  Obj       2286.7359334188154
    x_R1_T1_A6  once_R1   1
    x_R1_T1_B6  Obj       2686.7889278703838
    x_R1_T1_B6  once_R1   1
    x_R1_T1_A7  Obj       3086.8419223219512
    x_R1_T1_A7  once_R1   1
    x_R1_T1_A7  slot_T1_A7  1
    x_R1_T1_B7  Obj       3486.8949167735195
    x_R1_T1_B7  once_R1   1
    x_R1_T1_B7  slot_T1_B7  1
    x_R1_T1_A8  Obj       3886.947911225087
    x_R1_T1_A8  once_R1   1
    x_R1_T1_A8  slot_T1_A8  1
    x_R1_T1_A8  seq_R1_R2_t16  1
    x_R1_T1_B8  Obj       4287.0009056766557
    x_R1_T1_B8  once_R1   1
    x_R1_T1_B8  slot_T1_B8  1
    x_R1_T1_B8  seq_R1_R2_t16  1
    x_R1_T1_B8  seq_R1_R2_t17  1
    x_R1_T1_B8  cap_T1_B8  1
    x_R1_T1_A9  Obj       4687.0539001282232
    x_R1_T1_A9  once_R1   1
    x_R1_T1_A9  slot_T1_A9  1
    x_R1_T1_A9  seq_R1_R2_t16  1
    x_R1_T1_A9  seq_R1_R2_t17  1
    x_R1_T1_A9  seq_R1_R2_t18  1
    x_R1_T1_A9  cap_T1_A9  1
    x_R2_T1_B7  Obj       694.89491677351998
    x_R2_T1_B7  once_R2   1
    x_R2_T1_B7  slot_T1_B7  1
    x_R2_T1_A8  Obj       1094.9479112250874
    x_R2_T1_A8  once_R2   1
    x_R2_T1_A8  slot_T1_A8  1
    x_R2_T1_A8  seq_R1_R2_t16  -1
    x_R2_T1_B8  Obj       1495.0009056766557
    x_R2_T1_B8  once_R2   1
    x_R2_T1_B8  slot_T1_B8  1
    x_R2_T1_B8  seq_R1_R2_t16  -1
    x_R2_T1_B8  seq_R1_R2_t17  -1
    x_R2_T1_B8  cap_T1_B8  1
    x_R2_T1_A9  Obj       1895.0539001282232
    x_R2_T1_A9  once_R2   1
    x_R2_T1_A9  slot_T1_A9  1
    x_R2_T1_A9  seq_R1_R2_t16  -1
    x_R2_T1_A9  seq_R1_R2_t17  -1
    x_R2_T1_A9  seq_R1_R2_t18  -1
    x_R2_T1_A9  seq_R2_R3_t18  1
    x_R2_T1_A9  cap_T1_A9  1
    x_R2_T1_B9  Obj       2295.1068945797915
    x_R2_T1_B9  once_R2   1
    x_R2_T1_B9  slot_T1_B9  1
    x_R2_T1_B9  seq_R1_R2_t16  -1
    x_R2_T1_B9  seq_R1_R2_t17  -1
    x_R2_T1_B9  seq_R1_R2_t18  -1
    x_R2_T1_B9  seq_R2_R3_t18  1
    x_R2_T1_B9  seq_R2_R3_t19  1
    x_R2_T1_B9  cap_T1_B8  1
    x_R2_T1_B9  cap_T1_B9  1
    x_R3_T1_B8  Obj       532.70090567665557
    x_R3_T1_B8  once_R3   1
    x_R3_T1_B8  slot_T1_B8  1
    x_R3_T1_B9  Obj       1332.8068945797913
    x_R3_T1_B9  once_R3   1
    x_R3_T1_B9  slot_T1_B9  1
    x_R3_T1_B9  seq_R2_R3_t18  -1
    x_R3_T1_B9  seq_R2_R3_t19  -1
    x_R3_T1_B9  seq_R3_R4_t19  1
    x_R3_T1_B9  cap_T1_B9  1
    x_R3_T1_A10  Obj       1732.8598890313588
    x_R3_T1_A10  once_R3   1
    x_R3_T1_A10  slot_T1_A10  1
    x_R3_T1_A10  seq_R2_R3_t18  -1
    x_R3_T1_A10  seq_R2_R3_t19  -1
    x_R3_T1_A10  seq_R3_R4_t19  1
    x_R3_T1_A10  seq_R3_R4_t20  1
    x_R4_T1_A9  Obj       412.65390012822263
    x_R4_T1_A9  once_R4   1
    x_R4_T1_A9  slot_T1_A9  1
    x_R4_T1_A9  seq_R4_R5_t18  1
    x_R4_T1_B9  Obj       812.70689457979097
    x_R4_T1_B9  once_R4   1
    x_R4_T1_B9  slot_T1_B9  1
    x_R4_T1_B9  seq_R3_R4_t19  -1
    x_R4_T1_B9  seq_R4_R5_t18  1
    x_R4_T1_B9  seq_R4_R5_t19  1
    x_R4_T1_A10  Obj       1212.7598890313584
    x_R4_T1_A10  once_R4   1
    x_R4_T1_A10  slot_T1_A10  1
    x_R4_T1_A10  seq_R3_R4_t19  -1
    x_R4_T1_A10  seq_R3_R4_t20  -1
    x_R4_T1_A10  seq_R4_R5_t18  1
    x_R4_T1_A10  seq_R4_R5_t19  1
    x_R4_T1_A10  seq_R4_R5_t20  1
    x_R4_T1_B10  Obj       1612.8128834829267
    x_R4_T1_B10  once_R4   1
    x_R4_T1_B10  slot_T1_B10  1
    x_R4_T1_B10  seq_R3_R4_t19  -1
    x_R4_T1_B10  seq_R3_R4_t20  -1
    x_R4_T1_B10  seq_R4_R5_t18  1
    x_R4_T1_B10  seq_R4_R5_t19  1
    x_R4_T1_B10  seq_R4_R5_t20  1
    x_R4_T1_B10  seq_R4_R5_t21  1
    x_R4_T1_A11  Obj       2012.8658779344942
    x_R4_T1_A11  once_R4   1
    x_R4_T1_A11  slot_T1_A11  1
    x_R4_T1_A11  seq_R3_R4_t19  -1
    x_R4_T1_A11  seq_R3_R4_t20  -1
    x_R4_T1_A11  seq_R4_R5_t18  1
    x_R4_T1_A11  seq_R4_R5_t19  1
    x_R4_T1_A11  seq_R4_R5_t20  1
    x_R4_T1_A11  seq_R4_R5_t21  1
    x_R4_T1_A11  seq_R4_R5_t22  1
    x_R5_T1_A7  Obj       1477.3419223219516
    x_R5_T1_A7  once_R5   1
    x_R5_T1_A7  slot_T1_A7  1
    x_R5_T1_B7  Obj       1877.39491677352
    x_R5_T1_B7  once_R5   1
    x_R5_T1_B7  slot_T1_B7  1
    x_R5_T1_A8  Obj       2277.4479112250874
    x_R5_T1_A8  once_R5   1
    x_R5_T1_A8  slot_T1_A8  1
    x_R5_T1_A8  seq_R5_R6_t16  1
    x_R5_T1_B8  Obj       2677.5009056766557
    x_R5_T1_B8  once_R5   1
    x_R5_T1_B8  slot_T1_B8  1
    x_R5_T1_B8  seq_R5_R6_t16  1
    x_R5_T1_B8  seq_R5_R6_t17  1
    x_R5_T1_B8  cap_T1_B8  1
    x_R5_T1_A9  Obj       3077.5539001282232
    x_R5_T1_A9  once_R5   1
    x_R5_T1_A9  slot_T1_A9  1
    x_R5_T1_A9  seq_R4_R5_t18  -1
    x_R5_T1_A9  seq_R5_R6_t16  1
    x_R5_T1_A9  seq_R5_R6_t17  1
    x_R5_T1_A9  seq_R5_R6_t18  1
    x_R5_T1_A9  cap_T1_A9  1
    x_R5_T1_B9  Obj       3477.6068945797915
    x_R5_T1_B9  once_R5   1
    x_R5_T1_B9  slot_T1_B9  1
    x_R5_T1_B9  seq_R4_R5_t18  -1
    x_R5_T1_B9  seq_R4_R5_t19  -1
    x_R5_T1_B9  seq_R5_R6_t16  1
    x_R5_T1_B9  seq_R5_R6_t17  1
    x_R5_T1_B9  seq_R5_R6_t18  1
    x_R5_T1_B9  seq_R5_R6_t19  1
    x_R5_T1_B9  cap_T1_B8  1
    x_R5_T1_B9  cap_T1_B9  1
    x_R5_T1_A10  Obj       3877.6598890313589
    x_R5_T1_A10  once_R5   1
    x_R5_T1_A10  slot_T1_A10  1
    x_R5_T1_A10  seq_R4_R5_t18  -1
    x_R5_T1_A10  seq_R4_R5_t19  -1
    x_R5_T1_A10  seq_R4_R5_t20  -1
    x_R5_T1_A10  seq_R5_R6_t16  1
    x_R5_T1_A10  seq_R5_R6_t17  1
    x_R5_T1_A10  seq_R5_R6_t18  1
    x_R5_T1_A10  seq_R5_R6_t19  1
    x_R5_T1_A10  seq_R5_R6_t20  1
    x_R5_T1_A10  cap_T1_A9  1
    x_R5_T1_B10  Obj       4277.7128834829273
    x_R5_T1_B10  once_R5   1
    x_R5_T1_B10  slot_T1_B10  1
    x_R5_T1_B10  seq_R4_R5_t18  -1
    x_R5_T1_B10  seq_R4_R5_t19  -1
    x_R5_T1_B10  seq_R4_R5_t20  -1
    x_R5_T1_B10  seq_R4_R5_t21  -1
    x_R5_T1_B10  seq_R5_R6_t16  1
    x_R5_T1_B10  seq_R5_R6_t17  1
    x_R5_T1_B10  seq_R5_R6_t18  1
    x_R5_T1_B10  seq_R5_R6_t19  1
    x_R5_T1_B10  seq_R5_R6_t20  1
    x_R5_T1_B10  seq_R5_R6_t21  1
    x_R5_T1_B10  cap_T1_B8  1
    x_R5_T1_B10  cap_T1_B9  1
    x_R5_T1_A11  Obj       4677.7658779344947
    x_R5_T1_A11  once_R5   1
    x_R5_T1_A11  slot_T1_A11  1
    x_R5_T1_A11  seq_R4_R5_t18  -1
    x_R5_T1_A11  seq_R4_R5_t19  -1
    x_R5_T1_A11  seq_R4_R5_t20  -1
    x_R5_T1_A11  seq_R4_R5_t21  -1
    x_R5_T1_A11  seq_R4_R5_t22  -1
    x_R5_T1_A11  seq_R5_R6_t16  1
    x_R5_T1_A11  seq_R5_R6_t17  1
    x_R5_T1_A11  seq_R5_R6_t18  1
    x_R5_T1_A11  seq_R5_R6_t19  1
    x_R5_T1_A11  seq_R5_R6_t20  1
    x_R5_T1_A11  seq_R5_R6_t21  1
    x_R5_T1_A11  seq_R5_R6_t22  1
    x_R5_T1_A11  cap_T1_A9  1
    x_R5_T1_B11  Obj       5077.8188723860621
    x_R5_T1_B11  once_R5   1
    x_R5_T1_B11  slot_T1_B11  1
    x_R5_T1_B11  seq_R4_R5_t18  -1
    x_R5_T1_B11  seq_R4_R5_t19  -1
    x_R5_T1_B11  seq_R4_R5_t20  -1
    x_R5_T1_B11  seq_R4_R5_t21  -1
    x_R5_T1_B11  seq_R4_R5_t22  -1
    x_R5_T1_B11  seq_R5_R6_t16  1
    x_R5_T1_B11  seq_R5_R6_t17  1
    x_R5_T1_B11  seq_R5_R6_t18  1
    x_R5_T1_B11  seq_R5_R6_t19  1
    x_R5_T1_B11  seq_R5_R6_t20  1
    x_R5_T1_B11  seq_R5_R6_t21  1
    x_R5_T1_B11  seq_R5_R6_t22  1
    x_R5_T1_B11  seq_R5_R6_t23  1
    x_R5_T1_B11  cap_T1_B8  1
    x_R5_T1_B11  cap_T1_B9  1
    x_R6_T1_B7  Obj       1164.89491677352
    x_R6_T1_B7  once_R6   1
    x_R6_T1_B7  slot_T1_B7  1
    x_R6_T1_A8  Obj       1564.9479112250874
    x_R6_T1_A8  once_R6   1
    x_R6_T1_A8  slot_T1_A8  1
    x_R6_T1_A8  seq_R5_R6_t16  -1
    x_R6_T1_B8  Obj       1965.0009056766557
    x_R6_T1_B8  once_R6   1
    x_R6_T1_B8  slot_T1_B8  1
    x_R6_T1_B8  seq_R5_R6_t16  -1
    x_R6_T1_B8  seq_R5_R6_t17  -1
    x_R6_T1_B8  seq_R6_R7_t17  1
    x_R6_T1_B8  cap_T1_B8  1
    x_R6_T1_A9  Obj       2365.0539001282232
    x_R6_T1_A9  once_R6   1
    x_R6_T1_A9  slot_T1_A9  1
    x_R6_T1_A9  seq_R5_R6_t16  -1
    x_R6_T1_A9  seq_R5_R6_t17  -1
    x_R6_T1_A9  seq_R5_R6_t18  -1
    x_R6_T1_A9  seq_R6_R7_t17  1
    x_R6_T1_A9  seq_R6_R7_t18  1
    x_R6_T1_A9  cap_T1_A9  1
    x_R6_T1_B9  Obj       2765.1068945797915
    x_R6_T1_B9  once_R6   1
    x_R6_T1_B9  slot_T1_B9  1
    x_R6_T1_B9  seq_R5_R6_t16  -1
    x_R6_T1_B9  seq_R5_R6_t17  -1
    x_R6_T1_B9  seq_R5_R6_t18  -1
    x_R6_T1_B9  seq_R5_R6_t19  -1
    x_R6_T1_B9  seq_R6_R7_t17  1
    x_R6_T1_B9  seq_R6_R7_t18  1
    x_R6_T1_B9  seq_R6_R7_t19  1
    x_R6_T1_B9  cap_T1_B8  1
    x_R6_T1_B9  cap_T1_B9  1
    x_R6_T1_A10  Obj       3165.1598890313589
    x_R6_T1_A10  once_R6   1
    x_R6_T1_A10  slot_T1_A10  1
    x_R6_T1_A10  seq_R5_R6_t16  -1
    x_R6_T1_A10  seq_R5_R6_t17  -1
    x_R6_T1_A10  seq_R5_R6_t18  -1
    x_R6_T1_A10  seq_R5_R6_t19  -1
    x_R6_T1_A10  seq_R5_R6_t20  -1
    x_R6_T1_A10  seq_R6_R7_t17  1
    x_R6_T1_A10  seq_R6_R7_t18  1
    x_R6_T1_A10  seq_R6_R7_t19  1
    x_R6_T1_A10  seq_R6_R7_t20  1
    x_R6_T1_A10  cap_T1_A9  1
    x_R6_T1_B10  Obj       3565.2128834829273
    x_R6_T1_B10  once_R6   1
    x_R6_T1_B10  slot_T1_B10  1
    x_R6_T1_B10  seq_R5_R6_t16  -1
    x_R6_T1_B10  seq_R5_R6_t17  -1
    x_R6_T1_B10  seq_R5_R6_t18  -1
    x_R6_T1_B10  seq_R5_R6_t19  -1
    x_R6_T1_B10  seq_R5_R6_t20  -1
    x_R6_T1_B10  seq_R5_R6_t21  -1
    x_R6_T1_B10  seq_R6_R7_t17  1
    x_R6_T1_B10  seq_R6_R7_t18  1
    x_R6_T1_B10  seq_R6_R7_t19  1
    x_R6_T1_B10  seq_R6_R7_t20  1
    x_R6_T1_B10  seq_R6_R7_t21  1
    x_R6_T1_B10  cap_T1_B8  1
    x_R6_T1_B10  cap_T1_B9  1
    x_R6_T1_A11  Obj       3965.2658779344947
    x_R6_T1_A11  once_R6   1
    x_R6_T1_A11  slot_T1_A11  1
    x_R6_T1_A11  seq_R5_R6_t16  -1
    x_R6_T1_A11  seq_R5_R6_t17  -1
    x_R6_T1_A11  seq_R5_R6_t18  -1
    x_R6_T1_A11  seq_R5_R6_t19  -1
    x_R6_T1_A11  seq_R5_R6_t20  -1
    x_R6_T1_A11  seq_R5_R6_t21  -1
    x_R6_T1_A11  seq_R5_R6_t22  -1
    x_R6_T1_A11  seq_R6_R7_t17  1
    x_R6_T1_A11  seq_R6_R7_t18  1
    x_R6_T1_A11  seq_R6_R7_t19  1
    x_R6_T1_A11  seq_R6_R7_t20  1
    x_R6_T1_A11  seq_R6_R7_t21  1
    x_R6_T1_A11  seq_R6_R7_t22  1
    x_R6_T1_A11  cap_T1_A9  1
    x_R6_T1_B11  Obj       4365.3188723860621
    x_R6_T1_B11  once_R6   1
    x_R6_T1_B11  slot_T1_B11  1
    x_R6_T1_B11  seq_R5_R6_t16  -1
    x_R6_T1_B11  seq_R5_R6_t17  -1
    x_R6_T1_B11  seq_R5_R6_t18  -1
    x_R6_T1_B11  seq_R5_R6_t19  -1
    x_R6_T1_B11  seq_R5_R6_t20  -1
    x_R6_T1_B11  seq_R5_R6_t21  -1
    x_R6_T1_B11  seq_R5_R6_t22  -1
    x_R6_T1_B11  seq_R5_R6_t23  -1
    x_R6_T1_B11  seq_R6_R7_t17  1
    x_R6_T1_B11  seq_R6_R7_t18  1
    x_R6_T1_B11  seq_R6_R7_t19  1
    x_R6_T1_B11  seq_R6_R7_t20  1
    x_R6_T1_B11  seq_R6_R7_t21  1
    x_R6_T1_B11  seq_R6_R7_t22  1
    x_R6_T1_B11  seq_R6_R7_t23  1
    x_R6_T1_B11  cap_T1_B8  1
    x_R6_T1_B11  cap_T1_B9  1
    x_R6_T1_A12  Obj       4765.3718668376314
    x_R6_T1_A12  once_R6   1
    x_R6_T1_A12  slot_T1_A12  1
    x_R6_T1_A12  seq_R5_R6_t16  -1
    x_R6_T1_A12  seq_R5_R6_t17  -1
    x_R6_T1_A12  seq_R5_R6_t18  -1
    x_R6_T1_A12  seq_R5_R6_t19  -1
    x_R6_T1_A12  seq_R5_R6_t20  -1
    x_R6_T1_A12  seq_R5_R6_t21  -1
    x_R6_T1_A12  seq_R5_R6_t22  -1
    x_R6_T1_A12  seq_R5_R6_t23  -1
    x_R6_T1_A12  seq_R6_R7_t17  1
    x_R6_T1_A12  seq_R6_R7_t18  1
    x_R6_T1_A12  seq_R6_R7_t19  1
    x_R6_T1_A12  seq_R6_R7_t20  1
    x_R6_T1_A12  seq_R6_R7_t21  1
    x_R6_T1_A12  seq_R6_R7_t22  1
    x_R6_T1_A12  seq_R6_R7_t23  1
    x_R6_T1_A12  seq_R6_R7_t24  1
    x_R6_T1_A12  cap_T1_A9  1
    x_R6_T1_B12  Obj       5165.4248612891988
    x_R6_T1_B12  once_R6   1
    x_R6_T1_B12  seq_R5_R6_t16  -1
    x_R6_T1_B12  seq_R5_R6_t17  -1
    x_R6_T1_B12  seq_R5_R6_t18  -1
    x_R6_T1_B12  seq_R5_R6_t19  -1
    x_R6_T1_B12  seq_R5_R6_t20  -1
    x_R6_T1_B12  seq_R5_R6_t21  -1
    x_R6_T1_B12  seq_R5_R6_t22  -1
    x_R6_T1_B12  seq_R5_R6_t23  -1
    x_R6_T1_B12  seq_R6_R7_t17  1
    x_R6_T1_B12  seq_R6_R7_t18  1
    x_R6_T1_B12  seq_R6_R7_t19  1
    x_R6_T1_B12  seq_R6_R7_t20  1
    x_R6_T1_B12  seq_R6_R7_t21  1
    x_R6_T1_B12  seq_R6_R7_t22  1
    x_R6_T1_B12  seq_R6_R7_t23  1
    x_R6_T1_B12  seq_R6_R7_t24  1
    x_R6_T1_B12  seq_R6_R7_t25  1
    x_R6_T1_B12  cap_T1_B8  1
    x_R6_T1_B12  cap_T1_B9  1
    x_R7_T1_A8  Obj       1420.5479112250869
    x_R7_T1_A8  once_R7   1
    x_R7_T1_A8  slot_T1_A8  1
    x_R7_T1_B8  Obj       1820.6009056766552
    x_R7_T1_B8  once_R7   1
    x_R7_T1_B8  slot_T1_B8  1
    x_R7_T1_B8  seq_R6_R7_t17  -1
    x_R7_T1_A9  Obj       2220.6539001282226
    x_R7_T1_A9  once_R7   1
    x_R7_T1_A9  slot_T1_A9  1
    x_R7_T1_A9  seq_R6_R7_t17  -1
    x_R7_T1_A9  seq_R6_R7_t18  -1
    x_R7_T1_A9  cap_T1_A9  1
    x_R7_T1_B9  Obj       2620.706894579791
    x_R7_T1_B9  once_R7   1
    x_R7_T1_B9  slot_T1_B9  1
    x_R7_T1_B9  seq_R6_R7_t17  -1
    x_R7_T1_B9  seq_R6_R7_t18  -1
    x_R7_T1_B9  seq_R6_R7_t19  -1
    x_R7_T1_A10  Obj       3020.7598890313584
    x_R7_T1_A10  once_R7   1
    x_R7_T1_A10  slot_T1_A10  1
    x_R7_T1_A10  seq_R6_R7_t17  -1
    x_R7_T1_A10  seq_R6_R7_t18  -1
    x_R7_T1_A10  seq_R6_R7_t19  -1
    x_R7_T1_A10  seq_R6_R7_t20  -1
    x_R7_T1_A10  cap_T1_A9  1
    x_R7_T1_B10  Obj       3420.8128834829267
    x_R7_T1_B10  once_R7   1
    x_R7_T1_B10  slot_T1_B10  1
    x_R7_T1_B10  seq_R6_R7_t17  -1
    x_R7_T1_B10  seq_R6_R7_t18  -1
    x_R7_T1_B10  seq_R6_R7_t19  -1
    x_R7_T1_B10  seq_R6_R7_t20  -1
    x_R7_T1_B10  seq_R6_R7_t21  -1
    x_R7_T1_A11  Obj       3820.8658779344942
    x_R7_T1_A11  once_R7   1
    x_R7_T1_A11  slot_T1_A11  1
    x_R7_T1_A11  seq_R6_R7_t17  -1
    x_R7_T1_A11  seq_R6_R7_t18  -1
    x_R7_T1_A11  seq_R6_R7_t19  -1
    x_R7_T1_A11  seq_R6_R7_t20  -1
    x_R7_T1_A11  seq_R6_R7_t21  -1
    x_R7_T1_A11  seq_R6_R7_t22  -1
    x_R7_T1_A11  cap_T1_A9  1
    x_R7_T1_B11  Obj       4220.9188723860616
    x_R7_T1_B11  once_R7   1
    x_R7_T1_B11  slot_T1_B11  1
    x_R7_T1_B11  seq_R6_R7_t17  -1
    x_R7_T1_B11  seq_R6_R7_t18  -1
    x_R7_T1_B11  seq_R6_R7_t19  -1
    x_R7_T1_B11  seq_R6_R7_t20  -1
    x_R7_T1_B11  seq_R6_R7_t21  -1
    x_R7_T1_B11  seq_R6_R7_t22  -1
    x_R7_T1_B11  seq_R6_R7_t23  -1
    x_R7_T1_A12  Obj       4620.9718668376308
    x_R7_T1_A12  once_R7   1
    x_R7_T1_A12  slot_T1_A12  1
    x_R7_T1_A12  seq_R6_R7_t17  -1
    x_R7_T1_A12  seq_R6_R7_t18  -1
    x_R7_T1_A12  seq_R6_R7_t19  -1
    x_R7_T1_A12  seq_R6_R7_t20  -1
    x_R7_T1_A12  seq_R6_R7_t21  -1
    x_R7_T1_A12  seq_R6_R7_t22  -1
    x_R7_T1_A12  seq_R6_R7_t23  -1
    x_R7_T1_A12  seq_R6_R7_t24  -1
    x_R7_T1_A12  cap_T1_A9  1
    MARK0001  'MARKER'                 'INTEND'
RHS
    RHS_V     once_R1   1
    RHS_V     once_R2   1
    RHS_V     once_R3   1
    RHS_V     once_R4   1
    RHS_V     once_R5   1
    RHS_V     once_R6   1
    RHS_V     once_R7   1
    RHS_V     slot_T1_A7  1
    RHS_V     slot_T1_B7  1
    RHS_V     slot_T1_A8  1
    RHS_V     slot_T1_B8  1
    RHS_V     slot_T1_A9  1
    RHS_V     slot_T1_B9  1
    RHS_V     slot_T1_A10  1
    RHS_V     slot_T1_B10  1
    RHS_V     slot_T1_A11  1
    RHS_V     slot_T1_B11  1
    RHS_V     slot_T1_A12  1
    RHS_V     cap_T1_A9  3
    RHS_V     cap_T1_B8  3
    RHS_V     cap_T1_B9  3
BOUNDS
 BV BOUND     x_R1_T1_A5
 BV BOUND     x_R1_T1_B5
 BV BOUND     x_R1_T1_A6
 BV BOUND     x_R1_T1_B6
 BV BOUND     x_R1_T1_A7
 BV BOUND     x_R1_T1_B7
 BV BOUND     x_R1_T1_A8
 BV BOUND     x_R1_T1_B8
 BV BOUND     x_R1_T1_A9
 BV BOUND     x_R2_T1_B7
 BV BOUND     x_R2_T1_A8
 BV BOUND     x_R2_T1_B8
 BV BOUND     x_R2_T1_A9
 BV BOUND     x_R2_T1_B9
 BV BOUND     x_R3_T1_B8
 BV BOUND     x_R3_T1_B9
 BV BOUND     x_R3_T1_A10
 BV BOUND     x_R4_T1_A9
 BV BOUND     x_R4_T1_B9
 BV BOUND     x_R4_T1_A10
 BV BOUND     x_R4_T1_B10
 BV BOUND     x_R4_T1_A11
 BV BOUND     x_R5_T1_A7
 BV BOUND     x_R5_T1_B7
 BV BOUND     x_R5_T1_A8
 BV BOUND     x_R5_T1_B8
 BV BOUND     x_R5_T1_A9
 BV BOUND     x_R5_T1_B9
 BV BOUND     x_R5_T1_A10
 BV BOUND     x_R5_T1_B10
 BV BOUND     x_R5_T1_A11
 BV BOUND     x_R5_T1_B11
 BV BOUND     x_R6_T1_B7
 BV BOUND     x_R6_T1_A8
 BV BOUND     x_R6_T1_B8
 BV BOUND     x_R6_T1_A9
 BV BOUND     x_R6_T1_B9
 BV BOUND     x_R6_T1_A10
 BV BOUND     x_R6_T1_B10
 BV BOUND     x_R6_T1_A11
 BV BOUND     x_R6_T1_B11
 BV BOUND     x_R6_T1_A12
 BV BOUND     x_R6_T1_B12
 BV BOUND     x_R7_T1_A8
 BV BOUND     x_R7_T1_B8
 BV BOUND     x_R7_T1_A9
 BV BOUND     x_R7_T1_B9
 BV BOUND     x_R7_T1_A10
 BV BOUND     x_R7_T1_B10
 BV BOUND     x_R7_T1_A11
 BV BOUND     x_R7_T1_B11
 BV BOUND     x_R7_T1_A12
ENDATA

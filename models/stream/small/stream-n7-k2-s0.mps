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
 L  slot_T1_A6
 L  slot_T1_B6
 L  slot_T2_B6
 L  slot_T1_A7
 L  slot_T2_A7
 L  slot_T1_B7
 L  slot_T2_B7
 L  slot_T1_A8
 L  slot_T2_A8
 L  slot_T1_B8
 L  slot_T2_B8
 L  slot_T1_A9
 L  slot_T2_A9
 L  slot_T1_B9
 L  slot_T1_A10
 L  seq_R1_R2_t27
 L  seq_R1_R2_t29
 L  seq_R1_R2_t31
 L  seq_R2_R3_t30
 L  seq_R2_R3_t32
 L  seq_R2_R3_t33
 L  seq_R2_R3_t34
 L  seq_R2_R3_t36
 L  seq_R3_R4_t31
 L  seq_R3_R4_t33
 L  seq_R3_R4_t35
 L  seq_R3_R4_t37
 L  seq_R4_R5_t30
 L  seq_R4_R5_t32
 L  seq_R4_R5_t34
 L  seq_R4_R5_t36
 L  seq_R4_R5_t38
 L  seq_R4_R5_t40
 L  seq_R4_R5_t42
 L  seq_R4_R5_t44
 L  seq_R5_R6_t28
 L  seq_R5_R6_t30
 L  seq_R5_R6_t32
 L  seq_R5_R6_t34
 L  seq_R5_R6_t36
 L  seq_R6_R7_t33
 L  seq_R6_R7_t35
 L  seq_R6_R7_t37
 L  seq_R6_R7_t39
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R1_T2_B6  Obj       833.91542509616738
    x_R1_T2_B6  once_R1   1
    x_R1_T2_B6  slot_T2_B6  1
    x_R1_T2_B6  seq_R1_R2_t27  1
    x_R1_T2_A7  Obj       1233.9684195477348
    x_R1_T2_A7  once_R1   1
    x_R1_T2_A7  slot_T2_A7  1
    x_R1_T2_A7  seq_R1_R2_t27  1
    x_R1_T2_A7  seq_R1_R2_t29  1
    x_R1_T2_B7  Obj       1634.0214139993031
    x_R1_T2_B7  once_R1   1
    x_R1_T2_B7  slot_T2_B7  1
    x_R1_T2_B7  seq_R1_R2_t27  1
    x_R1_T2_B7  seq_R1_R2_t29  1
    x_R1_T2_B7  seq_R1_R2_t31  1
    x_R2_T1_B4  Obj       796.3769500641115
    x_R2_T1_B4  once_R2   1
    x_R2_T1_A5  Obj       1196.4299445156794
    x_R2_T1_A5  once_R2   1
    x_R2_T1_B5  Obj       1596.4829389672473
    x_R2_T1_B5  once_R2   1
    x_R2_T1_A6  Obj       1996.5359334188156
    x_R2_T1_A6  once_R2   1
    x_R2_T1_A6  slot_T1_A6  1
    x_R2_T2_A6  Obj       2196.5624306445993
    x_R2_T2_A6  once_R2   1
    x_R2_T1_B6  Obj       2396.5889278703839
    x_R2_T1_B6  once_R2   1
    x_R2_T1_B6  slot_T1_B6  1
    x_R2_T1_A7  Obj       2796.6419223219514
    x_R2_T1_A7  once_R2   1
    x_R2_T1_A7  slot_T1_A7  1
    x_R2_T1_A7  seq_R1_R2_t27  -1
    x_R2_T2_A7  Obj       2996.6684195477351
    x_R2_T2_A7  once_R2   1
    x_R2_T2_A7  slot_T2_A7  1
    x_R2_T2_A7  seq_R1_R2_t27  -1
    x_R2_T2_A7  seq_R1_R2_t29  -1
    x_R2_T1_B7  Obj       3196.6949167735197
    x_R2_T1_B7  once_R2   1
    x_R2_T1_B7  slot_T1_B7  1
    x_R2_T1_B7  seq_R1_R2_t27  -1
    x_R2_T1_B7  seq_R1_R2_t29  -1
    x_R2_T1_B7  seq_R2_R3_t30  1
    x_R2_T1_A8  Obj       3596.7479112250871
    x_R2_T1_A8  once_R2   1
    x_R2_T1_A8  slot_T1_A8  1
    x_R2_T1_A8  seq_R1_R2_t27  -1
    x_R2_T1_A8  seq_R1_R2_t29  -1
    x_R2_T1_A8  seq_R1_R2_t31  -1
    x_R2_T1_A8  seq_R2_R3_t30  1
    x_R2_T1_A8  seq_R2_R3_t32  1
    x_R2_T2_A8  Obj       3796.7744084508709
    x_R2_T2_A8  once_R2   1
    x_R2_T2_A8  slot_T2_A8  1
    x_R2_T2_A8  seq_R1_R2_t27  -1
    x_R2_T2_A8  seq_R1_R2_t29  -1
    x_R2_T2_A8  seq_R1_R2_t31  -1
    x_R2_T2_A8  seq_R2_R3_t30  1
    x_R2_T2_A8  seq_R2_R3_t32  1
    x_R2_T2_A8  seq_R2_R3_t33  1
    x_R2_T1_B8  Obj       3996.8009056766555
    x_R2_T1_B8  once_R2   1
    x_R2_T1_B8  slot_T1_B8  1
    x_R2_T1_B8  seq_R1_R2_t27  -1
    x_R2_T1_B8  seq_R1_R2_t29  -1
    x_R2_T1_B8  seq_R1_R2_t31  -1
    x_R2_T1_B8  seq_R2_R3_t30  1
    x_R2_T1_B8  seq_R2_R3_t32  1
    x_R2_T1_B8  seq_R2_R3_t33  1
    x_R2_T1_B8  seq_R2_R3_t34  1
    x_R2_T1_A9  Obj       4396.8539001282224
    x_R2_T1_A9  once_R2   1
    x_R2_T1_A9  slot_T1_A9  1
    x_R2_T1_A9  seq_R1_R2_t27  -1
    x_R2_T1_A9  seq_R1_R2_t29  -1
    x_R2_T1_A9  seq_R1_R2_t31  -1
    x_R2_T1_A9  seq_R2_R3_t30  1
    x_R2_T1_A9  seq_R2_R3_t32  1
    x_R2_T1_A9  seq_R2_R3_t33  1
    x_R2_T1_A9  seq_R2_R3_t34  1
    x_R2_T1_A9  seq_R2_R3_t36  1
    x_R3_T2_A7  Obj       546.16841954773463
    x_R3_T2_A7  once_R3   1
    x_R3_T2_A7  slot_T2_A7  1
    x_R3_T2_B7  Obj       946.22141399930297
    x_R3_T2_B7  once_R3   1
    x_R3_T2_B7  slot_T2_B7  1
    x_R3_T2_B7  seq_R2_R3_t30  -1
    x_R3_T2_B7  seq_R3_R4_t31  1
    x_R3_T2_A8  Obj       1346.2744084508704
    x_R3_T2_A8  once_R3   1
    x_R3_T2_A8  slot_T2_A8  1
    x_R3_T2_A8  seq_R2_R3_t30  -1
    x_R3_T2_A8  seq_R2_R3_t32  -1
    x_R3_T2_A8  seq_R2_R3_t33  -1
    x_R3_T2_A8  seq_R3_R4_t31  1
    x_R3_T2_A8  seq_R3_R4_t33  1
    x_R3_T2_B8  Obj       1746.3274029024387
    x_R3_T2_B8  once_R3   1
    x_R3_T2_B8  slot_T2_B8  1
    x_R3_T2_B8  seq_R2_R3_t30  -1
    x_R3_T2_B8  seq_R2_R3_t32  -1
    x_R3_T2_B8  seq_R2_R3_t33  -1
    x_R3_T2_B8  seq_R2_R3_t34  -1
    x_R3_T2_B8  seq_R3_R4_t31  1
    x_R3_T2_B8  seq_R3_R4_t33  1
    x_R3_T2_B8  seq_R3_R4_t35  1
    x_R3_T2_A9  Obj       2146.3803973540062
    x_R3_T2_A9  once_R3   1
    x_R3_T2_A9  slot_T2_A9  1
    x_R3_T2_A9  seq_R2_R3_t30  -1
    x_R3_T2_A9  seq_R2_R3_t32  -1
    x_R3_T2_A9  seq_R2_R3_t33  -1
    x_R3_T2_A9  seq_R2_R3_t34  -1
    x_R3_T2_A9  seq_R2_R3_t36  -1
    x_R3_T2_A9  seq_R3_R4_t31  1
    x_R3_T2_A9  seq_R3_R4_t33  1
    x_R3_T2_A9  seq_R3_R4_t35  1
    x_R3_T2_A9  seq_R3_R4_t37  1
    x_R4_T1_B7  Obj       1020.4949167735194
    x_R4_T1_B7  once_R4   1
    x_R4_T1_B7  slot_T1_B7  1
    x_R4_T1_B7  seq_R4_R5_t30  1
    x_R4_T1_A8  Obj       1420.5479112250869
    x_R4_T1_A8  once_R4   1
    x_R4_T1_A8  slot_T1_A8  1
    x_R4_T1_A8  seq_R3_R4_t31  -1
    x_R4_T1_A8  seq_R4_R5_t30  1
    x_R4_T1_A8  seq_R4_R5_t32  1
    x_R4_T1_B8  Obj       1820.6009056766552
    x_R4_T1_B8  once_R4   1
    x_R4_T1_B8  slot_T1_B8  1
    x_R4_T1_B8  seq_R3_R4_t31  -1
    x_R4_T1_B8  seq_R3_R4_t33  -1
    x_R4_T1_B8  seq_R4_R5_t30  1
    x_R4_T1_B8  seq_R4_R5_t32  1
    x_R4_T1_B8  seq_R4_R5_t34  1
    x_R4_T1_A9  Obj       2220.6539001282226
    x_R4_T1_A9  once_R4   1
    x_R4_T1_A9  slot_T1_A9  1
    x_R4_T1_A9  seq_R3_R4_t31  -1
    x_R4_T1_A9  seq_R3_R4_t33  -1
    x_R4_T1_A9  seq_R3_R4_t35  -1
    x_R4_T1_A9  seq_R4_R5_t30  1
    x_R4_T1_A9  seq_R4_R5_t32  1
    x_R4_T1_A9  seq_R4_R5_t34  1
    x_R4_T1_A9  seq_R4_R5_t36  1
    x_R4_T1_B9  Obj       2620.706894579791
    x_R4_T1_B9  once_R4   1
    x_R4_T1_B9  slot_T1_B9  1
    x_R4_T1_B9  seq_R3_R4_t31  -1
    x_R4_T1_B9  seq_R3_R4_t33  -1
    x_R4_T1_B9  seq_R3_R4_t35  -1
    x_R4_T1_B9  seq_R3_R4_t37  -1
    x_R4_T1_B9  seq_R4_R5_t30  1
    x_R4_T1_B9  seq_R4_R5_t32  1
    x_R4_T1_B9  seq_R4_R5_t34  1
    x_R4_T1_B9  seq_R4_R5_t36  1
    x_R4_T1_B9  seq_R4_R5_t38  1
    x_R4_T1_A10  Obj       3020.7598890313584
    x_R4_T1_A10  once_R4   1
    x_R4_T1_A10  slot_T1_A10  1
    x_R4_T1_A10  seq_R3_R4_t31  -1
    x_R4_T1_A10  seq_R3_R4_t33  -1
    x_R4_T1_A10  seq_R3_R4_t35  -1
    x_R4_T1_A10  seq_R3_R4_t37  -1
    x_R4_T1_A10  seq_R4_R5_t30  1
    x_R4_T1_A10  seq_R4_R5_t32  1
    x_R4_T1_A10  seq_R4_R5_t34  1
    x_R4_T1_A10  seq_R4_R5_t36  1
    x_R4_T1_A10  seq_R4_R5_t38  1
    x_R4_T1_A10  seq_R4_R5_t40  1
    x_R4_T1_B10  Obj       3420.8128834829267
    x_R4_T1_B10  once_R4   1
    x_R4_T1_B10  seq_R3_R4_t31  -1
    x_R4_T1_B10  seq_R3_R4_t33  -1
    x_R4_T1_B10  seq_R3_R4_t35  -1
    x_R4_T1_B10  seq_R3_R4_t37  -1
    x_R4_T1_B10  seq_R4_R5_t30  1
    x_R4_T1_B10  seq_R4_R5_t32  1
    x_R4_T1_B10  seq_R4_R5_t34  1
    x_R4_T1_B10  seq_R4_R5_t36  1
    x_R4_T1_B10  seq_R4_R5_t38  1
    x_R4_T1_B10  seq_R4_R5_t40  1
    x_R4_T1_B10  seq_R4_R5_t42  1
    x_R4_T1_A11  Obj       3820.8658779344942
    x_R4_T1_A11  once_R4   1
    x_R4_T1_A11  seq_R3_R4_t31  -1
    x_R4_T1_A11  seq_R3_R4_t33  -1
    x_R4_T1_A11  seq_R3_R4_t35  -1
    x_R4_T1_A11  seq_R3_R4_t37  -1
    x_R4_T1_A11  seq_R4_R5_t30  1
    x_R4_T1_A11  seq_R4_R5_t32  1
    x_R4_T1_A11  seq_R4_R5_t34  1
    x_R4_T1_A11  seq_R4_R5_t36  1
    x_R4_T1_A11  seq_R4_R5_t38  1
    x_R4_T1_A11  seq_R4_R5_t40  1
    x_R4_T1_A11  seq_R4_R5_t42  1
    x_R4_T1_A11  seq_R4_R5_t44  1
    x_R5_T1_A6  Obj       886.73593341881542
    x_R5_T1_A6  once_R5   1
    x_R5_T1_A6  slot_T1_A6  1
    x_R5_T1_B6  Obj       1286.7889278703838
    x_R5_T1_B6  once_R5   1
    x_R5_T1_B6  slot_T1_B6  1
    x_R5_T1_A7  Obj       1686.8419223219512
    x_R5_T1_A7  once_R5   1
    x_R5_T1_A7  slot_T1_A7  1
    x_R5_T1_A7  seq_R5_R6_t28  1
    x_R5_T1_B7  Obj       2086.8949167735195
    x_R5_T1_B7  once_R5   1
    x_R5_T1_B7  slot_T1_B7  1
    x_R5_T1_B7  seq_R4_R5_t30  -1
    x_R5_T1_B7  seq_R5_R6_t28  1
    x_R5_T1_B7  seq_R5_R6_t30  1
    x_R5_T1_A8  Obj       2486.947911225087
    x_R5_T1_A8  once_R5   1
    x_R5_T1_A8  slot_T1_A8  1
    x_R5_T1_A8  seq_R4_R5_t30  -1
    x_R5_T1_A8  seq_R4_R5_t32  -1
    x_R5_T1_A8  seq_R5_R6_t28  1
    x_R5_T1_A8  seq_R5_R6_t30  1
    x_R5_T1_A8  seq_R5_R6_t32  1
    x_R5_T1_B8  Obj       2887.0009056766553
    x_R5_T1_B8  once_R5   1
    x_R5_T1_B8  slot_T1_B8  1
    x_R5_T1_B8  seq_R4_R5_t30  -1
    x_R5_T1_B8  seq_R4_R5_t32  -1
    x_R5_T1_B8  seq_R4_R5_t34  -1
    x_R5_T1_B8  seq_R5_R6_t28  1
    x_R5_T1_B8  seq_R5_R6_t30  1
    x_R5_T1_B8  seq_R5_R6_t32  1
    x_R5_T1_B8  seq_R5_R6_t34  1
    x_R5_T1_A9  Obj       3287.0539001282227
    x_R5_T1_A9  once_R5   1
    x_R5_T1_A9  slot_T1_A9  1
    x_R5_T1_A9  seq_R4_R5_t30  -1
    x_R5_T1_A9  seq_R4_R5_t32  -1
    x_R5_T1_A9  seq_R4_R5_t34  -1
    x_R5_T1_A9  seq_R4_R5_t36  -1
    x_R5_T1_A9  seq_R5_R6_t28  1
    x_R5_T1_A9  seq_R5_R6_t30  1
    x_R5_T1_A9  seq_R5_R6_t32  1
    x_R5_T1_A9  seq_R5_R6_t34  1
    x_R5_T1_A9  seq_R5_R6_t36  1
    x_R6_T2_B6  Obj       1317.3154250961675
    x_R6_T2_B6  once_R6   1
    x_R6_T2_B6  slot_T2_B6  1
    x_R6_T2_A7  Obj       1717.3684195477349
    x_R6_T2_A7  once_R6   1
    x_R6_T2_A7  slot_T2_A7  1
    x_R6_T2_A7  seq_R5_R6_t28  -1
    x_R6_T2_B7  Obj       2117.4214139993032
    x_R6_T2_B7  once_R6   1
    x_R6_T2_B7  slot_T2_B7  1
    x_R6_T2_B7  seq_R5_R6_t28  -1
    x_R6_T2_B7  seq_R5_R6_t30  -1
    x_R6_T2_A8  Obj       2517.4744084508707
    x_R6_T2_A8  once_R6   1
    x_R6_T2_A8  slot_T2_A8  1
    x_R6_T2_A8  seq_R5_R6_t28  -1
    x_R6_T2_A8  seq_R5_R6_t30  -1
    x_R6_T2_A8  seq_R5_R6_t32  -1
    x_R6_T2_A8  seq_R6_R7_t33  1
    x_R6_T2_B8  Obj       2917.527402902439
    x_R6_T2_B8  once_R6   1
    x_R6_T2_B8  slot_T2_B8  1
    x_R6_T2_B8  seq_R5_R6_t28  -1
    x_R6_T2_B8  seq_R5_R6_t30  -1
    x_R6_T2_B8  seq_R5_R6_t32  -1
    x_R6_T2_B8  seq_R5_R6_t34  -1
    x_R6_T2_B8  seq_R6_R7_t33  1
    x_R6_T2_B8  seq_R6_R7_t35  1
    x_R6_T2_A9  Obj       3317.5803973540064
    x_R6_T2_A9  once_R6   1
    x_R6_T2_A9  slot_T2_A9  1
    x_R6_T2_A9  seq_R5_R6_t28  -1
    x_R6_T2_A9  seq_R5_R6_t30  -1
    x_R6_T2_A9  seq_R5_R6_t32  -1
    x_R6_T2_A9  seq_R5_R6_t34  -1
    x_R6_T2_A9  seq_R5_R6_t36  -1
    x_R6_T2_A9  seq_R6_R7_t33  1
    x_R6_T2_A9  seq_R6_R7_t35  1
    x_R6_T2_A9  seq_R6_R7_t37  1
    x_R6_T2_B9  Obj       3717.6333918055748
    x_R6_T2_B9  once_R6   1
    x_R6_T2_B9  seq_R5_R6_t28  -1
    x_R6_T2_B9  seq_R5_R6_t30  -1
    x_R6_T2_B9  seq_R5_R6_t32  -1
    x_R6_T2_B9  seq_R5_R6_t34  -1
    x_R6_T2_B9  seq_R5_R6_t36  -1
    x_R6_T2_B9  seq_R6_R7_t33  1
    x_R6_T2_B9  seq_R6_R7_t35  1
    x_R6_T2_B9  seq_R6_R7_t37  1
    x_R6_T2_B9  seq_R6_R7_t39  1
    x_R7_T1_A8  Obj       282.14791122508723
    x_R7_T1_A8  once_R7   1
    x_R7_T1_A8  slot_T1_A8  1
    x_R7_T1_B8  Obj       682.20090567665557
    x_R7_T1_B8  once_R7   1
    x_R7_T1_B8  slot_T1_B8  1
    x_R7_T1_B8  seq_R6_R7_t33  -1
    x_R7_T1_A9  Obj       1082.253900128223
    x_R7_T1_A9  once_R7   1
    x_R7_T1_A9  slot_T1_A9  1
    x_R7_T1_A9  seq_R6_R7_t33  -1
    x_R7_T1_A9  seq_R6_R7_t35  -1
    x_R7_T1_B9  Obj       1482.3068945797913
    x_R7_T1_B9  once_R7   1
    x_R7_T1_B9  slot_T1_B9  1
    x_R7_T1_B9  seq_R6_R7_t33  -1
    x_R7_T1_B9  seq_R6_R7_t35  -1
    x_R7_T1_B9  seq_R6_R7_t37  -1
    x_R7_T1_A10  Obj       1882.3598890313588
    x_R7_T1_A10  once_R7   1
    x_R7_T1_A10  slot_T1_A10  1
    x_R7_T1_A10  seq_R6_R7_t33  -1
    x_R7_T1_A10  seq_R6_R7_t35  -1
    x_R7_T1_A10  seq_R6_R7_t37  -1
    x_R7_T1_A10  seq_R6_R7_t39  -1
    MARK0001  'MARKER'                 'INTEND'
RHS
    RHS_V     once_R1   1
    RHS_V     once_R2   1
    RHS_V     once_R3   1
    RHS_V     once_R4   1
    RHS_V     once_R5   1
    RHS_V     once_R6   1
    RHS_V     once_R7   1
    RHS_V     slot_T1_A6  1
    RHS_V     slot_T1_B6  1
    RHS_V     slot_T2_B6  1
    RHS_V     slot_T1_A7  1
    RHS_V     slot_T2_A7  1
    RHS_V     slot_T1_B7  1
    RHS_V     slot_T2_B7  1
    RHS_V     slot_T1_A8  1
    RHS_V     slot_T2_A8  1
    RHS_V     slot_T1_B8  1
    RHS_V     slot_T2_B8  1
    RHS_V     slot_T1_A9  1
    RHS_V     slot_T2_A9  1
    RHS_V     slot_T1_B9  1
    RHS_V     slot_T1_A10  1
BOUNDS
 BV BOUND     x_R1_T2_B6
 BV BOUND     x_R1_T2_A7
 BV BOUND     x_R1_T2_B7
 BV BOUND     x_R2_T1_B4
 BV BOUND     x_R2_T1_A5
 BV BOUND     x_R2_T1_B5
 BV BOUND     x_R2_T1_A6
 BV BOUND     x_R2_T2_A6
 BV BOUND     x_R2_T1_B6
 BV BOUND     x_R2_T1_A7
 BV BOUND     x_R2_T2_A7
 BV BOUND     x_R2_T1_B7
 BV BOUND     x_R2_T1_A8
 BV BOUND     x_R2_T2_A8
 BV BOUND     x_R2_T1_B8
 BV BOUND     x_R2_T1_A9
 BV BOUND     x_R3_T2_A7
 BV BOUND     x_R3_T2_B7
 BV BOUND     x_R3_T2_A8
 BV BOUND     x_R3_T2_B8
 BV BOUND     x_R3_T2_A9
 BV BOUND     x_R4_T1_B7
 BV BOUND     x_R4_T1_A8
 BV BOUND     x_R4_T1_B8
 BV BOUND     x_R4_T1_A9
 BV BOUND     x_R4_T1_B9
 BV BOUND     x_R4_T1_A10
 BV BOUND     x_R4_T1_B10
 BV BOUND     x_R4_T1_A11
 BV BOUND     x_R5_T1_A6
 BV BOUND     x_R5_T1_B6
 BV BOUND     x_R5_T1_A7
 BV BOUND     x_R5_T1_B7
 BV BOUND     x_R5_T1_A8
 BV BOUND     x_R5_T1_B8
 BV BOUND     x_R5_T1_A9
 BV BOUND     x_R6_T2_B6
 BV BOUND     x_R6_T2_A7
 BV BOUND     x_R6_T2_B7
 BV BOUND     x_R6_T2_A8
 BV BOUND     x_R6_T2_B8
 BV BOUND     x_R6_T2_A9
 BV BOUND     x_R6_T2_B9
 BV BOUND     x_R7_T1_A8
 BV BOUND     x_R7_T1_B8
 BV BOUND     x_R7_T1_A9
 BV BOUND     x_R7_T1_B9
 BV BOUND     x_R7_T1_A10
ENDATA

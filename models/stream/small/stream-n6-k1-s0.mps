NAME        
ROWS
 N  Obj     
 E  once_R1 
 E  once_R2 
 E  once_R3 
 E  once_R4 
 E  once_R5 
 E  once_R6 
 L  slot_T1_B6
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
 L  seq_R1_R2_t13
 L  seq_R1_R2_t14
 L  seq_R1_R2_t15
 L  seq_R1_R2_t16
 L  seq_R1_R2_t17
 L  seq_R1_R2_t18
 L  seq_R1_R2_t19
 L  seq_R2_R3_t17
 L  seq_R3_R4_t17
 L  seq_R3_R4_t18
 L  seq_R3_R4_t19
 L  seq_R3_R4_t20
 L  seq_R3_R4_t21
 L  seq_R3_R4_t22
 L  seq_R3_R4_t23
 L  seq_R4_R5_t20
 L  seq_R4_R5_t21
 L  seq_R4_R5_t22
 L  seq_R4_R5_t23
 L  seq_R4_R5_t24
 L  seq_R5_R6_t19
 L  seq_R5_R6_t20
 L  seq_R5_R6_t21
 L  seq_R5_R6_t22
 L  seq_R5_R6_t23
 L  cap_T1_A9
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R1_T1_B6  Obj       1769.7889278703838
    x_R1_T1_B6  once_R1   1
    x_R1_T1_B6  slot_T1_B6  1
    x_R1_T1_B6  seq_R1_R2_t13  1
    x_R1_T1_A7  Obj       2169.8419223219512
    x_R1_T1_A7  once_R1   1
    x_R1_T1_A7  slot_T1_A7  1
    x_R1_T1_A7  seq_R1_R2_t13  1
    x_R1_T1_A7  seq_R1_R2_t14  1
    x_R1_T1_B7  Obj       2569.8949167735195
    x_R1_T1_B7  once_R1   1
    x_R1_T1_B7  slot_T1_B7  1
    x_R1_T1_B7  seq_R1_R2_t13  1
    x_R1_T1_B7  seq_R1_R2_t14  1
    x_R1_T1_B7  seq_R1_R2_t15  1
    x_R1_T1_A8  Obj       2969.947911225087
    x_R1_T1_A8  once_R1   1
    x_R1_T1_A8  slot_T1_A8  1
    x_R1_T1_A8  seq_R1_R2_t13  1
    x_R1_T1_A8  seq_R1_R2_t14  1
    x_R1_T1_A8  seq_R1_R2_t15  1
    x_R1_T1_A8  seq_R1_R2_t16  1
    x_R1_T1_B8  Obj       3370.0009056766553
    x_R1_T1_B8  once_R1   1
    x_R1_T1_B8  slot_T1_B8  1
    x_R1_T1_B8  seq_R1_R2_t13  1
    x_R1_T1_B8  seq_R1_R2_t14  1
    x_R1_T1_B8  seq_R1_R2_t15  1
    x_R1_T1_B8  seq_R1_R2_t16  1
    x_R1_T1_B8  seq_R1_R2_t17  1
    x_R1_T1_A9  Obj       3770.0539001282227
    x_R1_T1_A9  once_R1   1
    x_R1_T1_A9  slot_T1_A9  1
    x_R1_T1_A9  seq_R1_R2_t13  1
    x_R1_T1_A9  seq_R1_R2_t14  1
    x_R1_T1_A9  seq_R1_R2_t15  1
    x_R1_T1_A9  seq_R1_R2_t16  1
    x_R1_T1_A9  seq_R1_R2_t17  1
    x_R1_T1_A9  seq_R1_R2_t18  1
    x_R1_T1_A9  cap_T1_A9  1
    x_R1_T1_B9  Obj       4170.1068945797906
    x_R1_T1_B9  once_R1   1
    x_R1_T1_B9  slot_T1_B9  1
    x_R1_T1_B9  seq_R1_R2_t13  1
    x_R1_T1_B9  seq_R1_R2_t14  1
    x_R1_T1_B9  seq_R1_R2_t15  1
    x_R1_T1_B9  seq_R1_R2_t16  1
    x_R1_T1_B9  seq_R1_R2_t17  1
    x_R1_T1_B9  seq_R1_R2_t18  1
    x_R1_T1_B9  seq_R1_R2_t19  1
    x_R2_T1_A6  Obj       759.93593341881569
    x_R2_T1_A6  once_R2   1
    x_R2_T1_B6  Obj       1159.988927870384
    x_R2_T1_B6  once_R2   1
    x_R2_T1_B6  slot_T1_B6  1
    x_R2_T1_B6  seq_R1_R2_t13  -1
    x_R2_T1_A7  Obj       1560.0419223219515
    x_R2_T1_A7  once_R2   1
    x_R2_T1_A7  slot_T1_A7  1
    x_R2_T1_A7  seq_R1_R2_t13  -1
    x_R2_T1_A7  seq_R1_R2_t14  -1
    x_R2_T1_B7  Obj       1960.0949167735198
    x_R2_T1_B7  once_R2   1
    x_R2_T1_B7  slot_T1_B7  1
    x_R2_T1_B7  seq_R1_R2_t13  -1
    x_R2_T1_B7  seq_R1_R2_t14  -1
    x_R2_T1_B7  seq_R1_R2_t15  -1
    x_R2_T1_A8  Obj       2360.1479112250872
    x_R2_T1_A8  once_R2   1
    x_R2_T1_A8  slot_T1_A8  1
    x_R2_T1_A8  seq_R1_R2_t13  -1
    x_R2_T1_A8  seq_R1_R2_t14  -1
    x_R2_T1_A8  seq_R1_R2_t15  -1
    x_R2_T1_A8  seq_R1_R2_t16  -1
    x_R2_T1_B8  Obj       2760.2009056766556
    x_R2_T1_B8  once_R2   1
    x_R2_T1_B8  slot_T1_B8  1
    x_R2_T1_B8  seq_R1_R2_t13  -1
    x_R2_T1_B8  seq_R1_R2_t14  -1
    x_R2_T1_B8  seq_R1_R2_t15  -1
    x_R2_T1_B8  seq_R1_R2_t16  -1
    x_R2_T1_B8  seq_R1_R2_t17  -1
    x_R2_T1_B8  seq_R2_R3_t17  1
    x_R3_T1_A8  Obj       1726.5479112250869
    x_R3_T1_A8  once_R3   1
    x_R3_T1_A8  slot_T1_A8  1
    x_R3_T1_B8  Obj       2126.6009056766552
    x_R3_T1_B8  once_R3   1
    x_R3_T1_B8  slot_T1_B8  1
    x_R3_T1_B8  seq_R2_R3_t17  -1
    x_R3_T1_B8  seq_R3_R4_t17  1
    x_R3_T1_A9  Obj       2526.6539001282226
    x_R3_T1_A9  once_R3   1
    x_R3_T1_A9  slot_T1_A9  1
    x_R3_T1_A9  seq_R2_R3_t17  -1
    x_R3_T1_A9  seq_R3_R4_t17  1
    x_R3_T1_A9  seq_R3_R4_t18  1
    x_R3_T1_A9  cap_T1_A9  1
    x_R3_T1_B9  Obj       2926.706894579791
    x_R3_T1_B9  once_R3   1
    x_R3_T1_B9  slot_T1_B9  1
    x_R3_T1_B9  seq_R2_R3_t17  -1
    x_R3_T1_B9  seq_R3_R4_t17  1
    x_R3_T1_B9  seq_R3_R4_t18  1
    x_R3_T1_B9  seq_R3_R4_t19  1
    x_R3_T1_A10  Obj       3326.7598890313584
    x_R3_T1_A10  once_R3   1
    x_R3_T1_A10  slot_T1_A10  1
    x_R3_T1_A10  seq_R2_R3_t17  -1
    x_R3_T1_A10  seq_R3_R4_t17  1
    x_R3_T1_A10  seq_R3_R4_t18  1
    x_R3_T1_A10  seq_R3_R4_t19  1
    x_R3_T1_A10  seq_R3_R4_t20  1
    x_R3_T1_A10  cap_T1_A9  1
    x_R3_T1_B10  Obj       3726.8128834829267
    x_R3_T1_B10  once_R3   1
    x_R3_T1_B10  slot_T1_B10  1
    x_R3_T1_B10  seq_R2_R3_t17  -1
    x_R3_T1_B10  seq_R3_R4_t17  1
    x_R3_T1_B10  seq_R3_R4_t18  1
    x_R3_T1_B10  seq_R3_R4_t19  1
    x_R3_T1_B10  seq_R3_R4_t20  1
    x_R3_T1_B10  seq_R3_R4_t21  1
    x_R3_T1_A11  Obj       4126.8658779344942
    x_R3_T1_A11  once_R3   1
    x_R3_T1_A11  slot_T1_A11  1
    x_R3_T1_A11  seq_R2_R3_t17  -1
    x_R3_T1_A11  seq_R3_R4_t17  1
    x_R3_T1_A11  seq_R3_R4_t18  1
    x_R3_T1_A11  seq_R3_R4_t19  1
    x_R3_T1_A11  seq_R3_R4_t20  1
    x_R3_T1_A11  seq_R3_R4_t21  1
    x_R3_T1_A11  seq_R3_R4_t22  1
    x_R3_T1_A11  cap_T1_A9  1
    x_R3_T1_B11  Obj       4526.9188723860616
    x_R3_T1_B11  once_R3   1
    x_R3_T1_B11  slot_T1_B11  1
    x_R3_T1_B11  seq_R2_R3_t17  -1
    x_R3_T1_B11  seq_R3_R4_t17  1
    x_R3_T1_B11  seq_R3_R4_t18  1
    x_R3_T1_B11  seq_R3_R4_t19  1
    x_R3_T1_B11  seq_R3_R4_t20  1
    x_R3_T1_B11  seq_R3_R4_t21  1
    x_R3_T1_B11  seq_R3_R4_t22  1
    x_R3_T1_B11  seq_R3_R4_t23  1
    x_R4_T1_A8  Obj       1111.847911225087
    x_R4_T1_A8  once_R4   1
    x_R4_T1_A8  slot_T1_A8  1
    x_R4_T1_B8  Obj       1511.9009056766554
    x_R4_T1_B8  once_R4   1
    x_R4_T1_B8  slot_T1_B8  1
    x_R4_T1_B8  seq_R3_R4_t17  -1
    x_R4_T1_A9  Obj       1911.9539001282228
    x_R4_T1_A9  once_R4   1
    x_R4_T1_A9  slot_T1_A9  1
    x_R4_T1_A9  seq_R3_R4_t17  -1
    x_R4_T1_A9  seq_R3_R4_t18  -1
    x_R4_T1_A9  cap_T1_A9  1
    x_R4_T1_B9  Obj       2312.0068945797912
    x_R4_T1_B9  once_R4   1
    x_R4_T1_B9  slot_T1_B9  1
    x_R4_T1_B9  seq_R3_R4_t17  -1
    x_R4_T1_B9  seq_R3_R4_t18  -1
    x_R4_T1_B9  seq_R3_R4_t19  -1
    x_R4_T1_A10  Obj       2712.0598890313586
    x_R4_T1_A10  once_R4   1
    x_R4_T1_A10  slot_T1_A10  1
    x_R4_T1_A10  seq_R3_R4_t17  -1
    x_R4_T1_A10  seq_R3_R4_t18  -1
    x_R4_T1_A10  seq_R3_R4_t19  -1
    x_R4_T1_A10  seq_R3_R4_t20  -1
    x_R4_T1_A10  seq_R4_R5_t20  1
    x_R4_T1_A10  cap_T1_A9  1
    x_R4_T1_B10  Obj       3112.1128834829269
    x_R4_T1_B10  once_R4   1
    x_R4_T1_B10  slot_T1_B10  1
    x_R4_T1_B10  seq_R3_R4_t17  -1
    x_R4_T1_B10  seq_R3_R4_t18  -1
    x_R4_T1_B10  seq_R3_R4_t19  -1
    x_R4_T1_B10  seq_R3_R4_t20  -1
    x_R4_T1_B10  seq_R3_R4_t21  -1
    x_R4_T1_B10  seq_R4_R5_t20  1
    x_R4_T1_B10  seq_R4_R5_t21  1
    x_R4_T1_A11  Obj       3512.1658779344943
    x_R4_T1_A11  once_R4   1
    x_R4_T1_A11  slot_T1_A11  1
    x_R4_T1_A11  seq_R3_R4_t17  -1
    x_R4_T1_A11  seq_R3_R4_t18  -1
    x_R4_T1_A11  seq_R3_R4_t19  -1
    x_R4_T1_A11  seq_R3_R4_t20  -1
    x_R4_T1_A11  seq_R3_R4_t21  -1
    x_R4_T1_A11  seq_R3_R4_t22  -1
    x_R4_T1_A11  seq_R4_R5_t20  1
    x_R4_T1_A11  seq_R4_R5_t21  1
    x_R4_T1_A11  seq_R4_R5_t22  1
    x_R4_T1_A11  cap_T1_A9  1
    x_R4_T1_B11  Obj       3912.2188723860618
    x_R4_T1_B11  once_R4   1
    x_R4_T1_B11  slot_T1_B11  1
    x_R4_T1_B11  seq_R3_R4_t17  -1
    x_R4_T1_B11  seq_R3_R4_t18  -1
    x_R4_T1_B11  seq_R3_R4_t19  -1
    x_R4_T1_B11  seq_R3_R4_t20  -1
    x_R4_T1_B11  seq_R3_R4_t21  -1
    x_R4_T1_B11  seq_R3_R4_t22  -1
    x_R4_T1_B11  seq_R3_R4_t23  -1
    x_R4_T1_B11  seq_R4_R5_t20  1
    x_R4_T1_B11  seq_R4_R5_t21  1
    x_R4_T1_B11  seq_R4_R5_t22  1
    x_R4_T1_B11  seq_R4_R5_t23  1
    x_R4_T1_A12  Obj       4312.271866837631
    x_R4_T1_A12  once_R4   1
    x_R4_T1_A12  slot_T1_A12  1
    x_R4_T1_A12  seq_R3_R4_t17  -1
    x_R4_T1_A12  seq_R3_R4_t18  -1
    x_R4_T1_A12  seq_R3_R4_t19  -1
    x_R4_T1_A12  seq_R3_R4_t20  -1
    x_R4_T1_A12  seq_R3_R4_t21  -1
    x_R4_T1_A12  seq_R3_R4_t22  -1
    x_R4_T1_A12  seq_R3_R4_t23  -1
    x_R4_T1_A12  seq_R4_R5_t20  1
    x_R4_T1_A12  seq_R4_R5_t21  1
    x_R4_T1_A12  seq_R4_R5_t22  1
    x_R4_T1_A12  seq_R4_R5_t23  1
    x_R4_T1_A12  seq_R4_R5_t24  1
    x_R4_T1_A12  cap_T1_A9  1
    x_R5_T1_B9  Obj       686.70689457979097
    x_R5_T1_B9  once_R5   1
    x_R5_T1_B9  slot_T1_B9  1
    x_R5_T1_B9  seq_R5_R6_t19  1
    x_R5_T1_A10  Obj       1086.7598890313584
    x_R5_T1_A10  once_R5   1
    x_R5_T1_A10  slot_T1_A10  1
    x_R5_T1_A10  seq_R4_R5_t20  -1
    x_R5_T1_A10  seq_R5_R6_t19  1
    x_R5_T1_A10  seq_R5_R6_t20  1
    x_R5_T1_B10  Obj       1486.8128834829267
    x_R5_T1_B10  once_R5   1
    x_R5_T1_B10  slot_T1_B10  1
    x_R5_T1_B10  seq_R4_R5_t20  -1
    x_R5_T1_B10  seq_R4_R5_t21  -1
    x_R5_T1_B10  seq_R5_R6_t19  1
    x_R5_T1_B10  seq_R5_R6_t20  1
    x_R5_T1_B10  seq_R5_R6_t21  1
    x_R5_T1_A11  Obj       1886.8658779344942
    x_R5_T1_A11  once_R5   1
    x_R5_T1_A11  slot_T1_A11  1
    x_R5_T1_A11  seq_R4_R5_t20  -1
    x_R5_T1_A11  seq_R4_R5_t21  -1
    x_R5_T1_A11  seq_R4_R5_t22  -1
    x_R5_T1_A11  seq_R5_R6_t19  1
    x_R5_T1_A11  seq_R5_R6_t20  1
    x_R5_T1_A11  seq_R5_R6_t21  1
    x_R5_T1_A11  seq_R5_R6_t22  1
    x_R5_T1_B11  Obj       2286.9188723860616
    x_R5_T1_B11  once_R5   1
    x_R5_T1_B11  slot_T1_B11  1
    x_R5_T1_B11  seq_R4_R5_t20  -1
    x_R5_T1_B11  seq_R4_R5_t21  -1
    x_R5_T1_B11  seq_R4_R5_t22  -1
    x_R5_T1_B11  seq_R4_R5_t23  -1
    x_R5_T1_B11  seq_R5_R6_t19  1
    x_R5_T1_B11  seq_R5_R6_t20  1
    x_R5_T1_B11  seq_R5_R6_t21  1
    x_R5_T1_B11  seq_R5_R6_t22  1
    x_R5_T1_B11  seq_R5_R6_t23  1
    x_R6_T1_A9  Obj       903.95390012822281
    x_R6_T1_A9  once_R6   1
    x_R6_T1_A9  slot_T1_A9  1
    x_R6_T1_A9  cap_T1_A9  1
    x_R6_T1_B9  Obj       1304.0068945797912
    x_R6_T1_B9  once_R6   1
    x_R6_T1_B9  slot_T1_B9  1
    x_R6_T1_B9  seq_R5_R6_t19  -1
    x_R6_T1_A10  Obj       1704.0598890313586
    x_R6_T1_A10  once_R6   1
    x_R6_T1_A10  slot_T1_A10  1
    x_R6_T1_A10  seq_R5_R6_t19  -1
    x_R6_T1_A10  seq_R5_R6_t20  -1
    x_R6_T1_A10  cap_T1_A9  1
    x_R6_T1_B10  Obj       2104.1128834829269
    x_R6_T1_B10  once_R6   1
    x_R6_T1_B10  slot_T1_B10  1
    x_R6_T1_B10  seq_R5_R6_t19  -1
    x_R6_T1_B10  seq_R5_R6_t20  -1
    x_R6_T1_B10  seq_R5_R6_t21  -1
    x_R6_T1_A11  Obj       2504.1658779344943
    x_R6_T1_A11  once_R6   1
    x_R6_T1_A11  slot_T1_A11  1
    x_R6_T1_A11  seq_R5_R6_t19  -1
    x_R6_T1_A11  seq_R5_R6_t20  -1
    x_R6_T1_A11  seq_R5_R6_t21  -1
    x_R6_T1_A11  seq_R5_R6_t22  -1
    x_R6_T1_A11  cap_T1_A9  1
    x_R6_T1_B11  Obj       2904.2188723860618
    x_R6_T1_B11  once_R6   1
    x_R6_T1_B11  slot_T1_B11  1
    x_R6_T1_B11  seq_R5_R6_t19  -1
    x_R6_T1_B11  seq_R5_R6_t20  -1
    x_R6_T1_B11  seq_R5_R6_t21  -1
    x_R6_T1_B11  seq_R5_R6_t22  -1
    x_R6_T1_B11  seq_R5_R6_t23  -1
    x_R6_T1_A12  Obj       3304.271866837631
    x_R6_T1_A12  once_R6   1
    x_R6_T1_A12  slot_T1_A12  1
    x_R6_T1_A12  seq_R5_R6_t19  -1
    x_R6_T1_A12  seq_R5_R6_t20  -1
    x_R6_T1_A12  seq_R5_R6_t21  -1
    x_R6_T1_A12  seq_R5_R6_t22  -1
    x_R6_T1_A12  seq_R5_R6_t23  -1
    x_R6_T1_A12  cap_T1_A9  1
    MARK0001  'MARKER'                 'INTEND'
RHS
    RHS_V     once_R1   1
    RHS_V     once_R2   1
    RHS_V     once_R3   1
    RHS_V     once_R4   1
    RHS_V     once_R5   1
    RHS_V     once_R6   1
    RHS_V     slot_T1_B6  1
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
BOUNDS
 BV BOUND     x_R1_T1_B6
 BV BOUND     x_R1_T1_A7
 BV BOUND     x_R1_T1_B7
 BV BOUND     x_R1_T1_A8
 BV BOUND     x_R1_T1_B8
 BV BOUND     x_R1_T1_A9
 BV BOUND     x_R1_T1_B9
 BV BOUND     x_R2_T1_A6
 BV BOUND     x_R2_T1_B6
 BV BOUND     x_R2_T1_A7
 BV BOUND     x_R2_T1_B7
 BV BOUND     x_R2_T1_A8
 BV BOUND     x_R2_T1_B8
 BV BOUND     x_R3_T1_A8
 BV BOUND     x_R3_T1_B8
 BV BOUND     x_R3_T1_A9
 BV BOUND     x_R3_T1_B9
 BV BOUND     x_R3_T1_A10
 BV BOUND     x_R3_T1_B10
 BV BOUND     x_R3_T1_A11
 BV BOUND     x_R3_T1_B11
 BV BOUND     x_R4_T1_A8
 BV BOUND     x_R4_T1_B8
 BV BOUND     x_R4_T1_A9
 BV BOUND     x_R4_T1_B9
 BV BOUND     x_R4_T1_A10
 BV BOUND     x_R4_T1_B10
 BV BOUND     x_R4_T1_A11
 BV BOUND     x_R4_T1_B11
 BV BOUND     x_R4_T1_A12
 BV BOUND     x_R5_T1_B9
 BV BOUND     x_R5_T1_A10
 BV BOUND     x_R5_T1_B10
 BV BOUND     x_R5_T1_A11
 BV BOUND     x_R5_T1_B11
 BV BOUND     x_R6_T1_A9
 BV BOUND     x_R6_T1_B9
 BV BOUND     x_R6_T1_A10
 BV BOUND     x_R6_T1_B10
 BV BOUND     x_R6_T1_A11
 BV BOUND     x_R6_T1_B11
 BV BOUND     x_R6_T1_A12
ENDATA

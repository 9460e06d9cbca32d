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
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R1_T1_B6  Obj       1876.3889278703837
    x_R1_T1_B6  once_R1   1
    x_R1_T1_B6  slot_T1_B6  1
    x_R1_T1_B6  seq_R1_R2_t13  1
    x_R1_T1_A7  Obj       2276.4419223219511
    x_R1_T1_A7  once_R1   1
    x_R1_T1_A7  slot_T1_A7  1
    x_R1_T1_A7  seq_R1_R2_t13  1
    x_R1_T1_A7  seq_R1_R2_t14  1
    x_R1_T1_B7  Obj       2676.4949167735194
    x_R1_T1_B7  once_R1   1
    x_R1_T1_B7  slot_T1_B7  1
    x_R1_T1_B7  seq_R1_R2_t13  1
    x_R1_T1_B7  seq_R1_R2_t14  1
    x_R1_T1_B7  seq_R1_R2_t15  1
    x_R1_T1_A8  Obj       3076.5479112250869
    x_R1_T1_A8  once_R1   1
    x_R1_T1_A8  slot_T1_A8  1
    x_R1_T1_A8  seq_R1_R2_t13  1
    x_R1_T1_A8  seq_R1_R2_t14  1
    x_R1_T1_A8  seq_R1_R2_t15  1
    x_R1_T1_A8  seq_R1_R2_t16  1
    x_R1_T1_B8  Obj       3476.6009056766552
    x_R1_T1_B8  once_R1   1
    x_R1_T1_B8  slot_T1_B8  1
    x_R1_T1_B8  seq_R1_R2_t13  1
    x_R1_T1_B8  seq_R1_R2_t14  1
    x_R1_T1_B8  seq_R1_R2_t15  1
    x_R1_T1_B8  seq_R1_R2_t16  1
    x_R1_T1_B8  seq_R1_R2_t17  1
    x_R1_T1_A9  Obj       3876.6539001282226
    x_R1_T1_A9  once_R1   1
    x_R1_T1_A9  slot_T1_A9  1
    x_R1_T1_A9  seq_R1_R2_t13  1
    x_R1_T1_A9  seq_R1_R2_t14  1
    x_R1_T1_A9  seq_R1_R2_t15  1
    x_R1_T1_A9  seq_R1_R2_t16  1
    x_R1_T1_A9  seq_R1_R2_t17  1
    x_R1_T1_A9  seq_R1_R2_t18  1
    x_R1_T1_B9  Obj       4276.706894579791
    x_R1_T1_B9  once_R1   1
    x_R1_T1_B9  slot_T1_B9  1
    x_R1_T1_B9  seq_R1_R2_t13  1
    x_R1_T1_B9  seq_R1_R2_t14  1
    x_R1_T1_B9  seq_R1_R2_t15  1
    x_R1_T1_B9  seq_R1_R2_t16  1
    x_R1_T1_B9  seq_R1_R2_t17  1
    x_R1_T1_B9  seq_R1_R2_t18  1
    x_R1_T1_B9  seq_R1_R2_t19  1
    x_R2_T1_B5  Obj       599.48293896724726
    x_R2_T1_B5  once_R2   1
    x_R2_T1_A6  Obj       999.5359334188156
    x_R2_T1_A6  once_R2   1
    x_R2_T1_B6  Obj       1399.5889278703839
    x_R2_T1_B6  once_R2   1
    x_R2_T1_B6  slot_T1_B6  1
    x_R2_T1_B6  seq_R1_R2_t13  -1
    x_R2_T1_A7  Obj       1799.6419223219514
    x_R2_T1_A7  once_R2   1
    x_R2_T1_A7  slot_T1_A7  1
    x_R2_T1_A7  seq_R1_R2_t13  -1
    x_R2_T1_A7  seq_R1_R2_t14  -1
    x_R2_T1_B7  Obj       2199.6949167735197
    x_R2_T1_B7  once_R2   1
    x_R2_T1_B7  slot_T1_B7  1
    x_R2_T1_B7  seq_R1_R2_t13  -1
    x_R2_T1_B7  seq_R1_R2_t14  -1
    x_R2_T1_B7  seq_R1_R2_t15  -1
    x_R2_T1_A8  Obj       2599.7479112250871
    x_R2_T1_A8  once_R2   1
    x_R2_T1_A8  slot_T1_A8  1
    x_R2_T1_A8  seq_R1_R2_t13  -1
    x_R2_T1_A8  seq_R1_R2_t14  -1
    x_R2_T1_A8  seq_R1_R2_t15  -1
    x_R2_T1_A8  seq_R1_R2_t16  -1
    x_R2_T1_B8  Obj       2999.8009056766555
    x_R2_T1_B8  once_R2   1
    x_R2_T1_B8  slot_T1_B8  1
    x_R2_T1_B8  seq_R1_R2_t13  -1
    x_R2_T1_B8  seq_R1_R2_t14  -1
    x_R2_T1_B8  seq_R1_R2_t15  -1
    x_R2_T1_B8  seq_R1_R2_t16  -1
    x_R2_T1_B8  seq_R1_R2_t17  -1
    x_R2_T1_B8  seq_R2_R3_t17  1
    x_R3_T1_A8  Obj       1900.9479112250874
    x_R3_T1_A8  once_R3   1
    x_R3_T1_A8  slot_T1_A8  1
    x_R3_T1_B8  Obj       2301.0009056766557
    x_R3_T1_B8  once_R3   1
    x_R3_T1_B8  slot_T1_B8  1
    x_R3_T1_B8  seq_R2_R3_t17  -1
    x_R3_T1_B8  seq_R3_R4_t17  1
    x_R3_T1_A9  Obj       2701.0539001282232
    x_R3_T1_A9  once_R3   1
    x_R3_T1_A9  slot_T1_A9  1
    x_R3_T1_A9  seq_R2_R3_t17  -1
    x_R3_T1_A9  seq_R3_R4_t17  1
    x_R3_T1_A9  seq_R3_R4_t18  1
    x_R3_T1_B9  Obj       3101.1068945797915
    x_R3_T1_B9  once_R3   1
    x_R3_T1_B9  slot_T1_B9  1
    x_R3_T1_B9  seq_R2_R3_t17  -1
    x_R3_T1_B9  seq_R3_R4_t17  1
    x_R3_T1_B9  seq_R3_R4_t18  1
    x_R3_T1_B9  seq_R3_R4_t19  1
    x_R3_T1_A10  Obj       3501.1598890313589
    x_R3_T1_A10  once_R3   1
    x_R3_T1_A10  slot_T1_A10  1
    x_R3_T1_A10  seq_R2_R3_t17  -1
    x_R3_T1_A10  seq_R3_R4_t17  1
    x_R3_T1_A10  seq_R3_R4_t18  1
    x_R3_T1_A10  seq_R3_R4_t19  1
    x_R3_T1_A10  seq_R3_R4_t20  1
    x_R3_T1_B10  Obj       3901.2128834829273
    x_R3_T1_B10  once_R3   1
    x_R3_T1_B10  slot_T1_B10  1
    x_R3_T1_B10  seq_R2_R3_t17  -1
    x_R3_T1_B10  seq_R3_R4_t17  1
    x_R3_T1_B10  seq_R3_R4_t18  1
    x_R3_T1_B10  seq_R3_R4_t19  1
    x_R3_T1_B10  seq_R3_R4_t20  1
    x_R3_T1_B10  seq_R3_R4_t21  1
    x_R3_T1_A11  Obj       4301.2658779344947
    x_R3_T1_A11  once_R3   1
    x_R3_T1_A11  slot_T1_A11  1
    x_R3_T1_A11  seq_R2_R3_t17  -1
    x_R3_T1_A11  seq_R3_R4_t17  1
    x_R3_T1_A11  seq_R3_R4_t18  1
    x_R3_T1_A11  seq_R3_R4_t19  1
    x_R3_T1_A11  seq_R3_R4_t20  1
    x_R3_T1_A11  seq_R3_R4_t21  1
    x_R3_T1_A11  seq_R3_R4_t22  1
    x_R3_T1_B11  Obj       4701.3188723860621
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
    x_R4_T1_A8  Obj       1339.847911225087
    x_R4_T1_A8  once_R4   1
    x_R4_T1_A8  slot_T1_A8  1
    x_R4_T1_B8  Obj       1739.9009056766554
    x_R4_T1_B8  once_R4   1
    x_R4_T1_B8  slot_T1_B8  1
    x_R4_T1_B8  seq_R3_R4_t17  -1
    x_R4_T1_A9  Obj       2139.9539001282228
    x_R4_T1_A9  once_R4   1
    x_R4_T1_A9  slot_T1_A9  1
    x_R4_T1_A9  seq_R3_R4_t17  -1
    x_R4_T1_A9  seq_R3_R4_t18  -1
    x_R4_T1_B9  Obj       2540.0068945797912
    x_R4_T1_B9  once_R4   1
    x_R4_T1_B9  slot_T1_B9  1
    x_R4_T1_B9  seq_R3_R4_t17  -1
    x_R4_T1_B9  seq_R3_R4_t18  -1
    x_R4_T1_B9  seq_R3_R4_t19  -1
    x_R4_T1_A10  Obj       2940.0598890313586
    x_R4_T1_A10  once_R4   1
    x_R4_T1_A10  slot_T1_A10  1
    x_R4_T1_A10  seq_R3_R4_t17  -1
    x_R4_T1_A10  seq_R3_R4_t18  -1
    x_R4_T1_A10  seq_R3_R4_t19  -1
    x_R4_T1_A10  seq_R3_R4_t20  -1
    x_R4_T1_A10  seq_R4_R5_t20  1
    x_R4_T1_B10  Obj       3340.1128834829269
    x_R4_T1_B10  once_R4   1
    x_R4_T1_B10  slot_T1_B10  1
    x_R4_T1_B10  seq_R3_R4_t17  -1
    x_R4_T1_B10  seq_R3_R4_t18  -1
    x_R4_T1_B10  seq_R3_R4_t19  -1
    x_R4_T1_B10  seq_R3_R4_t20  -1
    x_R4_T1_B10  seq_R3_R4_t21  -1
    x_R4_T1_B10  seq_R4_R5_t20  1
    x_R4_T1_B10  seq_R4_R5_t21  1
    x_R4_T1_A11  Obj       3740.1658779344943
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
    x_R4_T1_B11  Obj       4140.2188723860618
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
    x_R4_T1_A12  Obj       4540.271866837631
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
    x_R5_T1_B9  Obj       691.80689457979133
    x_R5_T1_B9  once_R5   1
    x_R5_T1_B9  slot_T1_B9  1
    x_R5_T1_B9  seq_R5_R6_t19  1
    x_R5_T1_A10  Obj       1091.8598890313588
    x_R5_T1_A10  once_R5   1
    x_R5_T1_A10  slot_T1_A10  1
    x_R5_T1_A10  seq_R4_R5_t20  -1
    x_R5_T1_A10  seq_R5_R6_t19  1
    x_R5_T1_A10  seq_R5_R6_t20  1
    x_R5_T1_B10  Obj       1491.9128834829271
    x_R5_T1_B10  once_R5   1
    x_R5_T1_B10  slot_T1_B10  1
    x_R5_T1_B10  seq_R4_R5_t20  -1
    x_R5_T1_B10  seq_R4_R5_t21  -1
    x_R5_T1_B10  seq_R5_R6_t19  1
    x_R5_T1_B10  seq_R5_R6_t20  1
    x_R5_T1_B10  seq_R5_R6_t21  1
    x_R5_T1_A11  Obj       1891.9658779344945
    x_R5_T1_A11  once_R5   1
    x_R5_T1_A11  slot_T1_A11  1
    x_R5_T1_A11  seq_R4_R5_t20  -1
    x_R5_T1_A11  seq_R4_R5_t21  -1
    x_R5_T1_A11  seq_R4_R5_t22  -1
    x_R5_T1_A11  seq_R5_R6_t19  1
    x_R5_T1_A11  seq_R5_R6_t20  1
    x_R5_T1_A11  seq_R5_R6_t21  1
    x_R5_T1_A11  seq_R5_R6_t22  1
    x_R5_T1_B11  Obj       2292.018872386062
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
    x_R6_T1_A9  Obj       934.75390012822299
    x_R6_T1_A9  once_R6   1
    x_R6_T1_A9  slot_T1_A9  1
    x_R6_T1_B9  Obj       1334.8068945797913
    x_R6_T1_B9  once_R6   1
    x_R6_T1_B9  slot_T1_B9  1
    x_R6_T1_B9  seq_R5_R6_t19  -1
    x_R6_T1_A10  Obj       1734.8598890313588
    x_R6_T1_A10  once_R6   1
    x_R6_T1_A10  slot_T1_A10  1
    x_R6_T1_A10  seq_R5_R6_t19  -1
    x_R6_T1_A10  seq_R5_R6_t20  -1
    x_R6_T1_B10  Obj       2134.9128834829271
    x_R6_T1_B10  once_R6   1
    x_R6_T1_B10  slot_T1_B10  1
    x_R6_T1_B10  seq_R5_R6_t19  -1
    x_R6_T1_B10  seq_R5_R6_t20  -1
    x_R6_T1_B10  seq_R5_R6_t21  -1
    x_R6_T1_A11  Obj       2534.9658779344945
    x_R6_T1_A11  once_R6   1
    x_R6_T1_A11  slot_T1_A11  1
    x_R6_T1_A11  seq_R5_R6_t19  -1
    x_R6_T1_A11  seq_R5_R6_t20  -1
    x_R6_T1_A11  seq_R5_R6_t21  -1
    x_R6_T1_A11  seq_R5_R6_t22  -1
    x_R6_T1_B11  Obj       2935.018872386062
    x_R6_T1_B11  once_R6   1
    x_R6_T1_B11  slot_T1_B11  1
    x_R6_T1_B11  seq_R5_R6_t19  -1
    x_R6_T1_B11  seq_R5_R6_t20  -1
    x_R6_T1_B11  seq_R5_R6_t21  -1
    x_R6_T1_B11  seq_R5_R6_t22  -1
    x_R6_T1_B11  seq_R5_R6_t23  -1
    x_R6_T1_A12  Obj       3335.0718668376312
    x_R6_T1_A12  once_R6   1
    x_R6_T1_A12  slot_T1_A12  1
    x_R6_T1_A12  seq_R5_R6_t19  -1
    x_R6_T1_A12  seq_R5_R6_t20  -1
    x_R6_T1_A12  seq_R5_R6_t21  -1
    x_R6_T1_A12  seq_R5_R6_t22  -1
    x_R6_T1_A12  seq_R5_R6_t23  -1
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
BOUNDS
 BV BOUND     x_R1_T1_B6
 BV BOUND     x_R1_T1_A7
 BV BOUND     x_R1_T1_B7
 BV BOUND     x_R1_T1_A8
 BV BOUND     x_R1_T1_B8
 BV BOUND     x_R1_T1_A9
 BV BOUND     x_R1_T1_B9
 BV BOUND     x_R2_T1_B5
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

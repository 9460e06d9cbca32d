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
 L  seq_R4_R5_t23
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
    x_R1_T1_A5  Obj       1480.7299445156791
    x_R1_T1_A5  once_R1   1
    x_R1_T1_B5  Obj       1880.782938967247
    x_R1_T1_B5  once_R1   1
    x_R1_T1_A6  Obj       2280.8359334188153
    x_R1_T1_A6  once_R1   1
    x_R1_T1_B6  Obj       2680.8889278703837
    x_R1_T1_B6  once_R1   1
    x_R1_T1_A7  Obj       3080.9419223219511
    x_R1_T1_A7  once_R1   1
    x_R1_T1_A7  slot_T1_A7  1
    x_R1_T1_B7  Obj       3480.9949167735194
    x_R1_T1_B7  once_R1   1
    x_R1_T1_B7  slot_T1_B7  1
    x_R1_T1_A8  Obj       3881.0479112250869
    x_R1_T1_A8  once_R1   1
    x_R1_T1_A8  slot_T1_A8  1
    x_R1_T1_A8  seq_R1_R2_t16  1
    x_R1_T1_B8  Obj       4281.1009056766552
    x_R1_T1_B8  once_R1   1
    x_R1_T1_B8  slot_T1_B8  1
    x_R1_T1_B8  seq_R1_R2_t16  1
    x_R1_T1_B8  seq_R1_R2_t17  1
    x_R1_T1_B8  cap_T1_B8  1
    x_R1_T1_A9  Obj       4681.1539001282226
    x_R1_T1_A9  once_R1   1
    x_R1_T1_A9  slot_T1_A9  1
    x_R1_T1_A9  seq_R1_R2_t16  1
    x_R1_T1_A9  seq_R1_R2_t17  1
    x_R1_T1_A9  seq_R1_R2_t18  1
    x_R1_T1_A9  cap_T1_A9  1
    x_R2_T1_B7  Obj       469.49491677351944
    x_R2_T1_B7  once_R2   1
    x_R2_T1_B7  slot_T1_B7  1
    x_R2_T1_A8  Obj       869.54791122508686
    x_R2_T1_A8  once_R2   1
    x_R2_T1_A8  slot_T1_A8  1
    x_R2_T1_A8  seq_R1_R2_t16  -1
    x_R2_T1_B8  Obj       1269.6009056766552
    x_R2_T1_B8  once_R2   1
    x_R2_T1_B8  slot_T1_B8  1
    x_R2_T1_B8  seq_R1_R2_t16  -1
    x_R2_T1_B8  seq_R1_R2_t17  -1
    x_R2_T1_B8  cap_T1_B8  1
    x_R2_T1_A9  Obj       1669.6539001282226
    x_R2_T1_A9  once_R2   1
    x_R2_T1_A9  slot_T1_A9  1
    x_R2_T1_A9  seq_R1_R2_t16  -1
    x_R2_T1_A9  seq_R1_R2_t17  -1
    x_R2_T1_A9  seq_R1_R2_t18  -1
    x_R2_T1_A9  seq_R2_R3_t18  1
    x_R2_T1_A9  cap_T1_A9  1
    x_R2_T1_B9  Obj       2069.706894579791
    x_R2_T1_B9  once_R2   1
    x_R2_T1_B9  slot_T1_B9  1
    x_R2_T1_B9  seq_R1_R2_t16  -1
    x_R2_T1_B9  seq_R1_R2_t17  -1
    x_R2_T1_B9  seq_R1_R2_t18  -1
    x_R2_T1_B9  seq_R2_R3_t18  1
    x_R2_T1_B9  seq_R2_R3_t19  1
    x_R2_T1_B9  cap_T1_B8  1
    x_R2_T1_B9  cap_T1_B9  1
    x_R3_T1_B8  Obj       492.6009056766552
    x_R3_T1_B8  once_R3   1
    x_R3_T1_B8  slot_T1_B8  1
    x_R3_T1_B9  Obj       1292.706894579791
    x_R3_T1_B9  once_R3   1
    x_R3_T1_B9  slot_T1_B9  1
    x_R3_T1_B9  seq_R2_R3_t18  -1
    x_R3_T1_B9  seq_R2_R3_t19  -1
    x_R3_T1_B9  seq_R3_R4_t19  1
    x_R3_T1_B9  cap_T1_B9  1
    x_R3_T1_A10  Obj       1692.7598890313584
    x_R3_T1_A10  once_R3   1
    x_R3_T1_A10  slot_T1_A10  1
    x_R3_T1_A10  seq_R2_R3_t18  -1
    x_R3_T1_A10  seq_R2_R3_t19  -1
    x_R3_T1_A10  seq_R3_R4_t19  1
    x_R3_T1_A10  seq_R3_R4_t20  1
    x_R4_T1_A9  Obj       404.75390012822299
    x_R4_T1_A9  once_R4   1
    x_R4_T1_A9  slot_T1_A9  1
    x_R4_T1_A9  seq_R4_R5_t18  1
    x_R4_T1_B9  Obj       804.80689457979133
    x_R4_T1_B9  once_R4   1
    x_R4_T1_B9  slot_T1_B9  1
    x_R4_T1_B9  seq_R3_R4_t19  -1
    x_R4_T1_B9  seq_R4_R5_t18  1
    x_R4_T1_B9  seq_R4_R5_t19  1
    x_R4_T1_A10  Obj       1204.8598890313588
    x_R4_T1_A10  once_R4   1
    x_R4_T1_A10  slot_T1_A10  1
    x_R4_T1_A10  seq_R3_R4_t19  -1
    x_R4_T1_A10  seq_R3_R4_t20  -1
    x_R4_T1_A10  seq_R4_R5_t18  1
    x_R4_T1_A10  seq_R4_R5_t19  1
    x_R4_T1_A10  seq_R4_R5_t20  1
    x_R4_T1_B10  Obj       1604.9128834829271
    x_R4_T1_B10  once_R4   1
    x_R4_T1_B10  slot_T1_B10  1
    x_R4_T1_B10  seq_R3_R4_t19  -1
    x_R4_T1_B10  seq_R3_R4_t20  -1
    x_R4_T1_B10  seq_R4_R5_t18  1
    x_R4_T1_B10  seq_R4_R5_t19  1
    x_R4_T1_B10  seq_R4_R5_t20  1
    x_R4_T1_B10  seq_R4_R5_t21  1
    x_R4_T1_A11  Obj       2004.9658779344945
    x_R4_T1_A11  once_R4   1
    x_R4_T1_A11  slot_T1_A11  1
    x_R4_T1_A11  seq_R3_R4_t19  -1
    x_R4_T1_A11  seq_R3_R4_t20  -1
    x_R4_T1_A11  seq_R4_R5_t18  1
    x_R4_T1_A11  seq_R4_R5_t19  1
    x_R4_T1_A11  seq_R4_R5_t20  1
    x_R4_T1_A11  seq_R4_R5_t21  1
    x_R4_T1_A11  seq_R4_R5_t22  1
    x_R4_T1_B11  Obj       2405.018872386062
    x_R4_T1_B11  once_R4   1
    x_R4_T1_B11  slot_T1_B11  1
    x_R4_T1_B11  seq_R3_R4_t19  -1
    x_R4_T1_B11  seq_R3_R4_t20  -1
    x_R4_T1_B11  seq_R4_R5_t18  1
    x_R4_T1_B11  seq_R4_R5_t19  1
    x_R4_T1_B11  seq_R4_R5_t20  1
    x_R4_T1_B11  seq_R4_R5_t21  1
    x_R4_T1_B11  seq_R4_R5_t22  1
    x_R4_T1_B11  seq_R4_R5_t23  1
    x_R5_T1_A7  Obj       1398.7419223219513
    x_R5_T1_A7  once_R5   1
    x_R5_T1_A7  slot_T1_A7  1
    x_R5_T1_B7  Obj       1798.7949167735196
    x_R5_T1_B7  once_R5   1
    x_R5_T1_B7  slot_T1_B7  1
    x_R5_T1_A8  Obj       2198.847911225087
    x_R5_T1_A8  once_R5   1
    x_R5_T1_A8  slot_T1_A8  1
    x_R5_T1_A8  seq_R5_R6_t16  1
    x_R5_T1_B8  Obj       2598.9009056766554
    x_R5_T1_B8  once_R5   1
    x_R5_T1_B8  slot_T1_B8  1
    x_R5_T1_B8  seq_R5_R6_t16  1
    x_R5_T1_B8  seq_R5_R6_t17  1
    x_R5_T1_B8  cap_T1_B8  1
    x_R5_T1_A9  Obj       2998.9539001282228
    x_R5_T1_A9  once_R5   1
    x_R5_T1_A9  slot_T1_A9  1
    x_R5_T1_A9  seq_R4_R5_t18  -1
    x_R5_T1_A9  seq_R5_R6_t16  1
    x_R5_T1_A9  seq_R5_R6_t17  1
    x_R5_T1_A9  seq_R5_R6_t18  1
    x_R5_T1_A9  cap_T1_A9  1
    x_R5_T1_B9  Obj       3399.0068945797912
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
    x_R5_T1_A10  Obj       3799.0598890313586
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
    x_R5_T1_B10  Obj       4199.1128834829269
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
    x_R5_T1_A11  Obj       4599.1658779344943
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
    x_R5_T1_B11  Obj       4999.2188723860618
    x_R5_T1_B11  once_R5   1
    x_R5_T1_B11  slot_T1_B11  1
    x_R5_T1_B11  seq_R4_R5_t18  -1
    x_R5_T1_B11  seq_R4_R5_t19  -1
    x_R5_T1_B11  seq_R4_R5_t20  -1
    x_R5_T1_B11  seq_R4_R5_t21  -1
    x_R5_T1_B11  seq_R4_R5_t22  -1
    x_R5_T1_B11  seq_R4_R5_t23  -1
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
    x_R6_T1_B7  Obj       971.0949167735198
    x_R6_T1_B7  once_R6   1
    x_R6_T1_B7  slot_T1_B7  1
    x_R6_T1_A8  Obj       1371.1479112250872
    x_R6_T1_A8  once_R6   1
    x_R6_T1_A8  slot_T1_A8  1
    x_R6_T1_A8  seq_R5_R6_t16  -1
    x_R6_T1_B8  Obj       1771.2009056766556
    x_R6_T1_B8  once_R6   1
    x_R6_T1_B8  slot_T1_B8  1
    x_R6_T1_B8  seq_R5_R6_t16  -1
    x_R6_T1_B8  seq_R5_R6_t17  -1
    x_R6_T1_B8  seq_R6_R7_t17  1
    x_R6_T1_B8  cap_T1_B8  1
    x_R6_T1_A9  Obj       2171.253900128223
    x_R6_T1_A9  once_R6   1
    x_R6_T1_A9  slot_T1_A9  1
    x_R6_T1_A9  seq_R5_R6_t16  -1
    x_R6_T1_A9  seq_R5_R6_t17  -1
    x_R6_T1_A9  seq_R5_R6_t18  -1
    x_R6_T1_A9  seq_R6_R7_t17  1
    x_R6_T1_A9  seq_R6_R7_t18  1
    x_R6_T1_A9  cap_T1_A9  1
    x_R6_T1_B9  Obj       2571.3068945797913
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
    x_R6_T1_A10  Obj       2971.3598890313588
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
    x_R6_T1_B10  Obj       3371.4128834829271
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
    x_R6_T1_A11  Obj       3771.4658779344945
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
    x_R6_T1_B11  Obj       4171.518872386062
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
    x_R6_T1_A12  Obj       4571.5718668376312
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
    x_R6_T1_B12  Obj       4971.6248612891986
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
    x_R7_T1_A8  Obj       1292.1479112250872
    x_R7_T1_A8  once_R7   1
    x_R7_T1_A8  slot_T1_A8  1
    x_R7_T1_B8  Obj       1692.2009056766556
    x_R7_T1_B8  once_R7   1
    x_R7_T1_B8  slot_T1_B8  1
    x_R7_T1_B8  seq_R6_R7_t17  -1
    x_R7_T1_A9  Obj       2092.253900128223
    x_R7_T1_A9  once_R7   1
    x_R7_T1_A9  slot_T1_A9  1
    x_R7_T1_A9  seq_R6_R7_t17  -1
    x_R7_T1_A9  seq_R6_R7_t18  -1
    x_R7_T1_A9  cap_T1_A9  1
    x_R7_T1_B9  Obj       2492.3068945797913
    x_R7_T1_B9  once_R7   1
    x_R7_T1_B9  slot_T1_B9  1
    x_R7_T1_B9  seq_R6_R7_t17  -1
    x_R7_T1_B9  seq_R6_R7_t18  -1
    x_R7_T1_B9  seq_R6_R7_t19  -1
    x_R7_T1_B9  cap_T1_B9  1
    x_R7_T1_A10  Obj       2892.3598890313588
    x_R7_T1_A10  once_R7   1
    x_R7_T1_A10  slot_T1_A10  1
    x_R7_T1_A10  seq_R6_R7_t17  -1
    x_R7_T1_A10  seq_R6_R7_t18  -1
    x_R7_T1_A10  seq_R6_R7_t19  -1
    x_R7_T1_A10  seq_R6_R7_t20  -1
    x_R7_T1_A10  cap_T1_A9  1
    x_R7_T1_B10  Obj       3292.4128834829271
    x_R7_T1_B10  once_R7   1
    x_R7_T1_B10  slot_T1_B10  1
    x_R7_T1_B10  seq_R6_R7_t17  -1
    x_R7_T1_B10  seq_R6_R7_t18  -1
    x_R7_T1_B10  seq_R6_R7_t19  -1
    x_R7_T1_B10  seq_R6_R7_t20  -1
    x_R7_T1_B10  seq_R6_R7_t21  -1
    x_R7_T1_B10  cap_T1_B9  1
    x_R7_T1_A11  Obj       3692.4658779344945
    x_R7_T1_A11  once_R7   1
    x_R7_T1_A11  slot_T1_A11  1
    x_R7_T1_A11  seq_R6_R7_t17  -1
    x_R7_T1_A11  seq_R6_R7_t18  -1
    x_R7_T1_A11  seq_R6_R7_t19  -1
    x_R7_T1_A11  seq_R6_R7_t20  -1
    x_R7_T1_A11  seq_R6_R7_t21  -1
    x_R7_T1_A11  seq_R6_R7_t22  -1
    x_R7_T1_A11  cap_T1_A9  1
    x_R7_T1_B11  Obj       4092.518872386062
    x_R7_T1_B11  once_R7   1
    x_R7_T1_B11  slot_T1_B11  1
    x_R7_T1_B11  seq_R6_R7_t17  -1
    x_R7_T1_B11  seq_R6_R7_t18  -1
    x_R7_T1_B11  seq_R6_R7_t19  -1
    x_R7_T1_B11  seq_R6_R7_t20  -1
    x_R7_T1_B11  seq_R6_R7_t21  -1
    x_R7_T1_B11  seq_R6_R7_t22  -1
    x_R7_T1_B11  seq_R6_R7_t23  -1
    x_R7_T1_B11  cap_T1_B9  1
    x_R7_T1_A12  Obj       4492.5718668376312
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
 BV BOUND     x_R4_T1_B11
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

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
 L  slot_T1_B10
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
    x_R1_T2_B6  Obj       1027.0154250961677
    x_R1_T2_B6  once_R1   1
    x_R1_T2_B6  slot_T2_B6  1
    x_R1_T2_B6  seq_R1_R2_t27  1
    x_R1_T2_A7  Obj       1427.0684195477352
    x_R1_T2_A7  once_R1   1
    x_R1_T2_A7  slot_T2_A7  1
    x_R1_T2_A7  seq_R1_R2_t27  1
    x_R1_T2_A7  seq_R1_R2_t29  1
    x_R1_T2_B7  Obj       1827.1214139993035
    x_R1_T2_B7  once_R1   1
    x_R1_T2_B7  slot_T2_B7  1
    x_R1_T2_B7  seq_R1_R2_t27  1
    x_R1_T2_B7  seq_R1_R2_t29  1
    x_R1_T2_B7  seq_R1_R2_t31  1
    x_R2_T1_B4  Obj       807.3769500641115
    x_R2_T1_B4  once_R2   1
    x_R2_T1_A5  Obj       1207.4299445156794
    x_R2_T1_A5  once_R2   1
    x_R2_T1_B5  Obj       1607.4829389672473
    x_R2_T1_B5  once_R2   1
    x_R2_T1_A6  Obj       2007.5359334188156
    x_R2_T1_A6  once_R2   1
    x_R2_T1_A6  slot_T1_A6  1
    x_R2_T2_A6  Obj       2207.5624306445993
    x_R2_T2_A6  once_R2   1
    x_R2_T1_B6  Obj       2407.5889278703839
    x_R2_T1_B6  once_R2   1
    x_R2_T1_B6  slot_T1_B6  1
    x_R2_T1_A7  Obj       2807.6419223219514
    x_R2_T1_A7  once_R2   1
    x_R2_T1_A7  slot_T1_A7  1
    x_R2_T1_A7  seq_R1_R2_t27  -1
    x_R2_T2_A7  Obj       3007.6684195477351
    x_R2_T2_A7  once_R2   1
    x_R2_T2_A7  slot_T2_A7  1
    x_R2_T2_A7  seq_R1_R2_t27  -1
    x_R2_T2_A7  seq_R1_R2_t29  -1
    x_R2_T1_B7  Obj       3207.6949167735197
    x_R2_T1_B7  once_R2   1
    x_R2_T1_B7  slot_T1_B7  1
    x_R2_T1_B7  seq_R1_R2_t27  -1
    x_R2_T1_B7  seq_R1_R2_t29  -1
    x_R2_T1_B7  seq_R2_R3_t30  1
    x_R2_T1_A8  Obj       3607.7479112250871
    x_R2_T1_A8  once_R2   1
    x_R2_T1_A8  slot_T1_A8  1
    x_R2_T1_A8  seq_R1_R2_t27  -1
    x_R2_T1_A8  seq_R1_R2_t29  -1
    x_R2_T1_A8  seq_R1_R2_t31  -1
    x_R2_T1_A8  seq_R2_R3_t30  1
    x_R2_T1_A8  seq_R2_R3_t32  1
    x_R2_T2_A8  Obj       3807.7744084508709
    x_R2_T2_A8  once_R2   1
    x_R2_T2_A8  slot_T2_A8  1
    x_R2_T2_A8  seq_R1_R2_t27  -1
    x_R2_T2_A8  seq_R1_R2_t29  -1
    x_R2_T2_A8  seq_R1_R2_t31  -1
    x_R2_T2_A8  seq_R2_R3_t30  1
    x_R2_T2_A8  seq_R2_R3_t32  1
    x_R2_T2_A8  seq_R2_R3_t33  1
    x_R2_T1_B8  Obj       4007.8009056766555
    x_R2_T1_B8  once_R2   1
    x_R2_T1_B8  slot_T1_B8  1
    x_R2_T1_B8  seq_R1_R2_t27  -1
    x_R2_T1_B8  seq_R1_R2_t29  -1
    x_R2_T1_B8  seq_R1_R2_t31  -1
    x_R2_T1_B8  seq_R2_R3_t30  1
    x_R2_T1_B8  seq_R2_R3_t32  1
    x_R2_T1_B8  seq_R2_R3_t33  1
    x_R2_T1_B8  seq_R2_R3_t34  1
    x_R2_T1_A9  Obj       4407.8539001282224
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
    x_R3_T2_A7  Obj       602.96841954773481
    x_R3_T2_A7  once_R3   1
    x_R3_T2_A7  slot_T2_A7  1
    x_R3_T2_B7  Obj       1003.0214139993031
    x_R3_T2_B7  once_R3   1
    x_R3_T2_B7  slot_T2_B7  1
    x_R3_T2_B7  seq_R2_R3_t30  -1
    x_R3_T2_B7  seq_R3_R4_t31  1
    x_R3_T2_A8  Obj       1403.0744084508706
    x_R3_T2_A8  once_R3   1
    x_R3_T2_A8  slot_T2_A8  1
    x_R3_T2_A8  seq_R2_R3_t30  -1
    x_R3_T2_A8  seq_R2_R3_t32  -1
    x_R3_T2_A8  seq_R2_R3_t33  -1
    x_R3_T2_A8  seq_R3_R4_t31  1
    x_R3_T2_A8  seq_R3_R4_t33  1
    x_R3_T2_B8  Obj       1803.1274029024389
    x_R3_T2_B8  once_R3   1
    x_R3_T2_B8  slot_T2_B8  1
    x_R3_T2_B8  seq_R2_R3_t30  -1
    x_R3_T2_B8  seq_R2_R3_t32  -1
    x_R3_T2_B8  seq_R2_R3_t33  -1
    x_R3_T2_B8  seq_R2_R3_t34  -1
    x_R3_T2_B8  seq_R3_R4_t31  1
    x_R3_T2_B8  seq_R3_R4_t33  1
    x_R3_T2_B8  seq_R3_R4_t35  1
    x_R3_T2_A9  Obj       2203.1803973540063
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
    x_R4_T1_B7  Obj       1042.39491677352
    x_R4_T1_B7  once_R4   1
    x_R4_T1_B7  slot_T1_B7  1
    x_R4_T1_B7  seq_R4_R5_t30  1
    x_R4_T1_A8  Obj       1442.4479112250874
    x_R4_T1_A8  once_R4   1
    x_R4_T1_A8  slot_T1_A8  1
    x_R4_T1_A8  seq_R3_R4_t31  -1
    x_R4_T1_A8  seq_R4_R5_t30  1
    x_R4_T1_A8  seq_R4_R5_t32  1
    x_R4_T1_B8  Obj       1842.5009056766557
    x_R4_T1_B8  once_R4   1
    x_R4_T1_B8  slot_T1_B8  1
    x_R4_T1_B8  seq_R3_R4_t31  -1
    x_R4_T1_B8  seq_R3_R4_t33  -1
    x_R4_T1_B8  seq_R4_R5_t30  1
    x_R4_T1_B8  seq_R4_R5_t32  1
    x_R4_T1_B8  seq_R4_R5_t34  1
    x_R4_T1_A9  Obj       2242.5539001282232
    x_R4_T1_A9  once_R4   1
    x_R4_T1_A9  slot_T1_A9  1
    x_R4_T1_A9  seq_R3_R4_t31  -1
    x_R4_T1_A9  seq_R3_R4_t33  -1
    x_R4_T1_A9  seq_R3_R4_t35  -1
    x_R4_T1_A9  seq_R4_R5_t30  1
    x_R4_T1_A9  seq_R4_R5_t32  1
    x_R4_T1_A9  seq_R4_R5_t34  1
    x_R4_T1_A9  seq_R4_R5_t36  1
    x_R4_T1_B9  Obj       2642.6068945797915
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
    x_R4_T1_A10  Obj       3042.6598890313589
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
    x_R4_T1_B10  Obj       3442.7128834829273
    x_R4_T1_B10  once_R4   1
    x_R4_T1_B10  slot_T1_B10  1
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
    x_R4_T1_A11  Obj       3842.7658779344947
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
    x_R5_T1_A6  Obj       901.93593341881569
    x_R5_T1_A6  once_R5   1
    x_R5_T1_A6  slot_T1_A6  1
    x_R5_T1_B6  Obj       1301.988927870384
    x_R5_T1_B6  once_R5   1
    x_R5_T1_B6  slot_T1_B6  1
    x_R5_T1_A7  Obj       1702.0419223219515
    x_R5_T1_A7  once_R5   1
    x_R5_T1_A7  slot_T1_A7  1
    x_R5_T1_A7  seq_R5_R6_t28  1
    x_R5_T1_B7  Obj       2102.0949167735198
    x_R5_T1_B7  once_R5   1
    x_R5_T1_B7  slot_T1_B7  1
    x_R5_T1_B7  seq_R4_R5_t30  -1
    x_R5_T1_B7  seq_R5_R6_t28  1
    x_R5_T1_B7  seq_R5_R6_t30  1
    x_R5_T1_A8  Obj       2502.1479112250872
    x_R5_T1_A8  once_R5   1
    x_R5_T1_A8  slot_T1_A8  1
    x_R5_T1_A8  seq_R4_R5_t30  -1
    x_R5_T1_A8  seq_R4_R5_t32  -1
    x_R5_T1_A8  seq_R5_R6_t28  1
    x_R5_T1_A8  seq_R5_R6_t30  1
    x_R5_T1_A8  seq_R5_R6_t32  1
    x_R5_T1_B8  Obj       2902.2009056766556
    x_R5_T1_B8  once_R5   1
    x_R5_T1_B8  slot_T1_B8  1
    x_R5_T1_B8  seq_R4_R5_t30  -1
    x_R5_T1_B8  seq_R4_R5_t32  -1
    x_R5_T1_B8  seq_R4_R5_t34  -1
    x_R5_T1_B8  seq_R5_R6_t28  1
    x_R5_T1_B8  seq_R5_R6_t30  1
    x_R5_T1_B8  seq_R5_R6_t32  1
    x_R5_T1_B8  seq_R5_R6_t34  1
    x_R5_T1_A9  Obj       3302.253900128223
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
    x_R6_T2_B6  Obj       1539.6154250961677
    x_R6_T2_B6  once_R6   1
    x_R6_T2_B6  slot_T2_B6  1
    x_R6_T2_A7  Obj       1939.6684195477351
    x_R6_T2_A7  once_R6   1
    x_R6_T2_A7  slot_T2_A7  1
    x_R6_T2_A7  seq_R5_R6_t28  -1
    x_R6_T2_B7  Obj       2339.7214139993034
    x_R6_T2_B7  once_R6   1
    x_R6_T2_B7  slot_T2_B7  1
    x_R6_T2_B7  seq_R5_R6_t28  -1
    x_R6_T2_B7  seq_R5_R6_t30  -1
    x_R6_T2_A8  Obj       2739.7744084508709
    x_R6_T2_A8  once_R6   1
    x_R6_T2_A8  slot_T2_A8  1
    x_R6_T2_A8  seq_R5_R6_t28  -1
    x_R6_T2_A8  seq_R5_R6_t30  -1
    x_R6_T2_A8  seq_R5_R6_t32  -1
    x_R6_T2_A8  seq_R6_R7_t33  1
    x_R6_T2_B8  Obj       3139.8274029024392
    x_R6_T2_B8  once_R6   1
    x_R6_T2_B8  slot_T2_B8  1
    x_R6_T2_B8  seq_R5_R6_t28  -1
    x_R6_T2_B8  seq_R5_R6_t30  -1
    x_R6_T2_B8  seq_R5_R6_t32  -1
    x_R6_T2_B8  seq_R5_R6_t34  -1
    x_R6_T2_B8  seq_R6_R7_t33  1
    x_R6_T2_B8  seq_R6_R7_t35  1
    x_R6_T2_A9  Obj       3539.8803973540066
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
    x_R6_T2_B9  Obj       3939.933391805575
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
    x_R7_T1_A8  Obj       422.44791122508741
    x_R7_T1_A8  once_R7   1
    x_R7_T1_A8  slot_T1_A8  1
    x_R7_T1_B8  Obj       822.50090567665575
    x_R7_T1_B8  once_R7   1
    x_R7_T1_B8  slot_T1_B8  1
    x_R7_T1_B8  seq_R6_R7_t33  -1
    x_R7_T1_A9  Obj       1222.5539001282232
    x_R7_T1_A9  once_R7   1
    x_R7_T1_A9  slot_T1_A9  1
    x_R7_T1_A9  seq_R6_R7_t33  -1
    x_R7_T1_A9  seq_R6_R7_t35  -1
    x_R7_T1_B9  Obj       1622.6068945797915
    x_R7_T1_B9  once_R7   1
    x_R7_T1_B9  slot_T1_B9  1
    x_R7_T1_B9  seq_R6_R7_t33  -1
    x_R7_T1_B9  seq_R6_R7_t35  -1
    x_R7_T1_B9  seq_R6_R7_t37  -1
    x_R7_T1_A10  Obj       2022.6598890313589
    x_R7_T1_A10  once_R7   1
    x_R7_T1_A10  slot_T1_A10  1
    x_R7_T1_A10  seq_R6_R7_t33  -1
    x_R7_T1_A10  seq_R6_R7_t35  -1
    x_R7_T1_A10  seq_R6_R7_t37  -1
    x_R7_T1_A10  seq_R6_R7_t39  -1
    x_R7_T1_B10  Obj       2422.7128834829273
    x_R7_T1_B10  once_R7   1
    x_R7_T1_B10  slot_T1_B10  1
    x_R7_T1_B10  seq_R6_R7_t33  -1
    x_R7_T1_B10  seq_R6_R7_t35  -1
    x_R7_T1_B10  seq_R6_R7_t37  -1
    x_R7_T1_B10  seq_R6_R7_t39  -1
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
    RHS_V     slot_T1_B10  1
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
 BV BOUND     x_R7_T1_B10
ENDATA

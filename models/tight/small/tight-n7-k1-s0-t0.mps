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
 L  slot_T1_A2
 L  slot_T1_B2
 L  slot_T1_A3
 L  slot_T1_B3
 L  slot_T1_A4
 L  slot_T1_B4
 L  seq_R2_R1_t5
 L  seq_R2_R1_t6
 L  seq_R2_R1_t7
 L  seq_R2_R1_t8
 L  seq_R4_R2_t5
 L  seq_R4_R2_t6
 L  seq_R5_R4_t5
 L  seq_R5_R4_t6
 L  seq_R5_R4_t7
 L  seq_R6_R7_t9
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R1_T1_A2  Obj       1227.4119778062718
    x_R1_T1_A2  once_R1   1
    x_R1_T1_A2  slot_T1_A2  1
    x_R1_T1_B2  Obj       1627.4649722578397
    x_R1_T1_B2  once_R1   1
    x_R1_T1_B2  slot_T1_B2  1
    x_R1_T1_B2  seq_R2_R1_t5  -1
    x_R1_T1_A3  Obj       2027.5179667094078
    x_R1_T1_A3  once_R1   1
    x_R1_T1_A3  slot_T1_A3  1
    x_R1_T1_A3  seq_R2_R1_t5  -1
    x_R1_T1_A3  seq_R2_R1_t6  -1
    x_R1_T1_B3  Obj       2427.5709611609755
    x_R1_T1_B3  once_R1   1
    x_R1_T1_B3  slot_T1_B3  1
    x_R1_T1_B3  seq_R2_R1_t5  -1
    x_R1_T1_B3  seq_R2_R1_t6  -1
    x_R1_T1_B3  seq_R2_R1_t7  -1
    x_R1_T1_A4  Obj       2827.6239556125433
    x_R1_T1_A4  once_R1   1
    x_R1_T1_A4  slot_T1_A4  1
    x_R1_T1_A4  seq_R2_R1_t5  -1
    x_R1_T1_A4  seq_R2_R1_t6  -1
    x_R1_T1_A4  seq_R2_R1_t7  -1
    x_R1_T1_A4  seq_R2_R1_t8  -1
    x_R2_T1_A2  Obj       1227.4119778062718
    x_R2_T1_A2  once_R2   1
    x_R2_T1_A2  slot_T1_A2  1
    x_R2_T1_B2  Obj       1627.4649722578397
    x_R2_T1_B2  once_R2   1
    x_R2_T1_B2  slot_T1_B2  1
    x_R2_T1_B2  seq_R2_R1_t5  1
    x_R2_T1_B2  seq_R4_R2_t5  -1
    x_R2_T1_A3  Obj       2027.5179667094078
    x_R2_T1_A3  once_R2   1
    x_R2_T1_A3  slot_T1_A3  1
    x_R2_T1_A3  seq_R2_R1_t5  1
    x_R2_T1_A3  seq_R2_R1_t6  1
    x_R2_T1_A3  seq_R4_R2_t5  -1
    x_R2_T1_A3  seq_R4_R2_t6  -1
    x_R2_T1_B3  Obj       2427.5709611609755
    x_R2_T1_B3  once_R2   1
    x_R2_T1_B3  slot_T1_B3  1
    x_R2_T1_B3  seq_R2_R1_t5  1
    x_R2_T1_B3  seq_R2_R1_t6  1
    x_R2_T1_B3  seq_R2_R1_t7  1
    x_R2_T1_B3  seq_R4_R2_t5  -1
    x_R2_T1_B3  seq_R4_R2_t6  -1
    x_R2_T1_A4  Obj       2827.6239556125433
    x_R2_T1_A4  once_R2   1
    x_R2_T1_A4  slot_T1_A4  1
    x_R2_T1_A4  seq_R2_R1_t5  1
    x_R2_T1_A4  seq_R2_R1_t6  1
    x_R2_T1_A4  seq_R2_R1_t7  1
    x_R2_T1_A4  seq_R2_R1_t8  1
    x_R2_T1_A4  seq_R4_R2_t5  -1
    x_R2_T1_A4  seq_R4_R2_t6  -1
    x_R3_T1_A2  Obj       1535.2119778062718
    x_R3_T1_A2  once_R3   1
    x_R3_T1_A2  slot_T1_A2  1
    x_R4_T1_A2  Obj       1535.2119778062718
    x_R4_T1_A2  once_R4   1
    x_R4_T1_A2  slot_T1_A2  1
    x_R4_T1_B2  Obj       1935.2649722578396
    x_R4_T1_B2  once_R4   1
    x_R4_T1_B2  slot_T1_B2  1
    x_R4_T1_B2  seq_R4_R2_t5  1
    x_R4_T1_B2  seq_R5_R4_t5  -1
    x_R4_T1_A3  Obj       2335.3179667094078
    x_R4_T1_A3  once_R4   1
    x_R4_T1_A3  slot_T1_A3  1
    x_R4_T1_A3  seq_R4_R2_t5  1
    x_R4_T1_A3  seq_R4_R2_t6  1
    x_R4_T1_A3  seq_R5_R4_t5  -1
    x_R4_T1_A3  seq_R5_R4_t6  -1
    x_R5_T1_A2  Obj       1535.2119778062718
    x_R5_T1_A2  once_R5   1
    x_R5_T1_A2  slot_T1_A2  1
    x_R5_T1_B2  Obj       1935.2649722578396
    x_R5_T1_B2  once_R5   1
    x_R5_T1_B2  slot_T1_B2  1
    x_R5_T1_B2  seq_R5_R4_t5  1
    x_R5_T1_A3  Obj       2335.3179667094078
    x_R5_T1_A3  once_R5   1
    x_R5_T1_A3  slot_T1_A3  1
    x_R5_T1_A3  seq_R5_R4_t5  1
    x_R5_T1_A3  seq_R5_R4_t6  1
    x_R5_T1_B3  Obj       2735.3709611609756
    x_R5_T1_B3  once_R5   1
    x_R5_T1_B3  slot_T1_B3  1
    x_R5_T1_B3  seq_R5_R4_t5  1
    x_R5_T1_B3  seq_R5_R4_t6  1
    x_R5_T1_B3  seq_R5_R4_t7  1
    x_R6_T1_B4  Obj       1566.8769500641115
    x_R6_T1_B4  once_R6   1
    x_R6_T1_B4  slot_T1_B4  1
    x_R6_T1_B4  seq_R6_R7_t9  1
    x_R7_T1_A4  Obj       1166.8239556125436
    x_R7_T1_A4  once_R7   1
    x_R7_T1_A4  slot_T1_A4  1
    x_R7_T1_B4  Obj       1566.8769500641115
    x_R7_T1_B4  once_R7   1
    x_R7_T1_B4  slot_T1_B4  1
    x_R7_T1_B4  seq_R6_R7_t9  -1
    x_R7_T1_A5  Obj       1966.9299445156794
    x_R7_T1_A5  once_R7   1
    x_R7_T1_A5  seq_R6_R7_t9  -1
    MARK0001  'MARKER'                 'INTEND'
RHS
    RHS_V     once_R1   1
    RHS_V     once_R2   1
    RHS_V     once_R3   1
    RHS_V     once_R4   1
    RHS_V     once_R5   1
    RHS_V     once_R6   1
    RHS_V     once_R7   1
    RHS_V     slot_T1_A2  1
    RHS_V     slot_T1_B2  1
    RHS_V     slot_T1_A3  1
    RHS_V     slot_T1_B3  1
    RHS_V     slot_T1_A4  1
    RHS_V     slot_T1_B4  1
BOUNDS
 BV BOUND     x_R1_T1_A2
 BV BOUND     x_R1_T1_B2
 BV BOUND     x_R1_T1_A3
 BV BOUND     x_R1_T1_B3
 BV BOUND     x_R1_T1_A4
 BV BOUND     x_R2_T1_A2
 BV BOUND     x_R2_T1_B2
 BV BOUND     x_R2_T1_A3
 BV BOUND     x_R2_T1_B3
 BV BOUND     x_R2_T1_A4
 BV BOUND     x_R3_T1_A2
 BV BOUND     x_R4_T1_A2
 BV BOUND     x_R4_T1_B2
 BV BOUND     x_R4_T1_A3
 BV BOUND     x_R5_T1_A2
 BV BOUND     x_R5_T1_B2
 BV BOUND     x_R5_T1_A3
 BV BOUND     x_R5_T1_B3
 BV BOUND     x_R6_T1_B4
 BV BOUND     x_R7_T1_A4
 BV BOUND     x_R7_T1_B4
 BV BOUND     x_R7_T1_A5
ENDATA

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
 L  slot_T1_B1
 L  slot_T1_B2
 L  slot_T1_A3
 L  slot_T1_B3
 L  slot_T1_A4
 L  slot_T1_B4
 L  seq_R1_R3_t6
 L  seq_R1_R3_t7
 L  seq_R1_R3_t8
 L  seq_R1_R3_t9
 L  seq_R3_R2_t6
 L  seq_R3_R2_t7
 L  seq_R3_R2_t8
 L  seq_R3_R2_t9
 L  seq_R5_R6_t5
 L  seq_R6_R7_t4
 L  seq_R6_R7_t5
 L  seq_R6_R7_t6
 L  seq_R6_R7_t7
 L  seq_R7_R1_t6
 L  seq_R7_R1_t7
 L  cap_T1_B3
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R1_T1_B2  Obj       1688.0649722578396
    x_R1_T1_B2  once_R1   1
    x_R1_T1_B2  slot_T1_B2  1
    x_R1_T1_A3  Obj       2088.1179667094079
    x_R1_T1_A3  once_R1   1
    x_R1_T1_A3  slot_T1_A3  1
    x_R1_T1_A3  seq_R1_R3_t6  1
    x_R1_T1_A3  seq_R7_R1_t6  -1
    x_R1_T1_B3  Obj       2488.1709611609758
    x_R1_T1_B3  once_R1   1
    x_R1_T1_B3  slot_T1_B3  1
    x_R1_T1_B3  seq_R1_R3_t6  1
    x_R1_T1_B3  seq_R1_R3_t7  1
    x_R1_T1_B3  seq_R7_R1_t6  -1
    x_R1_T1_B3  seq_R7_R1_t7  -1
    x_R1_T1_B3  cap_T1_B3  1
    x_R1_T1_A4  Obj       2888.2239556125437
    x_R1_T1_A4  once_R1   1
    x_R1_T1_A4  slot_T1_A4  1
    x_R1_T1_A4  seq_R1_R3_t6  1
    x_R1_T1_A4  seq_R1_R3_t7  1
    x_R1_T1_A4  seq_R1_R3_t8  1
    x_R1_T1_A4  seq_R7_R1_t6  -1
    x_R1_T1_A4  seq_R7_R1_t7  -1
    x_R1_T1_B4  Obj       3288.2769500641116
    x_R1_T1_B4  once_R1   1
    x_R1_T1_B4  slot_T1_B4  1
    x_R1_T1_B4  seq_R1_R3_t6  1
    x_R1_T1_B4  seq_R1_R3_t7  1
    x_R1_T1_B4  seq_R1_R3_t8  1
    x_R1_T1_B4  seq_R1_R3_t9  1
    x_R1_T1_B4  seq_R7_R1_t6  -1
    x_R1_T1_B4  seq_R7_R1_t7  -1
    x_R1_T1_B4  cap_T1_B3  1
    x_R2_T1_B2  Obj       1688.0649722578396
    x_R2_T1_B2  once_R2   1
    x_R2_T1_B2  slot_T1_B2  1
    x_R2_T1_A3  Obj       2088.1179667094079
    x_R2_T1_A3  once_R2   1
    x_R2_T1_A3  slot_T1_A3  1
    x_R2_T1_A3  seq_R3_R2_t6  -1
    x_R2_T1_B3  Obj       2488.1709611609758
    x_R2_T1_B3  once_R2   1
    x_R2_T1_B3  slot_T1_B3  1
    x_R2_T1_B3  seq_R3_R2_t6  -1
    x_R2_T1_B3  seq_R3_R2_t7  -1
    x_R2_T1_B3  cap_T1_B3  1
    x_R2_T1_A4  Obj       2888.2239556125437
    x_R2_T1_A4  once_R2   1
    x_R2_T1_A4  slot_T1_A4  1
    x_R2_T1_A4  seq_R3_R2_t6  -1
    x_R2_T1_A4  seq_R3_R2_t7  -1
    x_R2_T1_A4  seq_R3_R2_t8  -1
    x_R2_T1_B4  Obj       3288.2769500641116
    x_R2_T1_B4  once_R2   1
    x_R2_T1_B4  slot_T1_B4  1
    x_R2_T1_B4  seq_R3_R2_t6  -1
    x_R2_T1_B4  seq_R3_R2_t7  -1
    x_R2_T1_B4  seq_R3_R2_t8  -1
    x_R2_T1_B4  seq_R3_R2_t9  -1
    x_R2_T1_B4  cap_T1_B3  1
    x_R2_T1_A5  Obj       3688.3299445156795
    x_R2_T1_A5  once_R2   1
    x_R2_T1_A5  seq_R3_R2_t6  -1
    x_R2_T1_A5  seq_R3_R2_t7  -1
    x_R2_T1_A5  seq_R3_R2_t8  -1
    x_R2_T1_A5  seq_R3_R2_t9  -1
    x_R2_T1_B5  Obj       4088.3829389672474
    x_R2_T1_B5  once_R2   1
    x_R2_T1_B5  seq_R3_R2_t6  -1
    x_R2_T1_B5  seq_R3_R2_t7  -1
    x_R2_T1_B5  seq_R3_R2_t8  -1
    x_R2_T1_B5  seq_R3_R2_t9  -1
    x_R2_T1_B5  cap_T1_B3  1
    x_R3_T1_B2  Obj       1688.0649722578396
    x_R3_T1_B2  once_R3   1
    x_R3_T1_B2  slot_T1_B2  1
    x_R3_T1_A3  Obj       2088.1179667094079
    x_R3_T1_A3  once_R3   1
    x_R3_T1_A3  slot_T1_A3  1
    x_R3_T1_A3  seq_R1_R3_t6  -1
    x_R3_T1_A3  seq_R3_R2_t6  1
    x_R3_T1_B3  Obj       2488.1709611609758
    x_R3_T1_B3  once_R3   1
    x_R3_T1_B3  slot_T1_B3  1
    x_R3_T1_B3  seq_R1_R3_t6  -1
    x_R3_T1_B3  seq_R1_R3_t7  -1
    x_R3_T1_B3  seq_R3_R2_t6  1
    x_R3_T1_B3  seq_R3_R2_t7  1
    x_R3_T1_B3  cap_T1_B3  1
    x_R3_T1_A4  Obj       2888.2239556125437
    x_R3_T1_A4  once_R3   1
    x_R3_T1_A4  slot_T1_A4  1
    x_R3_T1_A4  seq_R1_R3_t6  -1
    x_R3_T1_A4  seq_R1_R3_t7  -1
    x_R3_T1_A4  seq_R1_R3_t8  -1
    x_R3_T1_A4  seq_R3_R2_t6  1
    x_R3_T1_A4  seq_R3_R2_t7  1
    x_R3_T1_A4  seq_R3_R2_t8  1
    x_R3_T1_B4  Obj       3288.2769500641116
    x_R3_T1_B4  once_R3   1
    x_R3_T1_B4  slot_T1_B4  1
    x_R3_T1_B4  seq_R1_R3_t6  -1
    x_R3_T1_B4  seq_R1_R3_t7  -1
    x_R3_T1_B4  seq_R1_R3_t8  -1
    x_R3_T1_B4  seq_R1_R3_t9  -1
    x_R3_T1_B4  seq_R3_R2_t6  1
    x_R3_T1_B4  seq_R3_R2_t7  1
    x_R3_T1_B4  seq_R3_R2_t8  1
    x_R3_T1_B4  seq_R3_R2_t9  1
    x_R3_T1_B4  cap_T1_B3  1
    x_R4_T1_B1  Obj       875.55898335470386
    x_R4_T1_B1  once_R4   1
    x_R4_T1_B1  slot_T1_B1  1
    x_R4_T1_B2  Obj       1675.6649722578395
    x_R4_T1_B2  once_R4   1
    x_R4_T1_B2  slot_T1_B2  1
    x_R5_T1_B2  Obj       1675.6649722578395
    x_R5_T1_B2  once_R5   1
    x_R5_T1_B2  slot_T1_B2  1
    x_R5_T1_B2  seq_R5_R6_t5  1
    x_R6_T1_B1  Obj       875.55898335470386
    x_R6_T1_B1  once_R6   1
    x_R6_T1_B1  slot_T1_B1  1
    x_R6_T1_A2  Obj       1275.6119778062716
    x_R6_T1_A2  once_R6   1
    x_R6_T1_A2  seq_R6_R7_t4  1
    x_R6_T1_B2  Obj       1675.6649722578395
    x_R6_T1_B2  once_R6   1
    x_R6_T1_B2  slot_T1_B2  1
    x_R6_T1_B2  seq_R5_R6_t5  -1
    x_R6_T1_B2  seq_R6_R7_t4  1
    x_R6_T1_B2  seq_R6_R7_t5  1
    x_R6_T1_A3  Obj       2075.7179667094078
    x_R6_T1_A3  once_R6   1
    x_R6_T1_A3  slot_T1_A3  1
    x_R6_T1_A3  seq_R5_R6_t5  -1
    x_R6_T1_A3  seq_R6_R7_t4  1
    x_R6_T1_A3  seq_R6_R7_t5  1
    x_R6_T1_A3  seq_R6_R7_t6  1
    x_R6_T1_B3  Obj       2475.7709611609757
    x_R6_T1_B3  once_R6   1
    x_R6_T1_B3  slot_T1_B3  1
    x_R6_T1_B3  seq_R5_R6_t5  -1
    x_R6_T1_B3  seq_R6_R7_t4  1
    x_R6_T1_B3  seq_R6_R7_t5  1
    x_R6_T1_B3  seq_R6_R7_t6  1
    x_R6_T1_B3  seq_R6_R7_t7  1
    x_R6_T1_B3  cap_T1_B3  1
    x_R7_T1_B1  Obj       875.55898335470386
    x_R7_T1_B1  once_R7   1
    x_R7_T1_B1  slot_T1_B1  1
    x_R7_T1_B2  Obj       1675.6649722578395
    x_R7_T1_B2  once_R7   1
    x_R7_T1_B2  slot_T1_B2  1
    x_R7_T1_B2  seq_R6_R7_t4  -1
    x_R7_T1_B2  seq_R6_R7_t5  -1
    x_R7_T1_A3  Obj       2075.7179667094078
    x_R7_T1_A3  once_R7   1
    x_R7_T1_A3  slot_T1_A3  1
    x_R7_T1_A3  seq_R6_R7_t4  -1
    x_R7_T1_A3  seq_R6_R7_t5  -1
    x_R7_T1_A3  seq_R6_R7_t6  -1
    x_R7_T1_A3  seq_R7_R1_t6  1
    x_R7_T1_B3  Obj       2475.7709611609757
    x_R7_T1_B3  once_R7   1
    x_R7_T1_B3  slot_T1_B3  1
    x_R7_T1_B3  seq_R6_R7_t4  -1
    x_R7_T1_B3  seq_R6_R7_t5  -1
    x_R7_T1_B3  seq_R6_R7_t6  -1
    x_R7_T1_B3  seq_R6_R7_t7  -1
    x_R7_T1_B3  seq_R7_R1_t6  1
    x_R7_T1_B3  seq_R7_R1_t7  1
    x_R7_T1_B3  cap_T1_B3  1
    MARK0001  'MARKER'                 'INTEND'
RHS
    RHS_V     once_R1   1
    RHS_V     once_R2   1
    RHS_V     once_R3   1
    RHS_V     once_R4   1
    RHS_V     once_R5   1
    RHS_V     once_R6   1
    RHS_V     once_R7   1
    RHS_V     slot_T1_B1  1
    RHS_V     slot_T1_B2  1
    RHS_V     slot_T1_A3  1
    RHS_V     slot_T1_B3  1
    RHS_V     slot_T1_A4  1
    RHS_V     slot_T1_B4  1
    RHS_V     cap_T1_B3  2
BOUNDS
 BV BOUND     x_R1_T1_B2
 BV BOUND     x_R1_T1_A3
 BV BOUND     x_R1_T1_B3
 BV BOUND     x_R1_T1_A4
 BV BOUND     x_R1_T1_B4
 BV BOUND     x_R2_T1_B2
 BV BOUND     x_R2_T1_A3
 BV BOUND     x_R2_T1_B3
 BV BOUND     x_R2_T1_A4
 BV BOUND     x_R2_T1_B4
 BV BOUND     x_R2_T1_A5
 BV BOUND     x_R2_T1_B5
 BV BOUND     x_R3_T1_B2
 BV BOUND     x_R3_T1_A3
 BV BOUND     x_R3_T1_B3
 BV BOUND     x_R3_T1_A4
 BV BOUND     x_R3_T1_B4
 BV BOUND     x_R4_T1_B1
 BV BOUND     x_R4_T1_B2
 BV BOUND     x_R5_T1_B2
 BV BOUND     x_R6_T1_B1
 BV BOUND     x_R6_T1_A2
 BV BOUND     x_R6_T1_B2
 BV BOUND     x_R6_T1_A3
 BV BOUND     x_R6_T1_B3
 BV BOUND     x_R7_T1_B1
 BV BOUND     x_R7_T1_B2
 BV BOUND     x_R7_T1_A3
 BV BOUND     x_R7_T1_B3
ENDATA

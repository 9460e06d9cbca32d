NAME        
ROWS
 N  Obj     
 E  once_R1 
 E  once_R2 
 E  once_R3 
 E  once_R4 
 E  once_R5 
 E  once_R6 
 L  slot_T1_A1
 L  slot_T1_B1
 L  slot_T1_A2
 L  slot_T1_B2
 L  slot_T1_A3
 L  slot_T1_B3
 L  seq_R1_R3_t4
 L  seq_R2_R6_t4
 L  seq_R2_R6_t5
 L  seq_R2_R6_t6
 L  seq_R3_R2_t4
 L  seq_R5_R4_t4
 L  seq_R5_R4_t5
 L  seq_R5_R4_t6
 L  seq_R5_R4_t7
 L  seq_R6_R5_t4
 L  seq_R6_R5_t5
 L  seq_R6_R5_t6
 L  seq_R6_R5_t7
 L  cap_T1_B2
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R1_T1_A1  Obj       720.10598890313588
    x_R1_T1_A1  once_R1   1
    x_R1_T1_A1  slot_T1_A1  1
    x_R1_T1_A2  Obj       1520.2119778062718
    x_R1_T1_A2  once_R1   1
    x_R1_T1_A2  slot_T1_A2  1
    x_R1_T1_A2  seq_R1_R3_t4  1
    x_R2_T1_A1  Obj       720.10598890313588
    x_R2_T1_A1  once_R2   1
    x_R2_T1_A1  slot_T1_A1  1
    x_R2_T1_A2  Obj       1520.2119778062718
    x_R2_T1_A2  once_R2   1
    x_R2_T1_A2  slot_T1_A2  1
    x_R2_T1_A2  seq_R2_R6_t4  1
    x_R2_T1_A2  seq_R3_R2_t4  -1
    x_R2_T1_B2  Obj       1920.2649722578396
    x_R2_T1_B2  once_R2   1
    x_R2_T1_B2  slot_T1_B2  1
    x_R2_T1_B2  seq_R2_R6_t4  1
    x_R2_T1_B2  seq_R2_R6_t5  1
    x_R2_T1_B2  seq_R3_R2_t4  -1
    x_R2_T1_A3  Obj       2320.3179667094078
    x_R2_T1_A3  once_R2   1
    x_R2_T1_A3  slot_T1_A3  1
    x_R2_T1_A3  seq_R2_R6_t4  1
    x_R2_T1_A3  seq_R2_R6_t5  1
    x_R2_T1_A3  seq_R2_R6_t6  1
    x_R2_T1_A3  seq_R3_R2_t4  -1
    x_R3_T1_A1  Obj       720.10598890313588
    x_R3_T1_A1  once_R3   1
    x_R3_T1_A1  slot_T1_A1  1
    x_R3_T1_A2  Obj       1520.2119778062718
    x_R3_T1_A2  once_R3   1
    x_R3_T1_A2  slot_T1_A2  1
    x_R3_T1_A2  seq_R1_R3_t4  -1
    x_R3_T1_A2  seq_R3_R2_t4  1
    x_R4_T1_B1  Obj       926.85898335470392
    x_R4_T1_B1  once_R4   1
    x_R4_T1_B1  slot_T1_B1  1
    x_R4_T1_A2  Obj       1326.9119778062718
    x_R4_T1_A2  once_R4   1
    x_R4_T1_A2  slot_T1_A2  1
    x_R4_T1_A2  seq_R5_R4_t4  -1
    x_R4_T1_B2  Obj       1726.9649722578397
    x_R4_T1_B2  once_R4   1
    x_R4_T1_B2  slot_T1_B2  1
    x_R4_T1_B2  seq_R5_R4_t4  -1
    x_R4_T1_B2  seq_R5_R4_t5  -1
    x_R4_T1_B2  cap_T1_B2  1
    x_R4_T1_A3  Obj       2127.0179667094076
    x_R4_T1_A3  once_R4   1
    x_R4_T1_A3  slot_T1_A3  1
    x_R4_T1_A3  seq_R5_R4_t4  -1
    x_R4_T1_A3  seq_R5_R4_t5  -1
    x_R4_T1_A3  seq_R5_R4_t6  -1
    x_R4_T1_B3  Obj       2527.0709611609755
    x_R4_T1_B3  once_R4   1
    x_R4_T1_B3  slot_T1_B3  1
    x_R4_T1_B3  seq_R5_R4_t4  -1
    x_R4_T1_B3  seq_R5_R4_t5  -1
    x_R4_T1_B3  seq_R5_R4_t6  -1
    x_R4_T1_B3  seq_R5_R4_t7  -1
    x_R4_T1_B3  cap_T1_B2  1
    x_R4_T1_A4  Obj       2927.1239556125433
    x_R4_T1_A4  once_R4   1
    x_R4_T1_A4  seq_R5_R4_t4  -1
    x_R4_T1_A4  seq_R5_R4_t5  -1
    x_R4_T1_A4  seq_R5_R4_t6  -1
    x_R4_T1_A4  seq_R5_R4_t7  -1
    x_R4_T1_B4  Obj       3327.1769500641112
    x_R4_T1_B4  once_R4   1
    x_R4_T1_B4  seq_R5_R4_t4  -1
    x_R4_T1_B4  seq_R5_R4_t5  -1
    x_R4_T1_B4  seq_R5_R4_t6  -1
    x_R4_T1_B4  seq_R5_R4_t7  -1
    x_R4_T1_B4  cap_T1_B2  1
    x_R5_T1_B1  Obj       926.85898335470392
    x_R5_T1_B1  once_R5   1
    x_R5_T1_B1  slot_T1_B1  1
    x_R5_T1_A2  Obj       1326.9119778062718
    x_R5_T1_A2  once_R5   1
    x_R5_T1_A2  slot_T1_A2  1
    x_R5_T1_A2  seq_R5_R4_t4  1
    x_R5_T1_A2  seq_R6_R5_t4  -1
    x_R5_T1_B2  Obj       1726.9649722578397
    x_R5_T1_B2  once_R5   1
    x_R5_T1_B2  slot_T1_B2  1
    x_R5_T1_B2  seq_R5_R4_t4  1
    x_R5_T1_B2  seq_R5_R4_t5  1
    x_R5_T1_B2  seq_R6_R5_t4  -1
    x_R5_T1_B2  seq_R6_R5_t5  -1
    x_R5_T1_B2  cap_T1_B2  1
    x_R5_T1_A3  Obj       2127.0179667094076
    x_R5_T1_A3  once_R5   1
    x_R5_T1_A3  slot_T1_A3  1
    x_R5_T1_A3  seq_R5_R4_t4  1
    x_R5_T1_A3  seq_R5_R4_t5  1
    x_R5_T1_A3  seq_R5_R4_t6  1
    x_R5_T1_A3  seq_R6_R5_t4  -1
    x_R5_T1_A3  seq_R6_R5_t5  -1
    x_R5_T1_A3  seq_R6_R5_t6  -1
    x_R5_T1_B3  Obj       2527.0709611609755
    x_R5_T1_B3  once_R5   1
    x_R5_T1_B3  slot_T1_B3  1
    x_R5_T1_B3  seq_R5_R4_t4  1
    x_R5_T1_B3  seq_R5_R4_t5  1
    x_R5_T1_B3  seq_R5_R4_t6  1
    x_R5_T1_B3  seq_R5_R4_t7  1
    x_R5_T1_B3  seq_R6_R5_t4  -1
    x_R5_T1_B3  seq_R6_R5_t5  -1
    x_R5_T1_B3  seq_R6_R5_t6  -1
    x_R5_T1_B3  seq_R6_R5_t7  -1
    x_R5_T1_B3  cap_T1_B2  1
    x_R6_T1_B1  Obj       926.85898335470392
    x_R6_T1_B1  once_R6   1
    x_R6_T1_B1  slot_T1_B1  1
    x_R6_T1_A2  Obj       1326.9119778062718
    x_R6_T1_A2  once_R6   1
    x_R6_T1_A2  slot_T1_A2  1
    x_R6_T1_A2  seq_R2_R6_t4  -1
    x_R6_T1_A2  seq_R6_R5_t4  1
    x_R6_T1_B2  Obj       1726.9649722578397
    x_R6_T1_B2  once_R6   1
    x_R6_T1_B2  slot_T1_B2  1
    x_R6_T1_B2  seq_R2_R6_t4  -1
    x_R6_T1_B2  seq_R2_R6_t5  -1
    x_R6_T1_B2  seq_R6_R5_t4  1
    x_R6_T1_B2  seq_R6_R5_t5  1
    x_R6_T1_B2  cap_T1_B2  1
    x_R6_T1_A3  Obj       2127.0179667094076
    x_R6_T1_A3  once_R6   1
    x_R6_T1_A3  slot_T1_A3  1
    x_R6_T1_A3  seq_R2_R6_t4  -1
    x_R6_T1_A3  seq_R2_R6_t5  -1
    x_R6_T1_A3  seq_R2_R6_t6  -1
    x_R6_T1_A3  seq_R6_R5_t4  1
    x_R6_T1_A3  seq_R6_R5_t5  1
    x_R6_T1_A3  seq_R6_R5_t6  1
    x_R6_T1_B3  Obj       2527.0709611609755
    x_R6_T1_B3  once_R6   1
    x_R6_T1_B3  slot_T1_B3  1
    x_R6_T1_B3  seq_R2_R6_t4  -1
    x_R6_T1_B3  seq_R2_R6_t5  -1
    x_R6_T1_B3  seq_R2_R6_t6  -1
    x_R6_T1_B3  seq_R6_R5_t4  1
    x_R6_T1_B3  seq_R6_R5_t5  1
    x_R6_T1_B3  seq_R6_R5_t6  1
    x_R6_T1_B3  seq_R6_R5_t7  1
    x_R6_T1_B3  cap_T1_B2  1
    MARK0001  'MARKER'                 'INTEND'
RHS
    RHS_V     once_R1   1
    RHS_V     once_R2   1
    RHS_V     once_R3   1
    RHS_V     once_R4   1
    RHS_V     once_R5   1
    RHS_V     once_R6   1
    RHS_V     slot_T1_A1  1
    RHS_V     slot_T1_B1  1
    RHS_V     slot_T1_A2  1
    RHS_V     slot_T1_B2  1
    RHS_V     slot_T1_A3  1
    RHS_V     slot_T1_B3  1
    RHS_V     cap_T1_B2  2
BOUNDS
 BV BOUND     x_R1_T1_A1
 BV BOUND     x_R1_T1_A2
 BV BOUND     x_R2_T1_A1
 BV BOUND     x_R2_T1_A2
 BV BOUND     x_R2_T1_B2
 BV BOUND     x_R2_T1_A3
 BV BOUND     x_R3_T1_A1
 BV BOUND     x_R3_T1_A2
 BV BOUND     x_R4_T1_B1
 BV BOUND     x_R4_T1_A2
 BV BOUND     x_R4_T1_B2
 BV BOUND     x_R4_T1_A3
 BV BOUND     x_R4_T1_B3
 BV BOUND     x_R4_T1_A4
 BV BOUND     x_R4_T1_B4
 BV BOUND     x_R5_T1_B1
 BV BOUND     x_R5_T1_A2
 BV BOUND     x_R5_T1_B2
 BV BOUND     x_R5_T1_A3
 BV BOUND     x_R5_T1_B3
 BV BOUND     x_R6_T1_B1
 BV BOUND     x_R6_T1_A2
 BV BOUND     x_R6_T1_B2
 BV BOUND     x_R6_T1_A3
 BV BOUND     x_R6_T1_B3
ENDATA

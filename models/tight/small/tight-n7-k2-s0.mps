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
 L  slot_T1_A1
 L  slot_T1_B1
 L  slot_T2_B1
 L  slot_T1_A2
 L  slot_T2_A2
 L  slot_T1_B2
 L  slot_T2_B2
 L  slot_T1_A3
 L  slot_T2_A3
 L  slot_T2_B3
 L  seq_R1_R2_t4
 L  seq_R1_R2_t5
 L  seq_R1_R2_t6
 L  seq_R1_R2_t7
 L  seq_R2_R4_t4
 L  seq_R2_R4_t5
 L  seq_R2_R4_t6
 L  seq_R4_R3_t4
 L  seq_R4_R3_t5
 L  seq_R4_R3_t6
 L  seq_R4_R3_t7
 L  seq_R5_R7_t3
 L  seq_R5_R7_t4
 L  seq_R6_R1_t4
 L  seq_R6_R1_t5
 L  seq_R7_R6_t3
 L  seq_R7_R6_t4
 L  seq_R7_R6_t5
 L  seq_R7_R6_t6
 L  cap_T2_B1
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R1_T1_B1  Obj       842.85898335470392
    x_R1_T1_B1  once_R1   1
    x_R1_T1_B1  slot_T1_B1  1
    x_R1_T2_B1  Obj       842.85898335470392
    x_R1_T2_B1  once_R1   1
    x_R1_T2_B1  slot_T2_B1  1
    x_R1_T2_B1  cap_T2_B1  1
    x_R1_T1_A2  Obj       1242.9119778062718
    x_R1_T1_A2  once_R1   1
    x_R1_T1_A2  slot_T1_A2  1
    x_R1_T1_A2  seq_R1_R2_t4  1
    x_R1_T1_A2  seq_R6_R1_t4  -1
    x_R1_T2_A2  Obj       1242.9119778062718
    x_R1_T2_A2  once_R1   1
    x_R1_T2_A2  slot_T2_A2  1
    x_R1_T2_A2  seq_R1_R2_t4  1
    x_R1_T2_A2  seq_R6_R1_t4  -1
    x_R1_T1_B2  Obj       1642.9649722578397
    x_R1_T1_B2  once_R1   1
    x_R1_T1_B2  slot_T1_B2  1
    x_R1_T1_B2  seq_R1_R2_t4  1
    x_R1_T1_B2  seq_R1_R2_t5  1
    x_R1_T1_B2  seq_R6_R1_t4  -1
    x_R1_T1_B2  seq_R6_R1_t5  -1
    x_R1_T2_B2  Obj       1642.9649722578397
    x_R1_T2_B2  once_R1   1
    x_R1_T2_B2  slot_T2_B2  1
    x_R1_T2_B2  seq_R1_R2_t4  1
    x_R1_T2_B2  seq_R1_R2_t5  1
    x_R1_T2_B2  seq_R6_R1_t4  -1
    x_R1_T2_B2  seq_R6_R1_t5  -1
    x_R1_T2_B2  cap_T2_B1  1
    x_R1_T1_A3  Obj       2043.0179667094078
    x_R1_T1_A3  once_R1   1
    x_R1_T1_A3  slot_T1_A3  1
    x_R1_T1_A3  seq_R1_R2_t4  1
    x_R1_T1_A3  seq_R1_R2_t5  1
    x_R1_T1_A3  seq_R1_R2_t6  1
    x_R1_T1_A3  seq_R6_R1_t4  -1
    x_R1_T1_A3  seq_R6_R1_t5  -1
    x_R1_T2_A3  Obj       2043.0179667094078
    x_R1_T2_A3  once_R1   1
    x_R1_T2_A3  slot_T2_A3  1
    x_R1_T2_A3  seq_R1_R2_t4  1
    x_R1_T2_A3  seq_R1_R2_t5  1
    x_R1_T2_A3  seq_R1_R2_t6  1
    x_R1_T2_A3  seq_R6_R1_t4  -1
    x_R1_T2_A3  seq_R6_R1_t5  -1
    x_R1_T1_B3  Obj       2443.0709611609755
    x_R1_T1_B3  once_R1   1
    x_R1_T1_B3  seq_R1_R2_t4  1
    x_R1_T1_B3  seq_R1_R2_t5  1
    x_R1_T1_B3  seq_R1_R2_t6  1
    x_R1_T1_B3  seq_R1_R2_t7  1
    x_R1_T1_B3  seq_R6_R1_t4  -1
    x_R1_T1_B3  seq_R6_R1_t5  -1
    x_R1_T2_B3  Obj       2443.0709611609755
    x_R1_T2_B3  once_R1   1
    x_R1_T2_B3  slot_T2_B3  1
    x_R1_T2_B3  seq_R1_R2_t4  1
    x_R1_T2_B3  seq_R1_R2_t5  1
    x_R1_T2_B3  seq_R1_R2_t6  1
    x_R1_T2_B3  seq_R1_R2_t7  1
    x_R1_T2_B3  seq_R6_R1_t4  -1
    x_R1_T2_B3  seq_R6_R1_t5  -1
    x_R1_T2_B3  cap_T2_B1  1
    x_R2_T1_B1  Obj       842.85898335470392
    x_R2_T1_B1  once_R2   1
    x_R2_T1_B1  slot_T1_B1  1
    x_R2_T2_B1  Obj       842.85898335470392
    x_R2_T2_B1  once_R2   1
    x_R2_T2_B1  slot_T2_B1  1
    x_R2_T2_B1  cap_T2_B1  1
    x_R2_T1_A2  Obj       1242.9119778062718
    x_R2_T1_A2  once_R2   1
    x_R2_T1_A2  slot_T1_A2  1
    x_R2_T1_A2  seq_R1_R2_t4  -1
    x_R2_T1_A2  seq_R2_R4_t4  1
    x_R2_T2_A2  Obj       1242.9119778062718
    x_R2_T2_A2  once_R2   1
    x_R2_T2_A2  slot_T2_A2  1
    x_R2_T2_A2  seq_R1_R2_t4  -1
    x_R2_T2_A2  seq_R2_R4_t4  1
    x_R2_T1_B2  Obj       1642.9649722578397
    x_R2_T1_B2  once_R2   1
    x_R2_T1_B2  slot_T1_B2  1
    x_R2_T1_B2  seq_R1_R2_t4  -1
    x_R2_T1_B2  seq_R1_R2_t5  -1
    x_R2_T1_B2  seq_R2_R4_t4  1
    x_R2_T1_B2  seq_R2_R4_t5  1
    x_R2_T2_B2  Obj       1642.9649722578397
    x_R2_T2_B2  once_R2   1
    x_R2_T2_B2  slot_T2_B2  1
    x_R2_T2_B2  seq_R1_R2_t4  -1
    x_R2_T2_B2  seq_R1_R2_t5  -1
    x_R2_T2_B2  seq_R2_R4_t4  1
    x_R2_T2_B2  seq_R2_R4_t5  1
    x_R2_T2_B2  cap_T2_B1  1
    x_R2_T1_A3  Obj       2043.0179667094078
    x_R2_T1_A3  once_R2   1
    x_R2_T1_A3  slot_T1_A3  1
    x_R2_T1_A3  seq_R1_R2_t4  -1
    x_R2_T1_A3  seq_R1_R2_t5  -1
    x_R2_T1_A3  seq_R1_R2_t6  -1
    x_R2_T1_A3  seq_R2_R4_t4  1
    x_R2_T1_A3  seq_R2_R4_t5  1
    x_R2_T1_A3  seq_R2_R4_t6  1
    x_R2_T2_A3  Obj       2043.0179667094078
    x_R2_T2_A3  once_R2   1
    x_R2_T2_A3  slot_T2_A3  1
    x_R2_T2_A3  seq_R1_R2_t4  -1
    x_R2_T2_A3  seq_R1_R2_t5  -1
    x_R2_T2_A3  seq_R1_R2_t6  -1
    x_R2_T2_A3  seq_R2_R4_t4  1
    x_R2_T2_A3  seq_R2_R4_t5  1
    x_R2_T2_A3  seq_R2_R4_t6  1
    x_R3_T1_B1  Obj       842.85898335470392
    x_R3_T1_B1  once_R3   1
    x_R3_T1_B1  slot_T1_B1  1
    x_R3_T2_B1  Obj       842.85898335470392
    x_R3_T2_B1  once_R3   1
    x_R3_T2_B1  slot_T2_B1  1
    x_R3_T2_B1  cap_T2_B1  1
    x_R3_T1_A2  Obj       1242.9119778062718
    x_R3_T1_A2  once_R3   1
    x_R3_T1_A2  slot_T1_A2  1
    x_R3_T1_A2  seq_R4_R3_t4  -1
    x_R3_T2_A2  Obj       1242.9119778062718
    x_R3_T2_A2  once_R3   1
    x_R3_T2_A2  slot_T2_A2  1
    x_R3_T2_A2  seq_R4_R3_t4  -1
    x_R3_T1_B2  Obj       1642.9649722578397
    x_R3_T1_B2  once_R3   1
    x_R3_T1_B2  slot_T1_B2  1
    x_R3_T1_B2  seq_R4_R3_t4  -1
    x_R3_T1_B2  seq_R4_R3_t5  -1
    x_R3_T2_B2  Obj       1642.9649722578397
    x_R3_T2_B2  once_R3   1
    x_R3_T2_B2  slot_T2_B2  1
    x_R3_T2_B2  seq_R4_R3_t4  -1
    x_R3_T2_B2  seq_R4_R3_t5  -1
    x_R3_T2_B2  cap_T2_B1  1
    x_R4_T1_B1  Obj       842.85898335470392
    x_R4_T1_B1  once_R4   1
    x_R4_T1_B1  slot_T1_B1  1
    x_R4_T2_B1  Obj       842.85898335470392
    x_R4_T2_B1  once_R4   1
    x_R4_T2_B1  slot_T2_B1  1
    x_R4_T2_B1  cap_T2_B1  1
    x_R4_T1_A2  Obj       1242.9119778062718
    x_R4_T1_A2  once_R4   1
    x_R4_T1_A2  slot_T1_A2  1
    x_R4_T1_A2  seq_R2_R4_t4  -1
    x_R4_T1_A2  seq_R4_R3_t4  1
    x_R4_T2_A2  Obj       1242.9119778062718
    x_R4_T2_A2  once_R4   1
    x_R4_T2_A2  slot_T2_A2  1
    x_R4_T2_A2  seq_R2_R4_t4  -1
    x_R4_T2_A2  seq_R4_R3_t4  1
    x_R4_T1_B2  Obj       1642.9649722578397
    x_R4_T1_B2  once_R4   1
    x_R4_T1_B2  slot_T1_B2  1
    x_R4_T1_B2  seq_R2_R4_t4  -1
    x_R4_T1_B2  seq_R2_R4_t5  -1
    x_R4_T1_B2  seq_R4_R3_t4  1
    x_R4_T1_B2  seq_R4_R3_t5  1
    x_R4_T2_B2  Obj       1642.9649722578397
    x_R4_T2_B2  once_R4   1
    x_R4_T2_B2  slot_T2_B2  1
    x_R4_T2_B2  seq_R2_R4_t4  -1
    x_R4_T2_B2  seq_R2_R4_t5  -1
    x_R4_T2_B2  seq_R4_R3_t4  1
    x_R4_T2_B2  seq_R4_R3_t5  1
    x_R4_T2_B2  cap_T2_B1  1
    x_R4_T1_A3  Obj       2043.0179667094078
    x_R4_T1_A3  once_R4   1
    x_R4_T1_A3  slot_T1_A3  1
    x_R4_T1_A3  seq_R2_R4_t4  -1
    x_R4_T1_A3  seq_R2_R4_t5  -1
    x_R4_T1_A3  seq_R2_R4_t6  -1
    x_R4_T1_A3  seq_R4_R3_t4  1
    x_R4_T1_A3  seq_R4_R3_t5  1
    x_R4_T1_A3  seq_R4_R3_t6  1
    x_R4_T2_A3  Obj       2043.0179667094078
    x_R4_T2_A3  once_R4   1
    x_R4_T2_A3  slot_T2_A3  1
    x_R4_T2_A3  seq_R2_R4_t4  -1
    x_R4_T2_A3  seq_R2_R4_t5  -1
    x_R4_T2_A3  seq_R2_R4_t6  -1
    x_R4_T2_A3  seq_R4_R3_t4  1
    x_R4_T2_A3  seq_R4_R3_t5  1
    x_R4_T2_A3  seq_R4_R3_t6  1
    x_R4_T2_B3  Obj       2443.0709611609755
    x_R4_T2_B3  once_R4   1
    x_R4_T2_B3  slot_T2_B3  1
    x_R4_T2_B3  seq_R2_R4_t4  -1
    x_R4_T2_B3  seq_R2_R4_t5  -1
    x_R4_T2_B3  seq_R2_R4_t6  -1
    x_R4_T2_B3  seq_R4_R3_t4  1
    x_R4_T2_B3  seq_R4_R3_t5  1
    x_R4_T2_B3  seq_R4_R3_t6  1
    x_R4_T2_B3  seq_R4_R3_t7  1
    x_R4_T2_B3  cap_T2_B1  1
    x_R5_T1_A1  Obj       618.2059889031359
    x_R5_T1_A1  once_R5   1
    x_R5_T1_A1  slot_T1_A1  1
    x_R5_T1_B1  Obj       1018.2589833547039
    x_R5_T1_B1  once_R5   1
    x_R5_T1_B1  slot_T1_B1  1
    x_R5_T1_B1  seq_R5_R7_t3  1
    x_R5_T2_B1  Obj       1018.2589833547039
    x_R5_T2_B1  once_R5   1
    x_R5_T2_B1  slot_T2_B1  1
    x_R5_T2_B1  seq_R5_R7_t3  1
    x_R5_T1_A2  Obj       1418.3119778062717
    x_R5_T1_A2  once_R5   1
    x_R5_T1_A2  slot_T1_A2  1
    x_R5_T1_A2  seq_R5_R7_t3  1
    x_R5_T1_A2  seq_R5_R7_t4  1
    x_R5_T2_A2  Obj       1418.3119778062717
    x_R5_T2_A2  once_R5   1
    x_R5_T2_A2  slot_T2_A2  1
    x_R5_T2_A2  seq_R5_R7_t3  1
    x_R5_T2_A2  seq_R5_R7_t4  1
    x_R6_T1_A1  Obj       618.2059889031359
    x_R6_T1_A1  once_R6   1
    x_R6_T1_A1  slot_T1_A1  1
    x_R6_T1_B1  Obj       1018.2589833547039
    x_R6_T1_B1  once_R6   1
    x_R6_T1_B1  slot_T1_B1  1
    x_R6_T1_B1  seq_R7_R6_t3  -1
    x_R6_T2_B1  Obj       1018.2589833547039
    x_R6_T2_B1  once_R6   1
    x_R6_T2_B1  slot_T2_B1  1
    x_R6_T2_B1  seq_R7_R6_t3  -1
    x_R6_T1_A2  Obj       1418.3119778062717
    x_R6_T1_A2  once_R6   1
    x_R6_T1_A2  slot_T1_A2  1
    x_R6_T1_A2  seq_R6_R1_t4  1
    x_R6_T1_A2  seq_R7_R6_t3  -1
    x_R6_T1_A2  seq_R7_R6_t4  -1
    x_R6_T2_A2  Obj       1418.3119778062717
    x_R6_T2_A2  once_R6   1
    x_R6_T2_A2  slot_T2_A2  1
    x_R6_T2_A2  seq_R6_R1_t4  1
    x_R6_T2_A2  seq_R7_R6_t3  -1
    x_R6_T2_A2  seq_R7_R6_t4  -1
    x_R6_T1_B2  Obj       1818.3649722578396
    x_R6_T1_B2  once_R6   1
    x_R6_T1_B2  slot_T1_B2  1
    x_R6_T1_B2  seq_R6_R1_t4  1
    x_R6_T1_B2  seq_R6_R1_t5  1
    x_R6_T1_B2  seq_R7_R6_t3  -1
    x_R6_T1_B2  seq_R7_R6_t4  -1
    x_R6_T1_B2  seq_R7_R6_t5  -1
    x_R6_T2_B2  Obj       1818.3649722578396
    x_R6_T2_B2  once_R6   1
    x_R6_T2_B2  slot_T2_B2  1
    x_R6_T2_B2  seq_R6_R1_t4  1
    x_R6_T2_B2  seq_R6_R1_t5  1
    x_R6_T2_B2  seq_R7_R6_t3  -1
    x_R6_T2_B2  seq_R7_R6_t4  -1
    x_R6_T2_B2  seq_R7_R6_t5  -1
    x_R7_T1_A1  Obj       618.2059889031359
    x_R7_T1_A1  once_R7   1
    x_R7_T1_A1  slot_T1_A1  1
    x_R7_T1_B1  Obj       1018.2589833547039
    x_R7_T1_B1  once_R7   1
    x_R7_T1_B1  slot_T1_B1  1
    x_R7_T1_B1  seq_R5_R7_t3  -1
    x_R7_T1_B1  seq_R7_R6_t3  1
    x_R7_T2_B1  Obj       1018.2589833547039
    x_R7_T2_B1  once_R7   1
    x_R7_T2_B1  slot_T2_B1  1
    x_R7_T2_B1  seq_R5_R7_t3  -1
    x_R7_T2_B1  seq_R7_R6_t3  1
    x_R7_T1_A2  Obj       1418.3119778062717
    x_R7_T1_A2  once_R7   1
    x_R7_T1_A2  slot_T1_A2  1
    x_R7_T1_A2  seq_R5_R7_t3  -1
    x_R7_T1_A2  seq_R5_R7_t4  -1
    x_R7_T1_A2  seq_R7_R6_t3  1
    x_R7_T1_A2  seq_R7_R6_t4  1
    x_R7_T2_A2  Obj       1418.3119778062717
    x_R7_T2_A2  once_R7   1
    x_R7_T2_A2  slot_T2_A2  1
    x_R7_T2_A2  seq_R5_R7_t3  -1
    x_R7_T2_A2  seq_R5_R7_t4  -1
    x_R7_T2_A2  seq_R7_R6_t3  1
    x_R7_T2_A2  seq_R7_R6_t4  1
    x_R7_T1_B2  Obj       1818.3649722578396
    x_R7_T1_B2  once_R7   1
    x_R7_T1_B2  slot_T1_B2  1
    x_R7_T1_B2  seq_R5_R7_t3  -1
    x_R7_T1_B2  seq_R5_R7_t4  -1
    x_R7_T1_B2  seq_R7_R6_t3  1
    x_R7_T1_B2  seq_R7_R6_t4  1
    x_R7_T1_B2  seq_R7_R6_t5  1
    x_R7_T2_B2  Obj       1818.3649722578396
    x_R7_T2_B2  once_R7   1
    x_R7_T2_B2  slot_T2_B2  1
    x_R7_T2_B2  seq_R5_R7_t3  -1
    x_R7_T2_B2  seq_R5_R7_t4  -1
    x_R7_T2_B2  seq_R7_R6_t3  1
    x_R7_T2_B2  seq_R7_R6_t4  1
    x_R7_T2_B2  seq_R7_R6_t5  1
    x_R7_T1_A3  Obj       2218.4179667094077
    x_R7_T1_A3  once_R7   1
    x_R7_T1_A3  slot_T1_A3  1
    x_R7_T1_A3  seq_R5_R7_t3  -1
    x_R7_T1_A3  seq_R5_R7_t4  -1
    x_R7_T1_A3  seq_R7_R6_t3  1
    x_R7_T1_A3  seq_R7_R6_t4  1
    x_R7_T1_A3  seq_R7_R6_t5  1
    x_R7_T1_A3  seq_R7_R6_t6  1
    x_R7_T2_A3  Obj       2218.4179667094077
    x_R7_T2_A3  once_R7   1
    x_R7_T2_A3  slot_T2_A3  1
    x_R7_T2_A3  seq_R5_R7_t3  -1
    x_R7_T2_A3  seq_R5_R7_t4  -1
    x_R7_T2_A3  seq_R7_R6_t3  1
    x_R7_T2_A3  seq_R7_R6_t4  1
    x_R7_T2_A3  seq_R7_R6_t5  1
    x_R7_T2_A3  seq_R7_R6_t6  1
    MARK0001  'MARKER'                 'INTEND'
RHS
    RHS_V     once_R1   1
    RHS_V     once_R2   1
    RHS_V     once_R3   1
    RHS_V     once_R4   1
    RHS_V     once_R5   1
    RHS_V     once_R6   1
    RHS_V     once_R7   1
    RHS_V     slot_T1_A1  1
    RHS_V     slot_T1_B1  1
    RHS_V     slot_T2_B1  1
    RHS_V     slot_T1_A2  1
    RHS_V     slot_T2_A2  1
    RHS_V     slot_T1_B2  1
    RHS_V     slot_T2_B2  1
    RHS_V     slot_T1_A3  1
    RHS_V     slot_T2_A3  1
    RHS_V     slot_T2_B3  1
    RHS_V     cap_T2_B1  2
BOUNDS
 BV BOUND     x_R1_T1_B1
 BV BOUND     x_R1_T2_B1
 BV BOUND     x_R1_T1_A2
 BV BOUND     x_R1_T2_A2
 BV BOUND     x_R1_T1_B2
 BV BOUND     x_R1_T2_B2
 BV BOUND     x_R1_T1_A3
 BV BOUND     x_R1_T2_A3
 BV BOUND     x_R1_T1_B3
 BV BOUND     x_R1_T2_B3
 BV BOUND     x_R2_T1_B1
 BV BOUND     x_R2_T2_B1
 BV BOUND     x_R2_T1_A2
 BV BOUND     x_R2_T2_A2
 BV BOUND     x_R2_T1_B2
 BV BOUND     x_R2_T2_B2
 BV BOUND     x_R2_T1_A3
 BV BOUND     x_R2_T2_A3
 BV BOUND     x_R3_T1_B1
 BV BOUND     x_R3_T2_B1
 BV BOUND     x_R3_T1_A2
 BV BOUND     x_R3_T2_A2
 BV BOUND     x_R3_T1_B2
 BV BOUND     x_R3_T2_B2
 BV BOUND     x_R4_T1_B1
 BV BOUND     x_R4_T2_B1
 BV BOUND     x_R4_T1_A2
 BV BOUND     x_R4_T2_A2
 BV BOUND     x_R4_T1_B2
 BV BOUND     x_R4_T2_B2
 BV BOUND     x_R4_T1_A3
 BV BOUND     x_R4_T2_A3
 BV BOUND     x_R4_T2_B3
 BV BOUND     x_R5_T1_A1
 BV BOUND     x_R5_T1_B1
 BV BOUND     x_R5_T2_B1
 BV BOUND     x_R5_T1_A2
 BV BOUND     x_R5_T2_A2
 BV BOUND     x_R6_T1_A1
 BV BOUND     x_R6_T1_B1
 BV BOUND     x_R6_T2_B1
 BV BOUND     x_R6_T1_A2
 BV BOUND     x_R6_T2_A2
 BV BOUND     x_R6_T1_B2
 BV BOUND     x_R6_T2_B2
 BV BOUND     x_R7_T1_A1
 BV BOUND     x_R7_T1_B1
 BV BOUND     x_R7_T2_B1
 BV BOUND     x_R7_T1_A2
 BV BOUND     x_R7_T2_A2
 BV BOUND     x_R7_T1_B2
 BV BOUND     x_R7_T2_B2
 BV BOUND     x_R7_T1_A3
 BV BOUND     x_R7_T2_A3
ENDATA

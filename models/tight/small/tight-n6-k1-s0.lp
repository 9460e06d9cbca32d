\ File written by HiGHS .lp file handler
min
 obj: +720.10598890313588 x_R1_T1_A1 +1520.2119778062718 x_R1_T1_A2 +720.10598890313588 x_R2_T1_A1 +1520.2119778062718 x_R2_T1_A2 +1920.2649722578396 x_R2_T1_B2 +2320.3179667094078 x_R2_T1_A3 +720.10598890313588 x_R3_T1_A1 +1520.2119778062718 x_R3_T1_A2 +926.85898335470392 x_R4_T1_B1 +1326.9119778062718 x_R4_T1_A2 +1726.9649722578397 x_R4_T1_B2 +2127.0179667094076 x_R4_T1_A3 +2527.0709611609755 x_R4_T1_B3 +2927.1239556125433 x_R4_T1_A4 +3327.1769500641112 x_R4_T1_B4 +926.85898335470392 x_R5_T1_B1 +1326.9119778062718 x_R5_T1_A2 +1726.9649722578397
 x_R5_T1_B2 +2127.0179667094076 x_R5_T1_A3 +2527.0709611609755 x_R5_T1_B3 +926.85898335470392 x_R6_T1_B1 +1326.9119778062718 x_R6_T1_A2 +1726.9649722578397 x_R6_T1_B2 +2127.0179667094076 x_R6_T1_A3 +2527.0709611609755 x_R6_T1_B3 
st
 once_R1: +1 x_R1_T1_A1 +1 x_R1_T1_A2 = +1
 once_R2: +1 x_R2_T1_A1 +1 x_R2_T1_A2 +1 x_R2_T1_B2 +1 x_R2_T1_A3 = +1
 once_R3: +1 x_R3_T1_A1 +1 x_R3_T1_A2 = +1
 once_R4: +1 x_R4_T1_B1 +1 x_R4_T1_A2 +1 x_R4_T1_B2 +1 x_R4_T1_A3 +1 x_R4_T1_B3 +1 x_R4_T1_A4 +1 x_R4_T1_B4 = +1
 once_R5: +1 x_R5_T1_B1 +1 x_R5_T1_A2 +1 x_R5_T1_B2 +1 x_R5_T1_A3 +1 x_R5_T1_B3 = +1
 once_R6: +1 x_R6_T1_B1 +1 x_R6_T1_A2 +1 x_R6_T1_B2 +1 x_R6_T1_A3 +1 x_R6_T1_B3 = +1
 slot_T1_A1: +1 x_R1_T1_A1 +1 x_R2_T1_A1 +1 x_R3_T1_A1 <= +1
 slot_T1_B1: +1 x_R4_T1_B1 +1 x_R5_T1_B1 +1 x_R6_T1_B1 <= +1
 slot_T1_A2: +1 x_R1_T1_A2 +1 x_R2_T1_A2 +1 x_R3_T1_A2 +1 x_R4_T1_A2 +1 x_R5_T1_A2 +1 x_R6_T1_A2 <= +1
 slot_T1_B2: +1 x_R2_T1_B2 +1 x_R4_T1_B2 +1 x_R5_T1_B2 +1 x_R6_T1_B2 <= +1
 slot_T1_A3: +1 x_R2_T1_A3 +1 x_R4_T1_A3 +1 x_R5_T1_A3 +1 x_R6_T1_A3 <= +1
 slot_T1_B3: +1 x_R4_T1_B3 +1 x_R5_T1_B3 +1 x_R6_T1_B3 <= +1
 seq_R1_R3_t4: +1 x_R1_T1_A2 -1 x_R3_T1_A2 <= +0
 seq_R2_R6_t4: +1 x_R2_T1_A2 +1 x_R2_T1_B2 +1 x_R2_T1_A3 -1 x_R6_T1_A2 -1 x_R6_T1_B2 -1 x_R6_T1_A3 -1 x_R6_T1_B3 <= +0
 seq_R2_R6_t5: +1 x_R2_T1_B2 +1 x_R2_T1_A3 -1 x_R6_T1_B2 -1 x_R6_T1_A3 -1 x_R6_T1_B3 <= +0
 seq_R2_R6_t6: +1 x_R2_T1_A3 -1 x_R6_T1_A3 -1 x_R6_T1_B3 <= +0
 seq_R3_R2_t4: -1 x_R2_T1_A2 -1 x_R2_T1_B2 -1 x_R2_T1_A3 +1 x_R3_T1_A2 <= +0
 seq_R5_R4_t4: -1 x_R4_T1_A2 -1 x_R4_T1_B2 -1 x_R4_T1_A3 -1 x_R4_T1_B3 -1 x_R4_T1_A4 -1 x_R4_T1_B4 +1 x_R5_T1_A2 +1 x_R5_T1_B2 +1 x_R5_T1_A3 +1 x_R5_T1_B3 <= +0
 seq_R5_R4_t5: -1 x_R4_T1_B2 -1 x_R4_T1_A3 -1 x_R4_T1_B3 -1 x_R4_T1_A4 -1 x_R4_T1_B4 +1 x_R5_T1_B2 +1 x_R5_T1_A3 +1 x_R5_T1_B3 <= +0
 seq_R5_R4_t6: -1 x_R4_T1_A3 -1 x_R4_T1_B3 -1 x_R4_T1_A4 -1 x_R4_T1_B4 +1 x_R5_T1_A3 +1 x_R5_T1_B3 <= +0
 seq_R5_R4_t7: -1 x_R4_T1_B3 -1 x_R4_T1_A4 -1 x_R4_T1_B4 +1 x_R5_T1_B3 <= +0
 seq_R6_R5_t4: -1 x_R5_T1_A2 -1 x_R5_T1_B2 -1 x_R5_T1_A3 -1 x_R5_T1_B3 +1 x_R6_T1_A2 +1 x_R6_T1_B2 +1 x_R6_T1_A3 +1 x_R6_T1_B3 <= +0
 seq_R6_R5_t5: -1 x_R5_T1_B2 -1 x_R5_T1_A3 -1 x_R5_T1_B3 +1 x_R6_T1_B2 +1 x_R6_T1_A3 +1 x_R6_T1_B3 <= +0
 seq_R6_R5_t6: -1 x_R5_T1_A3 -1 x_R5_T1_B3 +1 x_R6_T1_A3 +1 x_R6_T1_B3 <= +0
 seq_R6_R5_t7: -1 x_R5_T1_B3 +1 x_R6_T1_B3 <= +0
 cap_T1_B2: +1 x_R4_T1_B2 +1 x_R4_T1_B3 +1 x_R4_T1_B4 +1 x_R5_T1_B2 +1 x_R5_T1_B3 +1 x_R6_T1_B2 +1 x_R6_T1_B3 <= +2
bounds
 x_R1_T1_A1 <= 1
 x_R1_T1_A2 <= 1
 x_R2_T1_A1 <= 1
 x_R2_T1_A2 <= 1
 x_R2_T1_B2 <= 1
 x_R2_T1_A3 <= 1
 x_R3_T1_A1 <= 1
 x_R3_T1_A2 <= 1
 x_R4_T1_B1 <= 1
 x_R4_T1_A2 <= 1
 x_R4_T1_B2 <= 1
 x_R4_T1_A3 <= 1
 x_R4_T1_B3 <= 1
 x_R4_T1_A4 <= 1
 x_R4_T1_B4 <= 1
 x_R5_T1_B1 <= 1
 x_R5_T1_A2 <= 1
 x_R5_T1_B2 <= 1
 x_R5_T1_A3 <= 1
 x_R5_T1_B3 <= 1
 x_R6_T1_B1 <= 1
 x_R6_T1_A2 <= 1
 x_R6_T1_B2 <= 1
 x_R6_T1_A3 <= 1
 x_R6_T1_B3 <= 1
bin
 x_R1_T1_A1
 x_R1_T1_A2
 x_R2_T1_A1
 x_R2_T1_A2
 x_R2_T1_B2
 x_R2_T1_A3
 x_R3_T1_A1
 x_R3_T1_A2
 x_R4_T1_B1
 x_R4_T1_A2
 x_R4_T1_B2
 x_R4_T1_A3
 x_R4_T1_B3
 x_R4_T1_A4
 x_R4_T1_B4
 x_R5_T1_B1
 x_R5_T1_A2
 x_R5_T1_B2
 x_R5_T1_A3
 x_R5_T1_B3
 x_R6_T1_B1
 x_R6_T1_A2
 x_R6_T1_B2
 x_R6_T1_A3
 x_R6_T1_B3
gen
semi
end

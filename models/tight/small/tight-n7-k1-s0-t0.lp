\ File written by HiGHS .lp file handler
min
 obj: +1227.4119778062718 x_R1_T1_A2 +1627.4649722578397 x_R1_T1_B2 +2027.5179667094078 x_R1_T1_A3 +2427.5709611609755 x_R1_T1_B3 +2827.6239556125433 x_R1_T1_A4 +1227.4119778062718 x_R2_T1_A2 +1627.4649722578397 x_R2_T1_B2 +2027.5179667094078 x_R2_T1_A3 +2427.5709611609755 x_R2_T1_B3 +2827.6239556125433 x_R2_T1_A4 +1535.2119778062718 x_R3_T1_A2 +1535.2119778062718 x_R4_T1_A2 +1935.2649722578396 x_R4_T1_B2 +2335.3179667094078 x_R4_T1_A3 +1535.2119778062718 x_R5_T1_A2 +1935.2649722578396 x_R5_T1_B2 +2335.3179667094078 x_R5_T1_A3 +2735.3709611609756
 x_R5_T1_B3 +1566.8769500641115 x_R6_T1_B4 +1166.8239556125436 x_R7_T1_A4 +1566.8769500641115 x_R7_T1_B4 +1966.9299445156794 x_R7_T1_A5 
st
 once_R1: +1 x_R1_T1_A2 +1 x_R1_T1_B2 +1 x_R1_T1_A3 +1 x_R1_T1_B3 +1 x_R1_T1_A4 = +1
 once_R2: +1 x_R2_T1_A2 +1 x_R2_T1_B2 +1 x_R2_T1_A3 +1 x_R2_T1_B3 +1 x_R2_T1_A4 = +1
 once_R3: +1 x_R3_T1_A2 = +1
 once_R4: +1 x_R4_T1_A2 +1 x_R4_T1_B2 +1 x_R4_T1_A3 = +1
 once_R5: +1 x_R5_T1_A2 +1 x_R5_T1_B2 +1 x_R5_T1_A3 +1 x_R5_T1_B3 = +1
 once_R6: +1 x_R6_T1_B4 = +1
 once_R7: +1 x_R7_T1_A4 +1 x_R7_T1_B4 +1 x_R7_T1_A5 = +1
 slot_T1_A2: +1 x_R1_T1_A2 +1 x_R2_T1_A2 +1 x_R3_T1_A2 +1 x_R4_T1_A2 +1 x_R5_T1_A2 <= +1
 slot_T1_B2: +1 x_R1_T1_B2 +1 x_R2_T1_B2 +1 x_R4_T1_B2 +1 x_R5_T1_B2 <= +1
 slot_T1_A3: +1 x_R1_T1_A3 +1 x_R2_T1_A3 +1 x_R4_T1_A3 +1 x_R5_T1_A3 <= +1
 slot_T1_B3: +1 x_R1_T1_B3 +1 x_R2_T1_B3 +1 x_R5_T1_B3 <= +1
 slot_T1_A4: +1 x_R1_T1_A4 +1 x_R2_T1_A4 +1 x_R7_T1_A4 <= +1
 slot_T1_B4: +1 x_R6_T1_B4 +1 x_R7_T1_B4 <= +1
 seq_R2_R1_t5: -1 x_R1_T1_B2 -1 x_R1_T1_A3 -1 x_R1_T1_B3 -1 x_R1_T1_A4 +1 x_R2_T1_B2 +1 x_R2_T1_A3 +1 x_R2_T1_B3 +1 x_R2_T1_A4 <= +0
 seq_R2_R1_t6: -1 x_R1_T1_A3 -1 x_R1_T1_B3 -1 x_R1_T1_A4 +1 x_R2_T1_A3 +1 x_R2_T1_B3 +1 x_R2_T1_A4 <= +0
 seq_R2_R1_t7: -1 x_R1_T1_B3 -1 x_R1_T1_A4 +1 x_R2_T1_B3 +1 x_R2_T1_A4 <= +0
 seq_R2_R1_t8: -1 x_R1_T1_A4 +1 x_R2_T1_A4 <= +0
 seq_R4_R2_t5: -1 x_R2_T1_B2 -1 x_R2_T1_A3 -1 x_R2_T1_B3 -1 x_R2_T1_A4 +1 x_R4_T1_B2 +1 x_R4_T1_A3 <= +0
 seq_R4_R2_t6: -1 x_R2_T1_A3 -1 x_R2_T1_B3 -1 x_R2_T1_A4 +1 x_R4_T1_A3 <= +0
 seq_R5_R4_t5: -1 x_R4_T1_B2 -1 x_R4_T1_A3 +1 x_R5_T1_B2 +1 x_R5_T1_A3 +1 x_R5_T1_B3 <= +0
 seq_R5_R4_t6: -1 x_R4_T1_A3 +1 x_R5_T1_A3 +1 x_R5_T1_B3 <= +0
 seq_R5_R4_t7: +1 x_R5_T1_B3 <= +0
 seq_R6_R7_t9: +1 x_R6_T1_B4 -1 x_R7_T1_B4 -1 x_R7_T1_A5 <= +0
bounds
 x_R1_T1_A2 <= 1
 x_R1_T1_B2 <= 1
 x_R1_T1_A3 <= 1
 x_R1_T1_B3 <= 1
 x_R1_T1_A4 <= 1
 x_R2_T1_A2 <= 1
 x_R2_T1_B2 <= 1
 x_R2_T1_A3 <= 1
 x_R2_T1_B3 <= 1
 x_R2_T1_A4 <= 1
 x_R3_T1_A2 <= 1
 x_R4_T1_A2 <= 1
 x_R4_T1_B2 <= 1
 x_R4_T1_A3 <= 1
 x_R5_T1_A2 <= 1
 x_R5_T1_B2 <= 1
 x_R5_T1_A3 <= 1
 x_R5_T1_B3 <= 1
 x_R6_T1_B4 <= 1
 x_R7_T1_A4 <= 1
 x_R7_T1_B4 <= 1
 x_R7_T1_A5 <= 1
bin
 x_R1_T1_A2
 x_R1_T1_B2
 x_R1_T1_A3
 x_R1_T1_B3
 x_R1_T1_A4
 x_R2_T1_A2
 x_R2_T1_B2
 x_R2_T1_A3
 x_R2_T1_B3
 x_R2_T1_A4
 x_R3_T1_A2
 x_R4_T1_A2
 x_R4_T1_B2
 x_R4_T1_A3
 x_R5_T1_A2
 x_R5_T1_B2
 x_R5_T1_A3
 x_R5_T1_B3
 x_R6_T1_B4
 x_R7_T1_A4
 x_R7_T1_B4
 x_R7_T1_A5
gen
semi
end

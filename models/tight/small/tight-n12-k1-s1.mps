NAME        
ROWS
 N  Obj     
 E  once_R01
 E  once_R02
 E  once_R03
 E  once_R04
 E  once_R05
 E  once_R06
 E  once_R07
 E  once_R08
 E  once_R09
 E  once_R10
 E  once_R11
 E  once_R12
 L  slot_T1_A2
 L  slot_T1_B2
 L  slot_T1_A3
 L  slot_T1_B3
 L  slot_T1_A4
 L  slot_T1_B4
 L  slot_T1_A5
 L  slot_T1_B6
 L  slot_T1_A7
 L  slot_T1_B7
 L  slot_T1_A8
 L  slot_T1_B8
 L  seq_R01_R02_t6
 L  seq_R02_R04_t5
 L  seq_R02_R04_t6
 L  seq_R02_R04_t7
 L  seq_R02_R04_t8
 L  seq_R03_R05_t5
 L  seq_R03_R05_t6
 L  seq_R03_R05_t7
 L  seq_R03_R05_t8
 L  seq_R04_R03_t6
 L  seq_R05_R07_t7
 L  seq_R05_R07_t8
 L  seq_R05_R07_t9
 L  seq_R06_R08_t7
 L  seq_R06_R08_t8
 L  seq_R06_R08_t9
 L  seq_R06_R08_t10
 L  seq_R07_R06_t7
 L  seq_R07_R06_t8
 L  seq_R07_R06_t9
 L  seq_R07_R06_t10
 L  seq_R09_R10_t15
 L  seq_R10_R11_t14
 L  seq_R10_R11_t15
 L  seq_R10_R11_t16
 L  seq_R10_R11_t17
 L  seq_R11_R12_t14
 L  seq_R11_R12_t15
 L  seq_R11_R12_t16
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R01_T1_A2  Obj       1515.5119778062717
    x_R01_T1_A2  once_R01  1
    x_R01_T1_A2  slot_T1_A2  1
    x_R01_T1_A3  Obj       2315.6179667094079
    x_R01_T1_A3  once_R01  1
    x_R01_T1_A3  slot_T1_A3  1
    x_R01_T1_A3  seq_R01_R02_t6  1
    x_R02_T1_A2  Obj       1515.5119778062717
    x_R02_T1_A2  once_R02  1
    x_R02_T1_A2  slot_T1_A2  1
    x_R02_T1_B2  Obj       1915.5649722578396
    x_R02_T1_B2  once_R02  1
    x_R02_T1_B2  slot_T1_B2  1
    x_R02_T1_B2  seq_R02_R04_t5  1
    x_R02_T1_A3  Obj       2315.6179667094079
    x_R02_T1_A3  once_R02  1
    x_R02_T1_A3  slot_T1_A3  1
    x_R02_T1_A3  seq_R01_R02_t6  -1
    x_R02_T1_A3  seq_R02_R04_t5  1
    x_R02_T1_A3  seq_R02_R04_t6  1
    x_R02_T1_B3  Obj       2715.6709611609758
    x_R02_T1_B3  once_R02  1
    x_R02_T1_B3  slot_T1_B3  1
    x_R02_T1_B3  seq_R01_R02_t6  -1
    x_R02_T1_B3  seq_R02_R04_t5  1
    x_R02_T1_B3  seq_R02_R04_t6  1
    x_R02_T1_B3  seq_R02_R04_t7  1
    x_R02_T1_A4  Obj       3115.7239556125437
    x_R02_T1_A4  once_R02  1
    x_R02_T1_A4  slot_T1_A4  1
    x_R02_T1_A4  seq_R01_R02_t6  -1
    x_R02_T1_A4  seq_R02_R04_t5  1
    x_R02_T1_A4  seq_R02_R04_t6  1
    x_R02_T1_A4  seq_R02_R04_t7  1
    x_R02_T1_A4  seq_R02_R04_t8  1
    x_R03_T1_A2  Obj       1437.1119778062719
    x_R03_T1_A2  once_R03  1
    x_R03_T1_A2  slot_T1_A2  1
    x_R03_T1_B2  Obj       1837.1649722578397
    x_R03_T1_B2  once_R03  1
    x_R03_T1_B2  slot_T1_B2  1
    x_R03_T1_B2  seq_R03_R05_t5  1
    x_R03_T1_A3  Obj       2237.2179667094078
    x_R03_T1_A3  once_R03  1
    x_R03_T1_A3  slot_T1_A3  1
    x_R03_T1_A3  seq_R03_R05_t5  1
    x_R03_T1_A3  seq_R03_R05_t6  1
    x_R03_T1_A3  seq_R04_R03_t6  -1
    x_R03_T1_B3  Obj       2637.2709611609757
    x_R03_T1_B3  once_R03  1
    x_R03_T1_B3  slot_T1_B3  1
    x_R03_T1_B3  seq_R03_R05_t5  1
    x_R03_T1_B3  seq_R03_R05_t6  1
    x_R03_T1_B3  seq_R03_R05_t7  1
    x_R03_T1_B3  seq_R04_R03_t6  -1
    x_R03_T1_A4  Obj       3037.3239556125436
    x_R03_T1_A4  once_R03  1
    x_R03_T1_A4  slot_T1_A4  1
    x_R03_T1_A4  seq_R03_R05_t5  1
    x_R03_T1_A4  seq_R03_R05_t6  1
    x_R03_T1_A4  seq_R03_R05_t7  1
    x_R03_T1_A4  seq_R03_R05_t8  1
    x_R03_T1_A4  seq_R04_R03_t6  -1
    x_R04_T1_A2  Obj       1437.1119778062719
    x_R04_T1_A2  once_R04  1
    x_R04_T1_A2  slot_T1_A2  1
    x_R04_T1_A3  Obj       2237.2179667094078
    x_R04_T1_A3  once_R04  1
    x_R04_T1_A3  slot_T1_A3  1
    x_R04_T1_A3  seq_R02_R04_t5  -1
    x_R04_T1_A3  seq_R02_R04_t6  -1
    x_R04_T1_A3  seq_R04_R03_t6  1
    x_R05_T1_A2  Obj       1437.1119778062719
    x_R05_T1_A2  once_R05  1
    x_R05_T1_A2  slot_T1_A2  1
    x_R05_T1_B2  Obj       1837.1649722578397
    x_R05_T1_B2  once_R05  1
    x_R05_T1_B2  slot_T1_B2  1
    x_R05_T1_B2  seq_R03_R05_t5  -1
    x_R05_T1_A3  Obj       2237.2179667094078
    x_R05_T1_A3  once_R05  1
    x_R05_T1_A3  slot_T1_A3  1
    x_R05_T1_A3  seq_R03_R05_t5  -1
    x_R05_T1_A3  seq_R03_R05_t6  -1
    x_R05_T1_B3  Obj       2637.2709611609757
    x_R05_T1_B3  once_R05  1
    x_R05_T1_B3  slot_T1_B3  1
    x_R05_T1_B3  seq_R03_R05_t5  -1
    x_R05_T1_B3  seq_R03_R05_t6  -1
    x_R05_T1_B3  seq_R03_R05_t7  -1
    x_R05_T1_B3  seq_R05_R07_t7  1
    x_R05_T1_A4  Obj       3037.3239556125436
    x_R05_T1_A4  once_R05  1
    x_R05_T1_A4  slot_T1_A4  1
    x_R05_T1_A4  seq_R03_R05_t5  -1
    x_R05_T1_A4  seq_R03_R05_t6  -1
    x_R05_T1_A4  seq_R03_R05_t7  -1
    x_R05_T1_A4  seq_R03_R05_t8  -1
    x_R05_T1_A4  seq_R05_R07_t7  1
    x_R05_T1_A4  seq_R05_R07_t8  1
    x_R05_T1_B4  Obj       3437.3769500641115
    x_R05_T1_B4  once_R05  1
    x_R05_T1_B4  slot_T1_B4  1
    x_R05_T1_B4  seq_R03_R05_t5  -1
    x_R05_T1_B4  seq_R03_R05_t6  -1
    x_R05_T1_B4  seq_R03_R05_t7  -1
    x_R05_T1_B4  seq_R03_R05_t8  -1
    x_R05_T1_B4  seq_R05_R07_t7  1
    x_R05_T1_B4  seq_R05_R07_t8  1
    x_R05_T1_B4  seq_R05_R07_t9  1
    x_R06_T1_A3  Obj       593.21796670940785
    x_R06_T1_A3  once_R06  1
    x_R06_T1_A3  slot_T1_A3  1
    x_R06_T1_B3  Obj       993.27096116097573
    x_R06_T1_B3  once_R06  1
    x_R06_T1_B3  slot_T1_B3  1
    x_R06_T1_B3  seq_R06_R08_t7  1
    x_R06_T1_B3  seq_R07_R06_t7  -1
    x_R06_T1_A4  Obj       1393.3239556125436
    x_R06_T1_A4  once_R06  1
    x_R06_T1_A4  slot_T1_A4  1
    x_R06_T1_A4  seq_R06_R08_t7  1
    x_R06_T1_A4  seq_R06_R08_t8  1
    x_R06_T1_A4  seq_R07_R06_t7  -1
    x_R06_T1_A4  seq_R07_R06_t8  -1
    x_R06_T1_B4  Obj       1793.3769500641115
    x_R06_T1_B4  once_R06  1
    x_R06_T1_B4  slot_T1_B4  1
    x_R06_T1_B4  seq_R06_R08_t7  1
    x_R06_T1_B4  seq_R06_R08_t8  1
    x_R06_T1_B4  seq_R06_R08_t9  1
    x_R06_T1_B4  seq_R07_R06_t7  -1
    x_R06_T1_B4  seq_R07_R06_t8  -1
    x_R06_T1_B4  seq_R07_R06_t9  -1
    x_R06_T1_A5  Obj       2193.4299445156794
    x_R06_T1_A5  once_R06  1
    x_R06_T1_A5  slot_T1_A5  1
    x_R06_T1_A5  seq_R06_R08_t7  1
    x_R06_T1_A5  seq_R06_R08_t8  1
    x_R06_T1_A5  seq_R06_R08_t9  1
    x_R06_T1_A5  seq_R06_R08_t10  1
    x_R06_T1_A5  seq_R07_R06_t7  -1
    x_R06_T1_A5  seq_R07_R06_t8  -1
    x_R06_T1_A5  seq_R07_R06_t9  -1
    x_R06_T1_A5  seq_R07_R06_t10  -1
    x_R07_T1_A3  Obj       593.21796670940785
    x_R07_T1_A3  once_R07  1
    x_R07_T1_A3  slot_T1_A3  1
    x_R07_T1_B3  Obj       993.27096116097573
    x_R07_T1_B3  once_R07  1
    x_R07_T1_B3  slot_T1_B3  1
    x_R07_T1_B3  seq_R05_R07_t7  -1
    x_R07_T1_B3  seq_R07_R06_t7  1
    x_R07_T1_A4  Obj       1393.3239556125436
    x_R07_T1_A4  once_R07  1
    x_R07_T1_A4  slot_T1_A4  1
    x_R07_T1_A4  seq_R05_R07_t7  -1
    x_R07_T1_A4  seq_R05_R07_t8  -1
    x_R07_T1_A4  seq_R07_R06_t7  1
    x_R07_T1_A4  seq_R07_R06_t8  1
    x_R07_T1_B4  Obj       1793.3769500641115
    x_R07_T1_B4  once_R07  1
    x_R07_T1_B4  slot_T1_B4  1
    x_R07_T1_B4  seq_R05_R07_t7  -1
    x_R07_T1_B4  seq_R05_R07_t8  -1
    x_R07_T1_B4  seq_R05_R07_t9  -1
    x_R07_T1_B4  seq_R07_R06_t7  1
    x_R07_T1_B4  seq_R07_R06_t8  1
    x_R07_T1_B4  seq_R07_R06_t9  1
    x_R07_T1_A5  Obj       2193.4299445156794
    x_R07_T1_A5  once_R07  1
    x_R07_T1_A5  slot_T1_A5  1
    x_R07_T1_A5  seq_R05_R07_t7  -1
    x_R07_T1_A5  seq_R05_R07_t8  -1
    x_R07_T1_A5  seq_R05_R07_t9  -1
    x_R07_T1_A5  seq_R07_R06_t7  1
    x_R07_T1_A5  seq_R07_R06_t8  1
    x_R07_T1_A5  seq_R07_R06_t9  1
    x_R07_T1_A5  seq_R07_R06_t10  1
    x_R08_T1_A3  Obj       593.21796670940785
    x_R08_T1_A3  once_R08  1
    x_R08_T1_A3  slot_T1_A3  1
    x_R08_T1_B3  Obj       993.27096116097573
    x_R08_T1_B3  once_R08  1
    x_R08_T1_B3  slot_T1_B3  1
    x_R08_T1_B3  seq_R06_R08_t7  -1
    x_R08_T1_A4  Obj       1393.3239556125436
    x_R08_T1_A4  once_R08  1
    x_R08_T1_A4  slot_T1_A4  1
    x_R08_T1_A4  seq_R06_R08_t7  -1
    x_R08_T1_A4  seq_R06_R08_t8  -1
    x_R08_T1_B4  Obj       1793.3769500641115
    x_R08_T1_B4  once_R08  1
    x_R08_T1_B4  slot_T1_B4  1
    x_R08_T1_B4  seq_R06_R08_t7  -1
    x_R08_T1_B4  seq_R06_R08_t8  -1
    x_R08_T1_B4  seq_R06_R08_t9  -1
    x_R08_T1_A5  Obj       2193.4299445156794
    x_R08_T1_A5  once_R08  1
    x_R08_T1_A5  slot_T1_A5  1
    x_R08_T1_A5  seq_R06_R08_t7  -1
    x_R08_T1_A5  seq_R06_R08_t8  -1
    x_R08_T1_A5  seq_R06_R08_t9  -1
    x_R08_T1_A5  seq_R06_R08_t10  -1
    x_R08_T1_B5  Obj       2593.4829389672473
    x_R08_T1_B5  once_R08  1
    x_R08_T1_B5  seq_R06_R08_t7  -1
    x_R08_T1_B5  seq_R06_R08_t8  -1
    x_R08_T1_B5  seq_R06_R08_t9  -1
    x_R08_T1_B5  seq_R06_R08_t10  -1
    x_R09_T1_B6  Obj       1494.5889278703839
    x_R09_T1_B6  once_R09  1
    x_R09_T1_B6  slot_T1_B6  1
    x_R09_T1_B7  Obj       2294.6949167735197
    x_R09_T1_B7  once_R09  1
    x_R09_T1_B7  slot_T1_B7  1
    x_R09_T1_B7  seq_R09_R10_t15  1
    x_R10_T1_B6  Obj       1494.5889278703839
    x_R10_T1_B6  once_R10  1
    x_R10_T1_B6  slot_T1_B6  1
    x_R10_T1_A7  Obj       1894.6419223219514
    x_R10_T1_A7  once_R10  1
    x_R10_T1_A7  slot_T1_A7  1
    x_R10_T1_A7  seq_R10_R11_t14  1
    x_R10_T1_B7  Obj       2294.6949167735197
    x_R10_T1_B7  once_R10  1
    x_R10_T1_B7  slot_T1_B7  1
    x_R10_T1_B7  seq_R09_R10_t15  -1
    x_R10_T1_B7  seq_R10_R11_t14  1
    x_R10_T1_B7  seq_R10_R11_t15  1
    x_R10_T1_A8  Obj       2694.7479112250871
    x_R10_T1_A8  once_R10  1
    x_R10_T1_A8  slot_T1_A8  1
    x_R10_T1_A8  seq_R09_R10_t15  -1
    x_R10_T1_A8  seq_R10_R11_t14  1
    x_R10_T1_A8  seq_R10_R11_t15  1
    x_R10_T1_A8  seq_R10_R11_t16  1
    x_R10_T1_B8  Obj       3094.8009056766555
    x_R10_T1_B8  once_R10  1
    x_R10_T1_B8  slot_T1_B8  1
    x_R10_T1_B8  seq_R09_R10_t15  -1
    x_R10_T1_B8  seq_R10_R11_t14  1
    x_R10_T1_B8  seq_R10_R11_t15  1
    x_R10_T1_B8  seq_R10_R11_t16  1
    x_R10_T1_B8  seq_R10_R11_t17  1
    x_R11_T1_B6  Obj       1494.5889278703839
    x_R11_T1_B6  once_R11  1
    x_R11_T1_B6  slot_T1_B6  1
    x_R11_T1_A7  Obj       1894.6419223219514
    x_R11_T1_A7  once_R11  1
    x_R11_T1_A7  slot_T1_A7  1
    x_R11_T1_A7  seq_R10_R11_t14  -1
    x_R11_T1_A7  seq_R11_R12_t14  1
    x_R11_T1_B7  Obj       2294.6949167735197
    x_R11_T1_B7  once_R11  1
    x_R11_T1_B7  slot_T1_B7  1
    x_R11_T1_B7  seq_R10_R11_t14  -1
    x_R11_T1_B7  seq_R10_R11_t15  -1
    x_R11_T1_B7  seq_R11_R12_t14  1
    x_R11_T1_B7  seq_R11_R12_t15  1
    x_R11_T1_A8  Obj       2694.7479112250871
    x_R11_T1_A8  once_R11  1
    x_R11_T1_A8  slot_T1_A8  1
    x_R11_T1_A8  seq_R10_R11_t14  -1
    x_R11_T1_A8  seq_R10_R11_t15  -1
    x_R11_T1_A8  seq_R10_R11_t16  -1
    x_R11_T1_A8  seq_R11_R12_t14  1
    x_R11_T1_A8  seq_R11_R12_t15  1
    x_R11_T1_A8  seq_R11_R12_t16  1
    x_R12_T1_B6  Obj       1494.5889278703839
    x_R12_T1_B6  once_R12  1
    x_R12_T1_B6  slot_T1_B6  1
    x_R12_T1_A7  Obj       1894.6419223219514
    x_R12_T1_A7  once_R12  1
    x_R12_T1_A7  slot_T1_A7  1
    x_R12_T1_A7  seq_R11_R12_t14  -1
    x_R12_T1_B7  Obj       2294.6949167735197
    x_R12_T1_B7  once_R12  1
    x_R12_T1_B7  slot_T1_B7  1
    x_R12_T1_B7  seq_R11_R12_t14  -1
    x_R12_T1_B7  seq_R11_R12_t15  -1
    x_R12_T1_A8  Obj       2694.7479112250871
    x_R12_T1_A8  once_R12  1
    x_R12_T1_A8  slot_T1_A8  1
    x_R12_T1_A8  seq_R11_R12_t14  -1
    x_R12_T1_A8  seq_R11_R12_t15  -1
    x_R12_T1_A8  seq_R11_R12_t16  -1
    x_R12_T1_B8  Obj       3094.8009056766555
    x_R12_T1_B8  once_R12  1
    x_R12_T1_B8  slot_T1_B8  1
    x_R12_T1_B8  seq_R11_R12_t14  -1
    x_R12_T1_B8  seq_R11_R12_t15  -1
    x_R12_T1_B8  seq_R11_R12_t16  -1
    MARK0001  'MARKER'                 'INTEND'
RHS
    RHS_V     once_R01  1
    RHS_V     once_R02  1
    RHS_V     once_R03  1
    RHS_V     once_R04  1
    RHS_V     once_R05  1
    RHS_V     once_R06  1
    RHS_V     once_R07  1
    RHS_V     once_R08  1
    RHS_V     once_R09  1
    RHS_V     once_R10  1
    RHS_V     once_R11  1
    RHS_V     once_R12  1
    RHS_V     slot_T1_A2  1
    RHS_V     slot_T1_B2  1
    RHS_V     slot_T1_A3  1
    RHS_V     slot_T1_B3  1
    RHS_V     slot_T1_A4  1
    RHS_V     slot_T1_B4  1
    RHS_V     slot_T1_A5  1
    RHS_V     slot_T1_B6  1
    RHS_V     slot_T1_A7  1
    RHS_V     slot_T1_B7  1
    RHS_V     slot_T1_A8  1
    RHS_V     slot_T1_B8  1
BOUNDS
 BV BOUND     x_R01_T1_A2
 BV BOUND     x_R01_T1_A3
 BV BOUND     x_R02_T1_A2
 BV BOUND     x_R02_T1_B2
 BV BOUND     x_R02_T1_A3
 BV BOUND     x_R02_T1_B3
 BV BOUND     x_R02_T1_A4
 BV BOUND     x_R03_T1_A2
 BV BOUND     x_R03_T1_B2
 BV BOUND     x_R03_T1_A3
 BV BOUND     x_R03_T1_B3
 BV BOUND     x_R03_T1_A4
 BV BOUND     x_R04_T1_A2
 BV BOUND     x_R04_T1_A3
 BV BOUND     x_R05_T1_A2
 BV BOUND     x_R05_T1_B2
 BV BOUND     x_R05_T1_A3
 BV BOUND     x_R05_T1_B3
 BV BOUND     x_R05_T1_A4
 BV BOUND     x_R05_T1_B4
 BV BOUND     x_R06_T1_A3
 BV BOUND     x_R06_T1_B3
 BV BOUND     x_R06_T1_A4
 BV BOUND     x_R06_T1_B4
 BV BOUND     x_R06_T1_A5
 BV BOUND     x_R07_T1_A3
 BV BOUND     x_R07_T1_B3
 BV BOUND     x_R07_T1_A4
 BV BOUND     x_R07_T1_B4
 BV BOUND     x_R07_T1_A5
 BV BOUND     x_R08_T1_A3
 BV BOUND     x_R08_T1_B3
 BV BOUND     x_R08_T1_A4
 BV BOUND     x_R08_T1_B4
 BV BOUND     x_R08_T1_A5
 BV BOUND     x_R08_T1_B5
 BV BOUND     x_R09_T1_B6
 BV BOUND     x_R09_T1_B7
 BV BOUND     x_R10_T1_B6
 BV BOUND     x_R10_T1_A7
 BV BOUND     x_R10_T1_B7
 BV BOUND     x_R10_T1_A8
 BV BOUND     x_R10_T1_B8
 BV BOUND     x_R11_T1_B6
 BV BOUND     x_R11_T1_A7
 BV BOUND     x_R11_T1_B7
 BV BOUND     x_R11_T1_A8
 BV BOUND     x_R12_T1_B6
 BV BOUND     x_R12_T1_A7
 BV BOUND     x_R12_T1_B7
 BV BOUND     x_R12_T1_A8
 BV BOUND     x_R12_T1_B8
ENDATA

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
 L  slot_T1_A1
 L  slot_T1_B1
 L  slot_T2_B1
 L  slot_T1_A2
 L  slot_T2_A2
 L  slot_T1_B2
 L  slot_T2_B2
 L  slot_T1_A3
 L  slot_T2_A3
 L  slot_T1_B3
 L  slot_T1_A4
 L  slot_T2_A4
 L  slot_T1_B4
 L  slot_T2_B4
 L  seq_R01_R02_t4
 L  seq_R02_R08_t4
 L  seq_R02_R08_t5
 L  seq_R02_R08_t6
 L  seq_R03_R06_t3
 L  seq_R03_R06_t4
 L  seq_R03_R06_t5
 L  seq_R03_R06_t6
 L  seq_R04_R03_t4
 L  seq_R05_R01_t3
 L  seq_R05_R01_t4
 L  seq_R05_R01_t5
 L  seq_R06_R05_t3
 L  seq_R06_R05_t4
 L  seq_R06_R05_t5
 L  seq_R06_R05_t6
 L  seq_R07_R09_t7
 L  seq_R07_R09_t8
 L  seq_R07_R09_t9
 L  seq_R08_R07_t5
 L  seq_R09_R10_t7
 L  seq_R09_R10_t8
 L  seq_R09_R10_t9
 L  seq_R09_R10_t10
 L  cap_T2_B2
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R01_T1_A1  Obj       777.40598890313584
    x_R01_T1_A1  once_R01  1
    x_R01_T1_A1  slot_T1_A1  1
    x_R01_T1_A2  Obj       1577.5119778062717
    x_R01_T1_A2  once_R01  1
    x_R01_T1_A2  slot_T1_A2  1
    x_R01_T1_A2  seq_R01_R02_t4  1
    x_R01_T1_A2  seq_R05_R01_t3  -1
    x_R01_T1_A2  seq_R05_R01_t4  -1
    x_R01_T2_A2  Obj       1577.5119778062717
    x_R01_T2_A2  once_R01  1
    x_R01_T2_A2  slot_T2_A2  1
    x_R01_T2_A2  seq_R01_R02_t4  1
    x_R01_T2_A2  seq_R05_R01_t3  -1
    x_R01_T2_A2  seq_R05_R01_t4  -1
    x_R02_T1_A1  Obj       777.40598890313584
    x_R02_T1_A1  once_R02  1
    x_R02_T1_A1  slot_T1_A1  1
    x_R02_T1_B1  Obj       1177.4589833547038
    x_R02_T1_B1  once_R02  1
    x_R02_T1_B1  slot_T1_B1  1
    x_R02_T1_A2  Obj       1577.5119778062717
    x_R02_T1_A2  once_R02  1
    x_R02_T1_A2  slot_T1_A2  1
    x_R02_T1_A2  seq_R01_R02_t4  -1
    x_R02_T1_A2  seq_R02_R08_t4  1
    x_R02_T2_A2  Obj       1577.5119778062717
    x_R02_T2_A2  once_R02  1
    x_R02_T2_A2  slot_T2_A2  1
    x_R02_T2_A2  seq_R01_R02_t4  -1
    x_R02_T2_A2  seq_R02_R08_t4  1
    x_R02_T1_B2  Obj       1977.5649722578396
    x_R02_T1_B2  once_R02  1
    x_R02_T1_B2  slot_T1_B2  1
    x_R02_T1_B2  seq_R01_R02_t4  -1
    x_R02_T1_B2  seq_R02_R08_t4  1
    x_R02_T1_B2  seq_R02_R08_t5  1
    x_R02_T2_B2  Obj       1977.5649722578396
    x_R02_T2_B2  once_R02  1
    x_R02_T2_B2  slot_T2_B2  1
    x_R02_T2_B2  seq_R01_R02_t4  -1
    x_R02_T2_B2  seq_R02_R08_t4  1
    x_R02_T2_B2  seq_R02_R08_t5  1
    x_R02_T1_A3  Obj       2377.6179667094079
    x_R02_T1_A3  once_R02  1
    x_R02_T1_A3  slot_T1_A3  1
    x_R02_T1_A3  seq_R01_R02_t4  -1
    x_R02_T1_A3  seq_R02_R08_t4  1
    x_R02_T1_A3  seq_R02_R08_t5  1
    x_R02_T1_A3  seq_R02_R08_t6  1
    x_R02_T2_A3  Obj       2377.6179667094079
    x_R02_T2_A3  once_R02  1
    x_R02_T2_A3  slot_T2_A3  1
    x_R02_T2_A3  seq_R01_R02_t4  -1
    x_R02_T2_A3  seq_R02_R08_t4  1
    x_R02_T2_A3  seq_R02_R08_t5  1
    x_R02_T2_A3  seq_R02_R08_t6  1
    x_R03_T1_A1  Obj       790.00598890313586
    x_R03_T1_A1  once_R03  1
    x_R03_T1_A1  slot_T1_A1  1
    x_R03_T1_B1  Obj       1190.058983354704
    x_R03_T1_B1  once_R03  1
    x_R03_T1_B1  slot_T1_B1  1
    x_R03_T1_B1  seq_R03_R06_t3  1
    x_R03_T2_B1  Obj       1190.058983354704
    x_R03_T2_B1  once_R03  1
    x_R03_T2_B1  slot_T2_B1  1
    x_R03_T2_B1  seq_R03_R06_t3  1
    x_R03_T1_A2  Obj       1590.1119778062719
    x_R03_T1_A2  once_R03  1
    x_R03_T1_A2  slot_T1_A2  1
    x_R03_T1_A2  seq_R03_R06_t3  1
    x_R03_T1_A2  seq_R03_R06_t4  1
    x_R03_T1_A2  seq_R04_R03_t4  -1
    x_R03_T2_A2  Obj       1590.1119778062719
    x_R03_T2_A2  once_R03  1
    x_R03_T2_A2  slot_T2_A2  1
    x_R03_T2_A2  seq_R03_R06_t3  1
    x_R03_T2_A2  seq_R03_R06_t4  1
    x_R03_T2_A2  seq_R04_R03_t4  -1
    x_R03_T1_B2  Obj       1990.1649722578397
    x_R03_T1_B2  once_R03  1
    x_R03_T1_B2  slot_T1_B2  1
    x_R03_T1_B2  seq_R03_R06_t3  1
    x_R03_T1_B2  seq_R03_R06_t4  1
    x_R03_T1_B2  seq_R03_R06_t5  1
    x_R03_T1_B2  seq_R04_R03_t4  -1
    x_R03_T2_B2  Obj       1990.1649722578397
    x_R03_T2_B2  once_R03  1
    x_R03_T2_B2  slot_T2_B2  1
    x_R03_T2_B2  seq_R03_R06_t3  1
    x_R03_T2_B2  seq_R03_R06_t4  1
    x_R03_T2_B2  seq_R03_R06_t5  1
    x_R03_T2_B2  seq_R04_R03_t4  -1
    x_R03_T2_B2  cap_T2_B2  1
    x_R03_T1_A3  Obj       2390.2179667094078
    x_R03_T1_A3  once_R03  1
    x_R03_T1_A3  slot_T1_A3  1
    x_R03_T1_A3  seq_R03_R06_t3  1
    x_R03_T1_A3  seq_R03_R06_t4  1
    x_R03_T1_A3  seq_R03_R06_t5  1
    x_R03_T1_A3  seq_R03_R06_t6  1
    x_R03_T1_A3  seq_R04_R03_t4  -1
    x_R04_T1_A1  Obj       790.00598890313586
    x_R04_T1_A1  once_R04  1
    x_R04_T1_A1  slot_T1_A1  1
    x_R04_T1_A2  Obj       1590.1119778062719
    x_R04_T1_A2  once_R04  1
    x_R04_T1_A2  slot_T1_A2  1
    x_R04_T1_A2  seq_R04_R03_t4  1
    x_R04_T2_A2  Obj       1590.1119778062719
    x_R04_T2_A2  once_R04  1
    x_R04_T2_A2  slot_T2_A2  1
    x_R04_T2_A2  seq_R04_R03_t4  1
    x_R05_T1_A1  Obj       790.00598890313586
    x_R05_T1_A1  once_R05  1
    x_R05_T1_A1  slot_T1_A1  1
    x_R05_T1_B1  Obj       1190.058983354704
    x_R05_T1_B1  once_R05  1
    x_R05_T1_B1  slot_T1_B1  1
    x_R05_T1_B1  seq_R05_R01_t3  1
    x_R05_T1_B1  seq_R06_R05_t3  -1
    x_R05_T2_B1  Obj       1190.058983354704
    x_R05_T2_B1  once_R05  1
    x_R05_T2_B1  slot_T2_B1  1
    x_R05_T2_B1  seq_R05_R01_t3  1
    x_R05_T2_B1  seq_R06_R05_t3  -1
    x_R05_T1_A2  Obj       1590.1119778062719
    x_R05_T1_A2  once_R05  1
    x_R05_T1_A2  slot_T1_A2  1
    x_R05_T1_A2  seq_R05_R01_t3  1
    x_R05_T1_A2  seq_R05_R01_t4  1
    x_R05_T1_A2  seq_R06_R05_t3  -1
    x_R05_T1_A2  seq_R06_R05_t4  -1
    x_R05_T2_A2  Obj       1590.1119778062719
    x_R05_T2_A2  once_R05  1
    x_R05_T2_A2  slot_T2_A2  1
    x_R05_T2_A2  seq_R05_R01_t3  1
    x_R05_T2_A2  seq_R05_R01_t4  1
    x_R05_T2_A2  seq_R06_R05_t3  -1
    x_R05_T2_A2  seq_R06_R05_t4  -1
    x_R05_T1_B2  Obj       1990.1649722578397
    x_R05_T1_B2  once_R05  1
    x_R05_T1_B2  slot_T1_B2  1
    x_R05_T1_B2  seq_R05_R01_t3  1
    x_R05_T1_B2  seq_R05_R01_t4  1
    x_R05_T1_B2  seq_R05_R01_t5  1
    x_R05_T1_B2  seq_R06_R05_t3  -1
    x_R05_T1_B2  seq_R06_R05_t4  -1
    x_R05_T1_B2  seq_R06_R05_t5  -1
    x_R05_T2_B2  Obj       1990.1649722578397
    x_R05_T2_B2  once_R05  1
    x_R05_T2_B2  slot_T2_B2  1
    x_R05_T2_B2  seq_R05_R01_t3  1
    x_R05_T2_B2  seq_R05_R01_t4  1
    x_R05_T2_B2  seq_R05_R01_t5  1
    x_R05_T2_B2  seq_R06_R05_t3  -1
    x_R05_T2_B2  seq_R06_R05_t4  -1
    x_R05_T2_B2  seq_R06_R05_t5  -1
    x_R05_T2_B2  cap_T2_B2  1
    x_R06_T1_A1  Obj       790.00598890313586
    x_R06_T1_A1  once_R06  1
    x_R06_T1_A1  slot_T1_A1  1
    x_R06_T1_B1  Obj       1190.058983354704
    x_R06_T1_B1  once_R06  1
    x_R06_T1_B1  slot_T1_B1  1
    x_R06_T1_B1  seq_R03_R06_t3  -1
    x_R06_T1_B1  seq_R06_R05_t3  1
    x_R06_T2_B1  Obj       1190.058983354704
    x_R06_T2_B1  once_R06  1
    x_R06_T2_B1  slot_T2_B1  1
    x_R06_T2_B1  seq_R03_R06_t3  -1
    x_R06_T2_B1  seq_R06_R05_t3  1
    x_R06_T1_A2  Obj       1590.1119778062719
    x_R06_T1_A2  once_R06  1
    x_R06_T1_A2  slot_T1_A2  1
    x_R06_T1_A2  seq_R03_R06_t3  -1
    x_R06_T1_A2  seq_R03_R06_t4  -1
    x_R06_T1_A2  seq_R06_R05_t3  1
    x_R06_T1_A2  seq_R06_R05_t4  1
    x_R06_T2_A2  Obj       1590.1119778062719
    x_R06_T2_A2  once_R06  1
    x_R06_T2_A2  slot_T2_A2  1
    x_R06_T2_A2  seq_R03_R06_t3  -1
    x_R06_T2_A2  seq_R03_R06_t4  -1
    x_R06_T2_A2  seq_R06_R05_t3  1
    x_R06_T2_A2  seq_R06_R05_t4  1
    x_R06_T1_B2  Obj       1990.1649722578397
    x_R06_T1_B2  once_R06  1
    x_R06_T1_B2  slot_T1_B2  1
    x_R06_T1_B2  seq_R03_R06_t3  -1
    x_R06_T1_B2  seq_R03_R06_t4  -1
    x_R06_T1_B2  seq_R03_R06_t5  -1
    x_R06_T1_B2  seq_R06_R05_t3  1
    x_R06_T1_B2  seq_R06_R05_t4  1
    x_R06_T1_B2  seq_R06_R05_t5  1
    x_R06_T2_B2  Obj       1990.1649722578397
    x_R06_T2_B2  once_R06  1
    x_R06_T2_B2  slot_T2_B2  1
    x_R06_T2_B2  seq_R03_R06_t3  -1
    x_R06_T2_B2  seq_R03_R06_t4  -1
    x_R06_T2_B2  seq_R03_R06_t5  -1
    x_R06_T2_B2  seq_R06_R05_t3  1
    x_R06_T2_B2  seq_R06_R05_t4  1
    x_R06_T2_B2  seq_R06_R05_t5  1
    x_R06_T2_B2  cap_T2_B2  1
    x_R06_T1_A3  Obj       2390.2179667094078
    x_R06_T1_A3  once_R06  1
    x_R06_T1_A3  slot_T1_A3  1
    x_R06_T1_A3  seq_R03_R06_t3  -1
    x_R06_T1_A3  seq_R03_R06_t4  -1
    x_R06_T1_A3  seq_R03_R06_t5  -1
    x_R06_T1_A3  seq_R03_R06_t6  -1
    x_R06_T1_A3  seq_R06_R05_t3  1
    x_R06_T1_A3  seq_R06_R05_t4  1
    x_R06_T1_A3  seq_R06_R05_t5  1
    x_R06_T1_A3  seq_R06_R05_t6  1
    x_R06_T2_A3  Obj       2390.2179667094078
    x_R06_T2_A3  once_R06  1
    x_R06_T2_A3  slot_T2_A3  1
    x_R06_T2_A3  seq_R03_R06_t3  -1
    x_R06_T2_A3  seq_R03_R06_t4  -1
    x_R06_T2_A3  seq_R03_R06_t5  -1
    x_R06_T2_A3  seq_R03_R06_t6  -1
    x_R06_T2_A3  seq_R06_R05_t3  1
    x_R06_T2_A3  seq_R06_R05_t4  1
    x_R06_T2_A3  seq_R06_R05_t5  1
    x_R06_T2_A3  seq_R06_R05_t6  1
    x_R07_T2_B1  Obj       826.65898335470388
    x_R07_T2_B1  once_R07  1
    x_R07_T2_B1  slot_T2_B1  1
    x_R07_T1_B2  Obj       1626.7649722578396
    x_R07_T1_B2  once_R07  1
    x_R07_T1_B2  slot_T1_B2  1
    x_R07_T1_B2  seq_R08_R07_t5  -1
    x_R07_T2_B2  Obj       1626.7649722578396
    x_R07_T2_B2  once_R07  1
    x_R07_T2_B2  slot_T2_B2  1
    x_R07_T2_B2  seq_R08_R07_t5  -1
    x_R07_T2_B2  cap_T2_B2  1
    x_R07_T1_A3  Obj       2026.8179667094078
    x_R07_T1_A3  once_R07  1
    x_R07_T1_A3  slot_T1_A3  1
    x_R07_T1_A3  seq_R08_R07_t5  -1
    x_R07_T2_A3  Obj       2026.8179667094078
    x_R07_T2_A3  once_R07  1
    x_R07_T2_A3  slot_T2_A3  1
    x_R07_T2_A3  seq_R08_R07_t5  -1
    x_R07_T1_B3  Obj       2426.8709611609756
    x_R07_T1_B3  once_R07  1
    x_R07_T1_B3  slot_T1_B3  1
    x_R07_T1_B3  seq_R07_R09_t7  1
    x_R07_T1_B3  seq_R08_R07_t5  -1
    x_R07_T2_B3  Obj       2426.8709611609756
    x_R07_T2_B3  once_R07  1
    x_R07_T2_B3  seq_R07_R09_t7  1
    x_R07_T2_B3  seq_R08_R07_t5  -1
    x_R07_T2_B3  cap_T2_B2  1
    x_R07_T1_A4  Obj       2826.9239556125435
    x_R07_T1_A4  once_R07  1
    x_R07_T1_A4  slot_T1_A4  1
    x_R07_T1_A4  seq_R07_R09_t7  1
    x_R07_T1_A4  seq_R07_R09_t8  1
    x_R07_T1_A4  seq_R08_R07_t5  -1
    x_R07_T2_A4  Obj       2826.9239556125435
    x_R07_T2_A4  once_R07  1
    x_R07_T2_A4  slot_T2_A4  1
    x_R07_T2_A4  seq_R07_R09_t7  1
    x_R07_T2_A4  seq_R07_R09_t8  1
    x_R07_T2_A4  seq_R08_R07_t5  -1
    x_R07_T1_B4  Obj       3226.9769500641114
    x_R07_T1_B4  once_R07  1
    x_R07_T1_B4  slot_T1_B4  1
    x_R07_T1_B4  seq_R07_R09_t7  1
    x_R07_T1_B4  seq_R07_R09_t8  1
    x_R07_T1_B4  seq_R07_R09_t9  1
    x_R07_T1_B4  seq_R08_R07_t5  -1
    x_R07_T2_B4  Obj       3226.9769500641114
    x_R07_T2_B4  once_R07  1
    x_R07_T2_B4  slot_T2_B4  1
    x_R07_T2_B4  seq_R07_R09_t7  1
    x_R07_T2_B4  seq_R07_R09_t8  1
    x_R07_T2_B4  seq_R07_R09_t9  1
    x_R07_T2_B4  seq_R08_R07_t5  -1
    x_R07_T2_B4  cap_T2_B2  1
    x_R08_T1_B1  Obj       826.65898335470388
    x_R08_T1_B1  once_R08  1
    x_R08_T1_B1  slot_T1_B1  1
    x_R08_T2_B1  Obj       826.65898335470388
    x_R08_T2_B1  once_R08  1
    x_R08_T2_B1  slot_T2_B1  1
    x_R08_T1_B2  Obj       1626.7649722578396
    x_R08_T1_B2  once_R08  1
    x_R08_T1_B2  slot_T1_B2  1
    x_R08_T1_B2  seq_R02_R08_t4  -1
    x_R08_T1_B2  seq_R02_R08_t5  -1
    x_R08_T1_B2  seq_R08_R07_t5  1
    x_R08_T2_B2  Obj       1626.7649722578396
    x_R08_T2_B2  once_R08  1
    x_R08_T2_B2  slot_T2_B2  1
    x_R08_T2_B2  seq_R02_R08_t4  -1
    x_R08_T2_B2  seq_R02_R08_t5  -1
    x_R08_T2_B2  seq_R08_R07_t5  1
    x_R08_T2_B2  cap_T2_B2  1
    x_R09_T1_A3  Obj       618.81796670940776
    x_R09_T1_A3  once_R09  1
    x_R09_T1_A3  slot_T1_A3  1
    x_R09_T1_B3  Obj       1018.8709611609756
    x_R09_T1_B3  once_R09  1
    x_R09_T1_B3  slot_T1_B3  1
    x_R09_T1_B3  seq_R07_R09_t7  -1
    x_R09_T1_B3  seq_R09_R10_t7  1
    x_R09_T1_A4  Obj       1418.9239556125435
    x_R09_T1_A4  once_R09  1
    x_R09_T1_A4  slot_T1_A4  1
    x_R09_T1_A4  seq_R07_R09_t7  -1
    x_R09_T1_A4  seq_R07_R09_t8  -1
    x_R09_T1_A4  seq_R09_R10_t7  1
    x_R09_T1_A4  seq_R09_R10_t8  1
    x_R09_T2_A4  Obj       1418.9239556125435
    x_R09_T2_A4  once_R09  1
    x_R09_T2_A4  slot_T2_A4  1
    x_R09_T2_A4  seq_R07_R09_t7  -1
    x_R09_T2_A4  seq_R07_R09_t8  -1
    x_R09_T2_A4  seq_R09_R10_t7  1
    x_R09_T2_A4  seq_R09_R10_t8  1
    x_R09_T1_B4  Obj       1818.9769500641114
    x_R09_T1_B4  once_R09  1
    x_R09_T1_B4  slot_T1_B4  1
    x_R09_T1_B4  seq_R07_R09_t7  -1
    x_R09_T1_B4  seq_R07_R09_t8  -1
    x_R09_T1_B4  seq_R07_R09_t9  -1
    x_R09_T1_B4  seq_R09_R10_t7  1
    x_R09_T1_B4  seq_R09_R10_t8  1
    x_R09_T1_B4  seq_R09_R10_t9  1
    x_R09_T2_B4  Obj       1818.9769500641114
    x_R09_T2_B4  once_R09  1
    x_R09_T2_B4  slot_T2_B4  1
    x_R09_T2_B4  seq_R07_R09_t7  -1
    x_R09_T2_B4  seq_R07_R09_t8  -1
    x_R09_T2_B4  seq_R07_R09_t9  -1
    x_R09_T2_B4  seq_R09_R10_t7  1
    x_R09_T2_B4  seq_R09_R10_t8  1
    x_R09_T2_B4  seq_R09_R10_t9  1
    x_R09_T1_A5  Obj       2219.0299445156793
    x_R09_T1_A5  once_R09  1
    x_R09_T1_A5  seq_R07_R09_t7  -1
    x_R09_T1_A5  seq_R07_R09_t8  -1
    x_R09_T1_A5  seq_R07_R09_t9  -1
    x_R09_T1_A5  seq_R09_R10_t7  1
    x_R09_T1_A5  seq_R09_R10_t8  1
    x_R09_T1_A5  seq_R09_R10_t9  1
    x_R09_T1_A5  seq_R09_R10_t10  1
    x_R09_T2_A5  Obj       2219.0299445156793
    x_R09_T2_A5  once_R09  1
    x_R09_T2_A5  seq_R07_R09_t7  -1
    x_R09_T2_A5  seq_R07_R09_t8  -1
    x_R09_T2_A5  seq_R07_R09_t9  -1
    x_R09_T2_A5  seq_R09_R10_t7  1
    x_R09_T2_A5  seq_R09_R10_t8  1
    x_R09_T2_A5  seq_R09_R10_t9  1
    x_R09_T2_A5  seq_R09_R10_t10  1
    x_R10_T1_A3  Obj       618.81796670940776
    x_R10_T1_A3  once_R10  1
    x_R10_T1_A3  slot_T1_A3  1
    x_R10_T1_A4  Obj       1418.9239556125435
    x_R10_T1_A4  once_R10  1
    x_R10_T1_A4  slot_T1_A4  1
    x_R10_T1_A4  seq_R09_R10_t7  -1
    x_R10_T1_A4  seq_R09_R10_t8  -1
    x_R10_T2_A4  Obj       1418.9239556125435
    x_R10_T2_A4  once_R10  1
    x_R10_T2_A4  slot_T2_A4  1
    x_R10_T2_A4  seq_R09_R10_t7  -1
    x_R10_T2_A4  seq_R09_R10_t8  -1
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
    RHS_V     slot_T1_A1  1
    RHS_V     slot_T1_B1  1
    RHS_V     slot_T2_B1  1
    RHS_V     slot_T1_A2  1
    RHS_V     slot_T2_A2  1
    RHS_V     slot_T1_B2  1
    RHS_V     slot_T2_B2  1
    RHS_V     slot_T1_A3  1
    RHS_V     slot_T2_A3  1
    RHS_V     slot_T1_B3  1
    RHS_V     slot_T1_A4  1
    RHS_V     slot_T2_A4  1
    RHS_V     slot_T1_B4  1
    RHS_V     slot_T2_B4  1
    RHS_V     cap_T2_B2  2
BOUNDS
 BV BOUND     x_R01_T1_A1
 BV BOUND     x_R01_T1_A2
 BV BOUND     x_R01_T2_A2
 BV BOUND     x_R02_T1_A1
 BV BOUND     x_R02_T1_B1
 BV BOUND     x_R02_T1_A2
 BV BOUND     x_R02_T2_A2
 BV BOUND     x_R02_T1_B2
 BV BOUND     x_R02_T2_B2
 BV BOUND     x_R02_T1_A3
 BV BOUND     x_R02_T2_A3
 BV BOUND     x_R03_T1_A1
 BV BOUND     x_R03_T1_B1
 BV BOUND     x_R03_T2_B1
 BV BOUND     x_R03_T1_A2
 BV BOUND     x_R03_T2_A2
 BV BOUND     x_R03_T1_B2
 BV BOUND     x_R03_T2_B2
 BV BOUND     x_R03_T1_A3
 BV BOUND     x_R04_T1_A1
 BV BOUND     x_R04_T1_A2
 BV BOUND     x_R04_T2_A2
 BV BOUND     x_R05_T1_A1
 BV BOUND     x_R05_T1_B1
 BV BOUND     x_R05_T2_B1
 BV BOUND     x_R05_T1_A2
 BV BOUND     x_R05_T2_A2
 BV BOUND     x_R05_T1_B2
 BV BOUND     x_R05_T2_B2
 BV BOUND     x_R06_T1_A1
 BV BOUND     x_R06_T1_B1
 BV BOUND     x_R06_T2_B1
 BV BOUND     x_R06_T1_A2
 BV BOUND     x_R06_T2_A2
 BV BOUND     x_R06_T1_B2
 BV BOUND     x_R06_T2_B2
 BV BOUND     x_R06_T1_A3
 BV BOUND     x_R06_T2_A3
 BV BOUND     x_R07_T2_B1
 BV BOUND     x_R07_T1_B2
 BV BOUND     x_R07_T2_B2
 BV BOUND     x_R07_T1_A3
 BV BOUND     x_R07_T2_A3
 BV BOUND     x_R07_T1_B3
 BV BOUND     x_R07_T2_B3
 BV BOUND     x_R07_T1_A4
 BV BOUND     x_R07_T2_A4
 BV BOUND     x_R07_T1_B4
 BV BOUND     x_R07_T2_B4
 BV BOUND     x_R08_T1_B1
 BV BOUND     x_R08_T2_B1
 BV BOUND     x_R08_T1_B2
 BV BOUND     x_R08_T2_B2
 BV BOUND     x_R09_T1_A3
 BV BOUND     x_R09_T1_B3
 BV BOUND     x_R09_T1_A4
 BV BOUND     x_R09_T2_A4
 BV BOUND     x_R09_T1_B4
 BV BOUND     x_R09_T2_B4
 BV BOUND     x_R09_T1_A5
 BV BOUND     x_R09_T2_A5
 BV BOUND     x_R10_T1_A3
 BV BOUND     x_R10_T1_A4
 BV BOUND     x_R10_T2_A4
ENDATA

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
 L  slot_T1_B5
 L  slot_T1_A6
 L  slot_T1_B6
 L  slot_T1_B7
 L  seq_R01_R04_t5
 L  seq_R01_R04_t6
 L  seq_R02_R01_t5
 L  seq_R02_R01_t6
 L  seq_R02_R01_t7
 L  seq_R03_R02_t5
 L  seq_R03_R02_t6
 L  seq_R04_R07_t5
 L  seq_R04_R07_t6
 L  seq_R05_R06_t5
 L  seq_R05_R06_t6
 L  seq_R05_R06_t7
 L  seq_R05_R06_t8
 L  seq_R06_R09_t8
 L  seq_R06_R09_t9
 L  seq_R06_R09_t10
 L  seq_R07_R05_t5
 L  seq_R07_R05_t6
 L  seq_R07_R05_t7
 L  seq_R07_R05_t8
 L  seq_R08_R10_t8
 L  seq_R08_R10_t9
 L  seq_R08_R10_t10
 L  seq_R08_R10_t11
 L  seq_R09_R08_t8
 L  seq_R09_R08_t9
 L  seq_R09_R08_t10
 L  seq_R09_R08_t11
 L  seq_R09_R08_t12
 L  seq_R10_R11_t8
 L  seq_R10_R11_t9
 L  seq_R10_R11_t10
 L  seq_R10_R11_t11
 L  seq_R10_R11_t12
 L  seq_R10_R11_t13
 L  seq_R11_R12_t14
 L  seq_R11_R12_t15
 L  cap_T1_A3
 L  cap_T1_B4
 L  cap_T1_B5
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R01_T1_A2  Obj       1309.8119778062719
    x_R01_T1_A2  once_R01  1
    x_R01_T1_A2  slot_T1_A2  1
    x_R01_T1_B2  Obj       1709.8649722578398
    x_R01_T1_B2  once_R01  1
    x_R01_T1_B2  slot_T1_B2  1
    x_R01_T1_B2  seq_R01_R04_t5  1
    x_R01_T1_B2  seq_R02_R01_t5  -1
    x_R01_T1_A3  Obj       2109.9179667094077
    x_R01_T1_A3  once_R01  1
    x_R01_T1_A3  slot_T1_A3  1
    x_R01_T1_A3  seq_R01_R04_t5  1
    x_R01_T1_A3  seq_R01_R04_t6  1
    x_R01_T1_A3  seq_R02_R01_t5  -1
    x_R01_T1_A3  seq_R02_R01_t6  -1
    x_R01_T1_A3  cap_T1_A3  1
    x_R02_T1_A2  Obj       1309.8119778062719
    x_R02_T1_A2  once_R02  1
    x_R02_T1_A2  slot_T1_A2  1
    x_R02_T1_B2  Obj       1709.8649722578398
    x_R02_T1_B2  once_R02  1
    x_R02_T1_B2  slot_T1_B2  1
    x_R02_T1_B2  seq_R02_R01_t5  1
    x_R02_T1_B2  seq_R03_R02_t5  -1
    x_R02_T1_A3  Obj       2109.9179667094077
    x_R02_T1_A3  once_R02  1
    x_R02_T1_A3  slot_T1_A3  1
    x_R02_T1_A3  seq_R02_R01_t5  1
    x_R02_T1_A3  seq_R02_R01_t6  1
    x_R02_T1_A3  seq_R03_R02_t5  -1
    x_R02_T1_A3  seq_R03_R02_t6  -1
    x_R02_T1_A3  cap_T1_A3  1
    x_R02_T1_B3  Obj       2509.9709611609755
    x_R02_T1_B3  once_R02  1
    x_R02_T1_B3  slot_T1_B3  1
    x_R02_T1_B3  seq_R02_R01_t5  1
    x_R02_T1_B3  seq_R02_R01_t6  1
    x_R02_T1_B3  seq_R02_R01_t7  1
    x_R02_T1_B3  seq_R03_R02_t5  -1
    x_R02_T1_B3  seq_R03_R02_t6  -1
    x_R03_T1_B1  Obj       909.7589833547039
    x_R03_T1_B1  once_R03  1
    x_R03_T1_A2  Obj       1309.8119778062719
    x_R03_T1_A2  once_R03  1
    x_R03_T1_A2  slot_T1_A2  1
    x_R03_T1_B2  Obj       1709.8649722578398
    x_R03_T1_B2  once_R03  1
    x_R03_T1_B2  slot_T1_B2  1
    x_R03_T1_B2  seq_R03_R02_t5  1
    x_R03_T1_A3  Obj       2109.9179667094077
    x_R03_T1_A3  once_R03  1
    x_R03_T1_A3  slot_T1_A3  1
    x_R03_T1_A3  seq_R03_R02_t5  1
    x_R03_T1_A3  seq_R03_R02_t6  1
    x_R03_T1_A3  cap_T1_A3  1
    x_R04_T1_A2  Obj       1589.3119778062717
    x_R04_T1_A2  once_R04  1
    x_R04_T1_A2  slot_T1_A2  1
    x_R04_T1_B2  Obj       1989.3649722578396
    x_R04_T1_B2  once_R04  1
    x_R04_T1_B2  slot_T1_B2  1
    x_R04_T1_B2  seq_R01_R04_t5  -1
    x_R04_T1_B2  seq_R04_R07_t5  1
    x_R04_T1_A3  Obj       2389.4179667094077
    x_R04_T1_A3  once_R04  1
    x_R04_T1_A3  slot_T1_A3  1
    x_R04_T1_A3  seq_R01_R04_t5  -1
    x_R04_T1_A3  seq_R01_R04_t6  -1
    x_R04_T1_A3  seq_R04_R07_t5  1
    x_R04_T1_A3  seq_R04_R07_t6  1
    x_R05_T1_A2  Obj       1589.3119778062717
    x_R05_T1_A2  once_R05  1
    x_R05_T1_A2  slot_T1_A2  1
    x_R05_T1_B2  Obj       1989.3649722578396
    x_R05_T1_B2  once_R05  1
    x_R05_T1_B2  slot_T1_B2  1
    x_R05_T1_B2  seq_R05_R06_t5  1
    x_R05_T1_B2  seq_R07_R05_t5  -1
    x_R05_T1_A3  Obj       2389.4179667094077
    x_R05_T1_A3  once_R05  1
    x_R05_T1_A3  slot_T1_A3  1
    x_R05_T1_A3  seq_R05_R06_t5  1
    x_R05_T1_A3  seq_R05_R06_t6  1
    x_R05_T1_A3  seq_R07_R05_t5  -1
    x_R05_T1_A3  seq_R07_R05_t6  -1
    x_R05_T1_B3  Obj       2789.4709611609755
    x_R05_T1_B3  once_R05  1
    x_R05_T1_B3  slot_T1_B3  1
    x_R05_T1_B3  seq_R05_R06_t5  1
    x_R05_T1_B3  seq_R05_R06_t6  1
    x_R05_T1_B3  seq_R05_R06_t7  1
    x_R05_T1_B3  seq_R07_R05_t5  -1
    x_R05_T1_B3  seq_R07_R05_t6  -1
    x_R05_T1_B3  seq_R07_R05_t7  -1
    x_R05_T1_A4  Obj       3189.5239556125434
    x_R05_T1_A4  once_R05  1
    x_R05_T1_A4  slot_T1_A4  1
    x_R05_T1_A4  seq_R05_R06_t5  1
    x_R05_T1_A4  seq_R05_R06_t6  1
    x_R05_T1_A4  seq_R05_R06_t7  1
    x_R05_T1_A4  seq_R05_R06_t8  1
    x_R05_T1_A4  seq_R07_R05_t5  -1
    x_R05_T1_A4  seq_R07_R05_t6  -1
    x_R05_T1_A4  seq_R07_R05_t7  -1
    x_R05_T1_A4  seq_R07_R05_t8  -1
    x_R06_T1_A2  Obj       1589.3119778062717
    x_R06_T1_A2  once_R06  1
    x_R06_T1_A2  slot_T1_A2  1
    x_R06_T1_B2  Obj       1989.3649722578396
    x_R06_T1_B2  once_R06  1
    x_R06_T1_B2  slot_T1_B2  1
    x_R06_T1_B2  seq_R05_R06_t5  -1
    x_R06_T1_A3  Obj       2389.4179667094077
    x_R06_T1_A3  once_R06  1
    x_R06_T1_A3  slot_T1_A3  1
    x_R06_T1_A3  seq_R05_R06_t5  -1
    x_R06_T1_A3  seq_R05_R06_t6  -1
    x_R06_T1_A3  cap_T1_A3  1
    x_R06_T1_B3  Obj       2789.4709611609755
    x_R06_T1_B3  once_R06  1
    x_R06_T1_B3  slot_T1_B3  1
    x_R06_T1_B3  seq_R05_R06_t5  -1
    x_R06_T1_B3  seq_R05_R06_t6  -1
    x_R06_T1_B3  seq_R05_R06_t7  -1
    x_R06_T1_A4  Obj       3189.5239556125434
    x_R06_T1_A4  once_R06  1
    x_R06_T1_A4  slot_T1_A4  1
    x_R06_T1_A4  seq_R05_R06_t5  -1
    x_R06_T1_A4  seq_R05_R06_t6  -1
    x_R06_T1_A4  seq_R05_R06_t7  -1
    x_R06_T1_A4  seq_R05_R06_t8  -1
    x_R06_T1_A4  seq_R06_R09_t8  1
    x_R06_T1_A4  cap_T1_A3  1
    x_R06_T1_B4  Obj       3589.5769500641113
    x_R06_T1_B4  once_R06  1
    x_R06_T1_B4  slot_T1_B4  1
    x_R06_T1_B4  seq_R05_R06_t5  -1
    x_R06_T1_B4  seq_R05_R06_t6  -1
    x_R06_T1_B4  seq_R05_R06_t7  -1
    x_R06_T1_B4  seq_R05_R06_t8  -1
    x_R06_T1_B4  seq_R06_R09_t8  1
    x_R06_T1_B4  seq_R06_R09_t9  1
    x_R06_T1_B4  cap_T1_B4  1
    x_R06_T1_A5  Obj       3989.6299445156792
    x_R06_T1_A5  once_R06  1
    x_R06_T1_A5  slot_T1_A5  1
    x_R06_T1_A5  seq_R05_R06_t5  -1
    x_R06_T1_A5  seq_R05_R06_t6  -1
    x_R06_T1_A5  seq_R05_R06_t7  -1
    x_R06_T1_A5  seq_R05_R06_t8  -1
    x_R06_T1_A5  seq_R06_R09_t8  1
    x_R06_T1_A5  seq_R06_R09_t9  1
    x_R06_T1_A5  seq_R06_R09_t10  1
    x_R06_T1_A5  cap_T1_A3  1
    x_R07_T1_A2  Obj       1589.3119778062717
    x_R07_T1_A2  once_R07  1
    x_R07_T1_A2  slot_T1_A2  1
    x_R07_T1_B2  Obj       1989.3649722578396
    x_R07_T1_B2  once_R07  1
    x_R07_T1_B2  slot_T1_B2  1
    x_R07_T1_B2  seq_R04_R07_t5  -1
    x_R07_T1_B2  seq_R07_R05_t5  1
    x_R07_T1_A3  Obj       2389.4179667094077
    x_R07_T1_A3  once_R07  1
    x_R07_T1_A3  slot_T1_A3  1
    x_R07_T1_A3  seq_R04_R07_t5  -1
    x_R07_T1_A3  seq_R04_R07_t6  -1
    x_R07_T1_A3  seq_R07_R05_t5  1
    x_R07_T1_A3  seq_R07_R05_t6  1
    x_R07_T1_B3  Obj       2789.4709611609755
    x_R07_T1_B3  once_R07  1
    x_R07_T1_B3  slot_T1_B3  1
    x_R07_T1_B3  seq_R04_R07_t5  -1
    x_R07_T1_B3  seq_R04_R07_t6  -1
    x_R07_T1_B3  seq_R07_R05_t5  1
    x_R07_T1_B3  seq_R07_R05_t6  1
    x_R07_T1_B3  seq_R07_R05_t7  1
    x_R07_T1_A4  Obj       3189.5239556125434
    x_R07_T1_A4  once_R07  1
    x_R07_T1_A4  slot_T1_A4  1
    x_R07_T1_A4  seq_R04_R07_t5  -1
    x_R07_T1_A4  seq_R04_R07_t6  -1
    x_R07_T1_A4  seq_R07_R05_t5  1
    x_R07_T1_A4  seq_R07_R05_t6  1
    x_R07_T1_A4  seq_R07_R05_t7  1
    x_R07_T1_A4  seq_R07_R05_t8  1
    x_R08_T1_B3  Obj       1033.1709611609756
    x_R08_T1_B3  once_R08  1
    x_R08_T1_B3  slot_T1_B3  1
    x_R08_T1_A4  Obj       1433.2239556125435
    x_R08_T1_A4  once_R08  1
    x_R08_T1_A4  slot_T1_A4  1
    x_R08_T1_A4  seq_R08_R10_t8  1
    x_R08_T1_A4  seq_R09_R08_t8  -1
    x_R08_T1_B4  Obj       1833.2769500641114
    x_R08_T1_B4  once_R08  1
    x_R08_T1_B4  slot_T1_B4  1
    x_R08_T1_B4  seq_R08_R10_t8  1
    x_R08_T1_B4  seq_R08_R10_t9  1
    x_R08_T1_B4  seq_R09_R08_t8  -1
    x_R08_T1_B4  seq_R09_R08_t9  -1
    x_R08_T1_B4  cap_T1_B4  1
    x_R08_T1_A5  Obj       2233.329944515679
    x_R08_T1_A5  once_R08  1
    x_R08_T1_A5  slot_T1_A5  1
    x_R08_T1_A5  seq_R08_R10_t8  1
    x_R08_T1_A5  seq_R08_R10_t9  1
    x_R08_T1_A5  seq_R08_R10_t10  1
    x_R08_T1_A5  seq_R09_R08_t8  -1
    x_R08_T1_A5  seq_R09_R08_t9  -1
    x_R08_T1_A5  seq_R09_R08_t10  -1
    x_R08_T1_B5  Obj       2633.3829389672474
    x_R08_T1_B5  once_R08  1
    x_R08_T1_B5  slot_T1_B5  1
    x_R08_T1_B5  seq_R08_R10_t8  1
    x_R08_T1_B5  seq_R08_R10_t9  1
    x_R08_T1_B5  seq_R08_R10_t10  1
    x_R08_T1_B5  seq_R08_R10_t11  1
    x_R08_T1_B5  seq_R09_R08_t8  -1
    x_R08_T1_B5  seq_R09_R08_t9  -1
    x_R08_T1_B5  seq_R09_R08_t10  -1
    x_R08_T1_B5  seq_R09_R08_t11  -1
    x_R08_T1_B5  cap_T1_B4  1
    x_R08_T1_B5  cap_T1_B5  1
    x_R09_T1_B3  Obj       1033.1709611609756
    x_R09_T1_B3  once_R09  1
    x_R09_T1_B3  slot_T1_B3  1
    x_R09_T1_A4  Obj       1433.2239556125435
    x_R09_T1_A4  once_R09  1
    x_R09_T1_A4  slot_T1_A4  1
    x_R09_T1_A4  seq_R06_R09_t8  -1
    x_R09_T1_A4  seq_R09_R08_t8  1
    x_R09_T1_B4  Obj       1833.2769500641114
    x_R09_T1_B4  once_R09  1
    x_R09_T1_B4  slot_T1_B4  1
    x_R09_T1_B4  seq_R06_R09_t8  -1
    x_R09_T1_B4  seq_R06_R09_t9  -1
    x_R09_T1_B4  seq_R09_R08_t8  1
    x_R09_T1_B4  seq_R09_R08_t9  1
    x_R09_T1_B4  cap_T1_B4  1
    x_R09_T1_A5  Obj       2233.329944515679
    x_R09_T1_A5  once_R09  1
    x_R09_T1_A5  slot_T1_A5  1
    x_R09_T1_A5  seq_R06_R09_t8  -1
    x_R09_T1_A5  seq_R06_R09_t9  -1
    x_R09_T1_A5  seq_R06_R09_t10  -1
    x_R09_T1_A5  seq_R09_R08_t8  1
    x_R09_T1_A5  seq_R09_R08_t9  1
    x_R09_T1_A5  seq_R09_R08_t10  1
    x_R09_T1_B5  Obj       2633.3829389672474
    x_R09_T1_B5  once_R09  1
    x_R09_T1_B5  slot_T1_B5  1
    x_R09_T1_B5  seq_R06_R09_t8  -1
    x_R09_T1_B5  seq_R06_R09_t9  -1
    x_R09_T1_B5  seq_R06_R09_t10  -1
    x_R09_T1_B5  seq_R09_R08_t8  1
    x_R09_T1_B5  seq_R09_R08_t9  1
    x_R09_T1_B5  seq_R09_R08_t10  1
    x_R09_T1_B5  seq_R09_R08_t11  1
    x_R09_T1_B5  cap_T1_B4  1
    x_R09_T1_B5  cap_T1_B5  1
    x_R09_T1_A6  Obj       3033.4359334188157
    x_R09_T1_A6  once_R09  1
    x_R09_T1_A6  slot_T1_A6  1
    x_R09_T1_A6  seq_R06_R09_t8  -1
    x_R09_T1_A6  seq_R06_R09_t9  -1
    x_R09_T1_A6  seq_R06_R09_t10  -1
    x_R09_T1_A6  seq_R09_R08_t8  1
    x_R09_T1_A6  seq_R09_R08_t9  1
    x_R09_T1_A6  seq_R09_R08_t10  1
    x_R09_T1_A6  seq_R09_R08_t11  1
    x_R09_T1_A6  seq_R09_R08_t12  1
    x_R10_T1_B3  Obj       1033.1709611609756
    x_R10_T1_B3  once_R10  1
    x_R10_T1_B3  slot_T1_B3  1
    x_R10_T1_A4  Obj       1433.2239556125435
    x_R10_T1_A4  once_R10  1
    x_R10_T1_A4  slot_T1_A4  1
    x_R10_T1_A4  seq_R08_R10_t8  -1
    x_R10_T1_A4  seq_R10_R11_t8  1
    x_R10_T1_B4  Obj       1833.2769500641114
    x_R10_T1_B4  once_R10  1
    x_R10_T1_B4  slot_T1_B4  1
    x_R10_T1_B4  seq_R08_R10_t8  -1
    x_R10_T1_B4  seq_R08_R10_t9  -1
    x_R10_T1_B4  seq_R10_R11_t8  1
    x_R10_T1_B4  seq_R10_R11_t9  1
    x_R10_T1_B4  cap_T1_B4  1
    x_R10_T1_A5  Obj       2233.329944515679
    x_R10_T1_A5  once_R10  1
    x_R10_T1_A5  slot_T1_A5  1
    x_R10_T1_A5  seq_R08_R10_t8  -1
    x_R10_T1_A5  seq_R08_R10_t9  -1
    x_R10_T1_A5  seq_R08_R10_t10  -1
    x_R10_T1_A5  seq_R10_R11_t8  1
    x_R10_T1_A5  seq_R10_R11_t9  1
    x_R10_T1_A5  seq_R10_R11_t10  1
    x_R10_T1_B5  Obj       2633.3829389672474
    x_R10_T1_B5  once_R10  1
    x_R10_T1_B5  slot_T1_B5  1
    x_R10_T1_B5  seq_R08_R10_t8  -1
    x_R10_T1_B5  seq_R08_R10_t9  -1
    x_R10_T1_B5  seq_R08_R10_t10  -1
    x_R10_T1_B5  seq_R08_R10_t11  -1
    x_R10_T1_B5  seq_R10_R11_t8  1
    x_R10_T1_B5  seq_R10_R11_t9  1
    x_R10_T1_B5  seq_R10_R11_t10  1
    x_R10_T1_B5  seq_R10_R11_t11  1
    x_R10_T1_B5  cap_T1_B4  1
    x_R10_T1_B5  cap_T1_B5  1
    x_R10_T1_A6  Obj       3033.4359334188157
    x_R10_T1_A6  once_R10  1
    x_R10_T1_A6  slot_T1_A6  1
    x_R10_T1_A6  seq_R08_R10_t8  -1
    x_R10_T1_A6  seq_R08_R10_t9  -1
    x_R10_T1_A6  seq_R08_R10_t10  -1
    x_R10_T1_A6  seq_R08_R10_t11  -1
    x_R10_T1_A6  seq_R10_R11_t8  1
    x_R10_T1_A6  seq_R10_R11_t9  1
    x_R10_T1_A6  seq_R10_R11_t10  1
    x_R10_T1_A6  seq_R10_R11_t11  1
    x_R10_T1_A6  seq_R10_R11_t12  1
    x_R10_T1_B6  Obj       3433.488927870384
    x_R10_T1_B6  once_R10  1
    x_R10_T1_B6  slot_T1_B6  1
    x_R10_T1_B6  seq_R08_R10_t8  -1
    x_R10_T1_B6  seq_R08_R10_t9  -1
    x_R10_T1_B6  seq_R08_R10_t10  -1
    x_R10_T1_B6  seq_R08_R10_t11  -1
    x_R10_T1_B6  seq_R10_R11_t8  1
    x_R10_T1_B6  seq_R10_R11_t9  1
    x_R10_T1_B6  seq_R10_R11_t10  1
    x_R10_T1_B6  seq_R10_R11_t11  1
    x_R10_T1_B6  seq_R10_R11_t12  1
    x_R10_T1_B6  seq_R10_R11_t13  1
    x_R10_T1_B6  cap_T1_B4  1
    x_R10_T1_B6  cap_T1_B5  1
    x_R11_T1_B3  Obj       1033.1709611609756
    x_R11_T1_B3  once_R11  1
    x_R11_T1_B3  slot_T1_B3  1
    x_R11_T1_A4  Obj       1433.2239556125435
    x_R11_T1_A4  once_R11  1
    x_R11_T1_A4  slot_T1_A4  1
    x_R11_T1_A4  seq_R10_R11_t8  -1
    x_R11_T1_B4  Obj       1833.2769500641114
    x_R11_T1_B4  once_R11  1
    x_R11_T1_B4  slot_T1_B4  1
    x_R11_T1_B4  seq_R10_R11_t8  -1
    x_R11_T1_B4  seq_R10_R11_t9  -1
    x_R11_T1_B4  cap_T1_B4  1
    x_R11_T1_A5  Obj       2233.329944515679
    x_R11_T1_A5  once_R11  1
    x_R11_T1_A5  slot_T1_A5  1
    x_R11_T1_A5  seq_R10_R11_t8  -1
    x_R11_T1_A5  seq_R10_R11_t9  -1
    x_R11_T1_A5  seq_R10_R11_t10  -1
    x_R11_T1_B5  Obj       2633.3829389672474
    x_R11_T1_B5  once_R11  1
    x_R11_T1_B5  slot_T1_B5  1
    x_R11_T1_B5  seq_R10_R11_t8  -1
    x_R11_T1_B5  seq_R10_R11_t9  -1
    x_R11_T1_B5  seq_R10_R11_t10  -1
    x_R11_T1_B5  seq_R10_R11_t11  -1
    x_R11_T1_B5  cap_T1_B4  1
    x_R11_T1_B5  cap_T1_B5  1
    x_R11_T1_A6  Obj       3033.4359334188157
    x_R11_T1_A6  once_R11  1
    x_R11_T1_A6  slot_T1_A6  1
    x_R11_T1_A6  seq_R10_R11_t8  -1
    x_R11_T1_A6  seq_R10_R11_t9  -1
    x_R11_T1_A6  seq_R10_R11_t10  -1
    x_R11_T1_A6  seq_R10_R11_t11  -1
    x_R11_T1_A6  seq_R10_R11_t12  -1
    x_R11_T1_B6  Obj       3433.488927870384
    x_R11_T1_B6  once_R11  1
    x_R11_T1_B6  slot_T1_B6  1
    x_R11_T1_B6  seq_R10_R11_t8  -1
    x_R11_T1_B6  seq_R10_R11_t9  -1
    x_R11_T1_B6  seq_R10_R11_t10  -1
    x_R11_T1_B6  seq_R10_R11_t11  -1
    x_R11_T1_B6  seq_R10_R11_t12  -1
    x_R11_T1_B6  seq_R10_R11_t13  -1
    x_R11_T1_B6  cap_T1_B4  1
    x_R11_T1_B6  cap_T1_B5  1
    x_R11_T1_A7  Obj       3833.5419223219515
    x_R11_T1_A7  once_R11  1
    x_R11_T1_A7  seq_R10_R11_t8  -1
    x_R11_T1_A7  seq_R10_R11_t9  -1
    x_R11_T1_A7  seq_R10_R11_t10  -1
    x_R11_T1_A7  seq_R10_R11_t11  -1
    x_R11_T1_A7  seq_R10_R11_t12  -1
    x_R11_T1_A7  seq_R10_R11_t13  -1
    x_R11_T1_A7  seq_R11_R12_t14  1
    x_R11_T1_B7  Obj       4233.5949167735198
    x_R11_T1_B7  once_R11  1
    x_R11_T1_B7  slot_T1_B7  1
    x_R11_T1_B7  seq_R10_R11_t8  -1
    x_R11_T1_B7  seq_R10_R11_t9  -1
    x_R11_T1_B7  seq_R10_R11_t10  -1
    x_R11_T1_B7  seq_R10_R11_t11  -1
    x_R11_T1_B7  seq_R10_R11_t12  -1
    x_R11_T1_B7  seq_R10_R11_t13  -1
    x_R11_T1_B7  seq_R11_R12_t14  1
    x_R11_T1_B7  seq_R11_R12_t15  1
    x_R11_T1_B7  cap_T1_B4  1
    x_R11_T1_B7  cap_T1_B5  1
    x_R12_T1_B6  Obj       1720.0889278703839
    x_R12_T1_B6  once_R12  1
    x_R12_T1_B6  slot_T1_B6  1
    x_R12_T1_B7  Obj       2520.1949167735197
    x_R12_T1_B7  once_R12  1
    x_R12_T1_B7  slot_T1_B7  1
    x_R12_T1_B7  seq_R11_R12_t14  -1
    x_R12_T1_B7  seq_R11_R12_t15  -1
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
    RHS_V     slot_T1_B5  1
    RHS_V     slot_T1_A6  1
    RHS_V     slot_T1_B6  1
    RHS_V     slot_T1_B7  1
    RHS_V     cap_T1_A3  2
    RHS_V     cap_T1_B4  2
    RHS_V     cap_T1_B5  2
BOUNDS
 BV BOUND     x_R01_T1_A2
 BV BOUND     x_R01_T1_B2
 BV BOUND     x_R01_T1_A3
 BV BOUND     x_R02_T1_A2
 BV BOUND     x_R02_T1_B2
 BV BOUND     x_R02_T1_A3
 BV BOUND     x_R02_T1_B3
 BV BOUND     x_R03_T1_B1
 BV BOUND     x_R03_T1_A2
 BV BOUND     x_R03_T1_B2
 BV BOUND     x_R03_T1_A3
 BV BOUND     x_R04_T1_A2
 BV BOUND     x_R04_T1_B2
 BV BOUND     x_R04_T1_A3
 BV BOUND     x_R05_T1_A2
 BV BOUND     x_R05_T1_B2
 BV BOUND     x_R05_T1_A3
 BV BOUND     x_R05_T1_B3
 BV BOUND     x_R05_T1_A4
 BV BOUND     x_R06_T1_A2
 BV BOUND     x_R06_T1_B2
 BV BOUND     x_R06_T1_A3
 BV BOUND     x_R06_T1_B3
 BV BOUND     x_R06_T1_A4
 BV BOUND     x_R06_T1_B4
 BV BOUND     x_R06_T1_A5
 BV BOUND     x_R07_T1_A2
 BV BOUND     x_R07_T1_B2
 BV BOUND     x_R07_T1_A3
 BV BOUND     x_R07_T1_B3
 BV BOUND     x_R07_T1_A4
 BV BOUND     x_R08_T1_B3
 BV BOUND     x_R08_T1_A4
 BV BOUND     x_R08_T1_B4
 BV BOUND     x_R08_T1_A5
 BV BOUND     x_R08_T1_B5
 BV BOUND     x_R09_T1_B3
 BV BOUND     x_R09_T1_A4
 BV BOUND     x_R09_T1_B4
 BV BOUND     x_R09_T1_A5
 BV BOUND     x_R09_T1_B5
 BV BOUND     x_R09_T1_A6
 BV BOUND     x_R10_T1_B3
 BV BOUND     x_R10_T1_A4
 BV BOUND     x_R10_T1_B4
 BV BOUND     x_R10_T1_A5
 BV BOUND     x_R10_T1_B5
 BV BOUND     x_R10_T1_A6
 BV BOUND     x_R10_T1_B6
 BV BOUND     x_R11_T1_B3
 BV BOUND     x_R11_T1_A4
 BV BOUND     x_R11_T1_B4
 BV BOUND     x_R11_T1_A5
 BV BOUND     x_R11_T1_B5
 BV BOUND     x_R11_T1_A6
 BV BOUND     x_R11_T1_B6
 BV BOUND     x_R11_T1_A7
 BV BOUND     x_R11_T1_B7
 BV BOUND     x_R12_T1_B6
 BV BOUND     x_R12_T1_B7
ENDATA

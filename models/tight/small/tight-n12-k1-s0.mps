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
 L  slot_T1_B1
 L  slot_T1_A2
 L  slot_T1_B2
 L  slot_T1_A3
 L  slot_T1_B3
 L  slot_T1_B4
 L  slot_T1_A5
 L  slot_T1_B5
 L  slot_T1_A6
 L  slot_T1_B6
 L  seq_R01_R03_t4
 L  seq_R01_R03_t5
 L  seq_R01_R03_t6
 L  seq_R03_R02_t4
 L  seq_R03_R02_t5
 L  seq_R03_R02_t6
 L  seq_R04_R01_t4
 L  seq_R04_R01_t5
 L  seq_R04_R01_t6
 L  seq_R05_R06_t9
 L  seq_R06_R09_t12
 L  seq_R07_R08_t9
 L  seq_R08_R05_t8
 L  seq_R08_R05_t9
 L  seq_R08_R05_t10
 L  seq_R08_R05_t11
 L  seq_R08_R05_t12
 L  seq_R09_R10_t12
 L  seq_R09_R10_t13
 L  seq_R10_R11_t12
 L  seq_R10_R11_t13
 L  seq_R11_R12_t11
 L  seq_R11_R12_t12
 L  seq_R11_R12_t13
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R01_T1_B1  Obj       1190.4589833547038
    x_R01_T1_B1  once_R01  1
    x_R01_T1_B1  slot_T1_B1  1
    x_R01_T1_A2  Obj       1590.5119778062717
    x_R01_T1_A2  once_R01  1
    x_R01_T1_A2  slot_T1_A2  1
    x_R01_T1_A2  seq_R01_R03_t4  1
    x_R01_T1_A2  seq_R04_R01_t4  -1
    x_R01_T1_B2  Obj       1990.5649722578396
    x_R01_T1_B2  once_R01  1
    x_R01_T1_B2  slot_T1_B2  1
    x_R01_T1_B2  seq_R01_R03_t4  1
    x_R01_T1_B2  seq_R01_R03_t5  1
    x_R01_T1_B2  seq_R04_R01_t4  -1
    x_R01_T1_B2  seq_R04_R01_t5  -1
    x_R01_T1_A3  Obj       2390.6179667094079
    x_R01_T1_A3  once_R01  1
    x_R01_T1_A3  slot_T1_A3  1
    x_R01_T1_A3  seq_R01_R03_t4  1
    x_R01_T1_A3  seq_R01_R03_t5  1
    x_R01_T1_A3  seq_R01_R03_t6  1
    x_R01_T1_A3  seq_R04_R01_t4  -1
    x_R01_T1_A3  seq_R04_R01_t5  -1
    x_R01_T1_A3  seq_R04_R01_t6  -1
    x_R02_T1_B1  Obj       1190.4589833547038
    x_R02_T1_B1  once_R02  1
    x_R02_T1_B1  slot_T1_B1  1
    x_R02_T1_A2  Obj       1590.5119778062717
    x_R02_T1_A2  once_R02  1
    x_R02_T1_A2  slot_T1_A2  1
    x_R02_T1_A2  seq_R03_R02_t4  -1
    x_R02_T1_B2  Obj       1990.5649722578396
    x_R02_T1_B2  once_R02  1
    x_R02_T1_B2  slot_T1_B2  1
    x_R02_T1_B2  seq_R03_R02_t4  -1
    x_R02_T1_B2  seq_R03_R02_t5  -1
    x_R02_T1_A3  Obj       2390.6179667094079
    x_R02_T1_A3  once_R02  1
    x_R02_T1_A3  slot_T1_A3  1
    x_R02_T1_A3  seq_R03_R02_t4  -1
    x_R02_T1_A3  seq_R03_R02_t5  -1
    x_R02_T1_A3  seq_R03_R02_t6  -1
    x_R03_T1_B1  Obj       1190.4589833547038
    x_R03_T1_B1  once_R03  1
    x_R03_T1_B1  slot_T1_B1  1
    x_R03_T1_A2  Obj       1590.5119778062717
    x_R03_T1_A2  once_R03  1
    x_R03_T1_A2  slot_T1_A2  1
    x_R03_T1_A2  seq_R01_R03_t4  -1
    x_R03_T1_A2  seq_R03_R02_t4  1
    x_R03_T1_B2  Obj       1990.5649722578396
    x_R03_T1_B2  once_R03  1
    x_R03_T1_B2  slot_T1_B2  1
    x_R03_T1_B2  seq_R01_R03_t4  -1
    x_R03_T1_B2  seq_R01_R03_t5  -1
    x_R03_T1_B2  seq_R03_R02_t4  1
    x_R03_T1_B2  seq_R03_R02_t5  1
    x_R03_T1_A3  Obj       2390.6179667094079
    x_R03_T1_A3  once_R03  1
    x_R03_T1_A3  slot_T1_A3  1
    x_R03_T1_A3  seq_R01_R03_t4  -1
    x_R03_T1_A3  seq_R01_R03_t5  -1
    x_R03_T1_A3  seq_R01_R03_t6  -1
    x_R03_T1_A3  seq_R03_R02_t4  1
    x_R03_T1_A3  seq_R03_R02_t5  1
    x_R03_T1_A3  seq_R03_R02_t6  1
    x_R04_T1_B1  Obj       1190.4589833547038
    x_R04_T1_B1  once_R04  1
    x_R04_T1_B1  slot_T1_B1  1
    x_R04_T1_A2  Obj       1590.5119778062717
    x_R04_T1_A2  once_R04  1
    x_R04_T1_A2  slot_T1_A2  1
    x_R04_T1_A2  seq_R04_R01_t4  1
    x_R04_T1_B2  Obj       1990.5649722578396
    x_R04_T1_B2  once_R04  1
    x_R04_T1_B2  slot_T1_B2  1
    x_R04_T1_B2  seq_R04_R01_t4  1
    x_R04_T1_B2  seq_R04_R01_t5  1
    x_R04_T1_A3  Obj       2390.6179667094079
    x_R04_T1_A3  once_R04  1
    x_R04_T1_A3  slot_T1_A3  1
    x_R04_T1_A3  seq_R04_R01_t4  1
    x_R04_T1_A3  seq_R04_R01_t5  1
    x_R04_T1_A3  seq_R04_R01_t6  1
    x_R05_T1_B3  Obj       1066.8709611609756
    x_R05_T1_B3  once_R05  1
    x_R05_T1_B3  slot_T1_B3  1
    x_R05_T1_B4  Obj       1866.9769500641114
    x_R05_T1_B4  once_R05  1
    x_R05_T1_B4  slot_T1_B4  1
    x_R05_T1_B4  seq_R05_R06_t9  1
    x_R05_T1_B4  seq_R08_R05_t8  -1
    x_R05_T1_B4  seq_R08_R05_t9  -1
    x_R06_T1_B3  Obj       1066.8709611609756
    x_R06_T1_B3  once_R06  1
    x_R06_T1_B3  slot_T1_B3  1
    x_R06_T1_B4  Obj       1866.9769500641114
    x_R06_T1_B4  once_R06  1
    x_R06_T1_B4  slot_T1_B4  1
    x_R06_T1_B4  seq_R05_R06_t9  -1
    x_R06_T1_A5  Obj       2267.0299445156793
    x_R06_T1_A5  once_R06  1
    x_R06_T1_A5  slot_T1_A5  1
    x_R06_T1_A5  seq_R05_R06_t9  -1
    x_R06_T1_B5  Obj       2667.0829389672472
    x_R06_T1_B5  once_R06  1
    x_R06_T1_B5  slot_T1_B5  1
    x_R06_T1_B5  seq_R05_R06_t9  -1
    x_R06_T1_A6  Obj       3067.1359334188155
    x_R06_T1_A6  once_R06  1
    x_R06_T1_A6  slot_T1_A6  1
    x_R06_T1_A6  seq_R05_R06_t9  -1
    x_R06_T1_A6  seq_R06_R09_t12  1
    x_R07_T1_B3  Obj       1066.8709611609756
    x_R07_T1_B3  once_R07  1
    x_R07_T1_B3  slot_T1_B3  1
    x_R07_T1_B4  Obj       1866.9769500641114
    x_R07_T1_B4  once_R07  1
    x_R07_T1_B4  slot_T1_B4  1
    x_R07_T1_B4  seq_R07_R08_t9  1
    x_R08_T1_B3  Obj       1066.8709611609756
    x_R08_T1_B3  once_R08  1
    x_R08_T1_B3  slot_T1_B3  1
    x_R08_T1_A4  Obj       1466.9239556125435
    x_R08_T1_A4  once_R08  1
    x_R08_T1_A4  seq_R08_R05_t8  1
    x_R08_T1_B4  Obj       1866.9769500641114
    x_R08_T1_B4  once_R08  1
    x_R08_T1_B4  slot_T1_B4  1
    x_R08_T1_B4  seq_R07_R08_t9  -1
    x_R08_T1_B4  seq_R08_R05_t8  1
    x_R08_T1_B4  seq_R08_R05_t9  1
    x_R08_T1_A5  Obj       2267.0299445156793
    x_R08_T1_A5  once_R08  1
    x_R08_T1_A5  slot_T1_A5  1
    x_R08_T1_A5  seq_R07_R08_t9  -1
    x_R08_T1_A5  seq_R08_R05_t8  1
    x_R08_T1_A5  seq_R08_R05_t9  1
    x_R08_T1_A5  seq_R08_R05_t10  1
    x_R08_T1_B5  Obj       2667.0829389672472
    x_R08_T1_B5  once_R08  1
    x_R08_T1_B5  slot_T1_B5  1
    x_R08_T1_B5  seq_R07_R08_t9  -1
    x_R08_T1_B5  seq_R08_R05_t8  1
    x_R08_T1_B5  seq_R08_R05_t9  1
    x_R08_T1_B5  seq_R08_R05_t10  1
    x_R08_T1_B5  seq_R08_R05_t11  1
    x_R08_T1_A6  Obj       3067.1359334188155
    x_R08_T1_A6  once_R08  1
    x_R08_T1_A6  slot_T1_A6  1
    x_R08_T1_A6  seq_R07_R08_t9  -1
    x_R08_T1_A6  seq_R08_R05_t8  1
    x_R08_T1_A6  seq_R08_R05_t9  1
    x_R08_T1_A6  seq_R08_R05_t10  1
    x_R08_T1_A6  seq_R08_R05_t11  1
    x_R08_T1_A6  seq_R08_R05_t12  1
    x_R09_T1_B5  Obj       826.38293896724736
    x_R09_T1_B5  once_R09  1
    x_R09_T1_B5  slot_T1_B5  1
    x_R09_T1_A6  Obj       1226.4359334188157
    x_R09_T1_A6  once_R09  1
    x_R09_T1_A6  slot_T1_A6  1
    x_R09_T1_A6  seq_R06_R09_t12  -1
    x_R09_T1_A6  seq_R09_R10_t12  1
    x_R09_T1_B6  Obj       1626.488927870384
    x_R09_T1_B6  once_R09  1
    x_R09_T1_B6  slot_T1_B6  1
    x_R09_T1_B6  seq_R06_R09_t12  -1
    x_R09_T1_B6  seq_R09_R10_t12  1
    x_R09_T1_B6  seq_R09_R10_t13  1
    x_R10_T1_B5  Obj       826.38293896724736
    x_R10_T1_B5  once_R10  1
    x_R10_T1_B5  slot_T1_B5  1
    x_R10_T1_A6  Obj       1226.4359334188157
    x_R10_T1_A6  once_R10  1
    x_R10_T1_A6  slot_T1_A6  1
    x_R10_T1_A6  seq_R09_R10_t12  -1
    x_R10_T1_A6  seq_R10_R11_t12  1
    x_R10_T1_B6  Obj       1626.488927870384
    x_R10_T1_B6  once_R10  1
    x_R10_T1_B6  slot_T1_B6  1
    x_R10_T1_B6  seq_R09_R10_t12  -1
    x_R10_T1_B6  seq_R09_R10_t13  -1
    x_R10_T1_B6  seq_R10_R11_t12  1
    x_R10_T1_B6  seq_R10_R11_t13  1
    x_R11_T1_B5  Obj       826.38293896724736
    x_R11_T1_B5  once_R11  1
    x_R11_T1_B5  slot_T1_B5  1
    x_R11_T1_B5  seq_R11_R12_t11  1
    x_R11_T1_A6  Obj       1226.4359334188157
    x_R11_T1_A6  once_R11  1
    x_R11_T1_A6  slot_T1_A6  1
    x_R11_T1_A6  seq_R10_R11_t12  -1
    x_R11_T1_A6  seq_R11_R12_t11  1
    x_R11_T1_A6  seq_R11_R12_t12  1
    x_R11_T1_B6  Obj       1626.488927870384
    x_R11_T1_B6  once_R11  1
    x_R11_T1_B6  slot_T1_B6  1
    x_R11_T1_B6  seq_R10_R11_t12  -1
    x_R11_T1_B6  seq_R10_R11_t13  -1
    x_R11_T1_B6  seq_R11_R12_t11  1
    x_R11_T1_B6  seq_R11_R12_t12  1
    x_R11_T1_B6  seq_R11_R12_t13  1
    x_R12_T1_A5  Obj       436.02994451567929
    x_R12_T1_A5  once_R12  1
    x_R12_T1_A5  slot_T1_A5  1
    x_R12_T1_B5  Obj       836.08293896724717
    x_R12_T1_B5  once_R12  1
    x_R12_T1_B5  slot_T1_B5  1
    x_R12_T1_B5  seq_R11_R12_t11  -1
    x_R12_T1_A6  Obj       1236.1359334188155
    x_R12_T1_A6  once_R12  1
    x_R12_T1_A6  slot_T1_A6  1
    x_R12_T1_A6  seq_R11_R12_t11  -1
    x_R12_T1_A6  seq_R11_R12_t12  -1
    x_R12_T1_B6  Obj       1636.1889278703838
    x_R12_T1_B6  once_R12  1
    x_R12_T1_B6  slot_T1_B6  1
    x_R12_T1_B6  seq_R11_R12_t11  -1
    x_R12_T1_B6  seq_R11_R12_t12  -1
    x_R12_T1_B6  seq_R11_R12_t13  -1
    x_R12_T1_A7  Obj       2036.2419223219513
    x_R12_T1_A7  once_R12  1
    x_R12_T1_A7  seq_R11_R12_t11  -1
    x_R12_T1_A7  seq_R11_R12_t12  -1
    x_R12_T1_A7  seq_R11_R12_t13  -1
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
    RHS_V     slot_T1_B1  1
    RHS_V     slot_T1_A2  1
    RHS_V     slot_T1_B2  1
    RHS_V     slot_T1_A3  1
    RHS_V     slot_T1_B3  1
    RHS_V     slot_T1_B4  1
    RHS_V     slot_T1_A5  1
    RHS_V     slot_T1_B5  1
    RHS_V     slot_T1_A6  1
    RHS_V     slot_T1_B6  1
BOUNDS
 BV BOUND     x_R01_T1_B1
 BV BOUND     x_R01_T1_A2
 BV BOUND     x_R01_T1_B2
 BV BOUND     x_R01_T1_A3
 BV BOUND     x_R02_T1_B1
 BV BOUND     x_R02_T1_A2
 BV BOUND     x_R02_T1_B2
 BV BOUND     x_R02_T1_A3
 BV BOUND     x_R03_T1_B1
 BV BOUND     x_R03_T1_A2
 BV BOUND     x_R03_T1_B2
 BV BOUND     x_R03_T1_A3
 BV BOUND     x_R04_T1_B1
 BV BOUND     x_R04_T1_A2
 BV BOUND     x_R04_T1_B2
 BV BOUND     x_R04_T1_A3
 BV BOUND     x_R05_T1_B3
 BV BOUND     x_R05_T1_B4
 BV BOUND     x_R06_T1_B3
 BV BOUND     x_R06_T1_B4
 BV BOUND     x_R06_T1_A5
 BV BOUND     x_R06_T1_B5
 BV BOUND     x_R06_T1_A6
 BV BOUND     x_R07_T1_B3
 BV BOUND     x_R07_T1_B4
 BV BOUND     x_R08_T1_B3
 BV BOUND     x_R08_T1_A4
 BV BOUND     x_R08_T1_B4
 BV BOUND     x_R08_T1_A5
 BV BOUND     x_R08_T1_B5
 BV BOUND     x_R08_T1_A6
 BV BOUND     x_R09_T1_B5
 BV BOUND     x_R09_T1_A6
 BV BOUND     x_R09_T1_B6
 BV BOUND     x_R10_T1_B5
 BV BOUND     x_R10_T1_A6
 BV BOUND     x_R10_T1_B6
 BV BOUND     x_R11_T1_B5
 BV BOUND     x_R11_T1_A6
 BV BOUND     x_R11_T1_B6
 BV BOUND     x_R12_T1_A5
 BV BOUND     x_R12_T1_B5
 BV BOUND     x_R12_T1_A6
 BV BOUND     x_R12_T1_B6
 BV BOUND     x_R12_T1_A7
ENDATA

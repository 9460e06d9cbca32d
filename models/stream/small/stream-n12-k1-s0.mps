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
 L  slot_T1_A7
 L  slot_T1_B7
 L  slot_T1_A8
 L  slot_T1_B8
 L  slot_T1_A9
 L  slot_T1_B9
 L  slot_T1_A10
 L  slot_T1_B10
 L  slot_T1_A11
 L  slot_T1_B11
 L  slot_T1_A12
 L  slot_T1_B12
 L  slot_T1_A13
 L  slot_T1_B13
 L  slot_T1_A14
 L  slot_T1_B14
 L  seq_R01_R02_t16
 L  seq_R01_R02_t17
 L  seq_R01_R02_t18
 L  seq_R02_R03_t15
 L  seq_R02_R03_t16
 L  seq_R02_R03_t17
 L  seq_R02_R03_t18
 L  seq_R02_R03_t19
 L  seq_R03_R04_t18
 L  seq_R04_R05_t19
 L  seq_R04_R05_t20
 L  seq_R04_R05_t21
 L  seq_R05_R06_t21
 L  seq_R06_R07_t22
 L  seq_R06_R07_t23
 L  seq_R06_R07_t24
 L  seq_R06_R07_t25
 L  seq_R07_R08_t22
 L  seq_R07_R08_t23
 L  seq_R07_R08_t24
 L  seq_R07_R08_t25
 L  seq_R08_R09_t25
 L  seq_R08_R09_t26
 L  seq_R08_R09_t27
 L  seq_R08_R09_t28
 L  seq_R08_R09_t29
 L  seq_R09_R10_t24
 L  seq_R09_R10_t25
 L  seq_R09_R10_t26
 L  seq_R09_R10_t27
 L  seq_R09_R10_t28
 L  seq_R10_R11_t27
 L  seq_R11_R12_t27
 L  seq_R11_R12_t28
 L  seq_R11_R12_t29
 L  seq_R11_R12_t30
 L  cap_T1_B10
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R01_T1_A7  Obj       958.9419223219511
    x_R01_T1_A7  once_R01  1
    x_R01_T1_A7  slot_T1_A7  1
    x_R01_T1_B7  Obj       1358.9949167735194
    x_R01_T1_B7  once_R01  1
    x_R01_T1_B7  slot_T1_B7  1
    x_R01_T1_A8  Obj       1759.0479112250869
    x_R01_T1_A8  once_R01  1
    x_R01_T1_A8  slot_T1_A8  1
    x_R01_T1_A8  seq_R01_R02_t16  1
    x_R01_T1_B8  Obj       2159.1009056766552
    x_R01_T1_B8  once_R01  1
    x_R01_T1_B8  slot_T1_B8  1
    x_R01_T1_B8  seq_R01_R02_t16  1
    x_R01_T1_B8  seq_R01_R02_t17  1
    x_R01_T1_A9  Obj       2559.1539001282226
    x_R01_T1_A9  once_R01  1
    x_R01_T1_A9  slot_T1_A9  1
    x_R01_T1_A9  seq_R01_R02_t16  1
    x_R01_T1_A9  seq_R01_R02_t17  1
    x_R01_T1_A9  seq_R01_R02_t18  1
    x_R02_T1_B7  Obj       1355.0949167735198
    x_R02_T1_B7  once_R02  1
    x_R02_T1_B7  slot_T1_B7  1
    x_R02_T1_B7  seq_R02_R03_t15  1
    x_R02_T1_A8  Obj       1755.1479112250872
    x_R02_T1_A8  once_R02  1
    x_R02_T1_A8  slot_T1_A8  1
    x_R02_T1_A8  seq_R01_R02_t16  -1
    x_R02_T1_A8  seq_R02_R03_t15  1
    x_R02_T1_A8  seq_R02_R03_t16  1
    x_R02_T1_B8  Obj       2155.2009056766556
    x_R02_T1_B8  once_R02  1
    x_R02_T1_B8  slot_T1_B8  1
    x_R02_T1_B8  seq_R01_R02_t16  -1
    x_R02_T1_B8  seq_R01_R02_t17  -1
    x_R02_T1_B8  seq_R02_R03_t15  1
    x_R02_T1_B8  seq_R02_R03_t16  1
    x_R02_T1_B8  seq_R02_R03_t17  1
    x_R02_T1_A9  Obj       2555.253900128223
    x_R02_T1_A9  once_R02  1
    x_R02_T1_A9  slot_T1_A9  1
    x_R02_T1_A9  seq_R01_R02_t16  -1
    x_R02_T1_A9  seq_R01_R02_t17  -1
    x_R02_T1_A9  seq_R01_R02_t18  -1
    x_R02_T1_A9  seq_R02_R03_t15  1
    x_R02_T1_A9  seq_R02_R03_t16  1
    x_R02_T1_A9  seq_R02_R03_t17  1
    x_R02_T1_A9  seq_R02_R03_t18  1
    x_R02_T1_B9  Obj       2955.3068945797913
    x_R02_T1_B9  once_R02  1
    x_R02_T1_B9  slot_T1_B9  1
    x_R02_T1_B9  seq_R01_R02_t16  -1
    x_R02_T1_B9  seq_R01_R02_t17  -1
    x_R02_T1_B9  seq_R01_R02_t18  -1
    x_R02_T1_B9  seq_R02_R03_t15  1
    x_R02_T1_B9  seq_R02_R03_t16  1
    x_R02_T1_B9  seq_R02_R03_t17  1
    x_R02_T1_B9  seq_R02_R03_t18  1
    x_R02_T1_B9  seq_R02_R03_t19  1
    x_R03_T1_A6  Obj       1217.4359334188157
    x_R03_T1_A6  once_R03  1
    x_R03_T1_B6  Obj       1617.488927870384
    x_R03_T1_B6  once_R03  1
    x_R03_T1_A7  Obj       2017.5419223219515
    x_R03_T1_A7  once_R03  1
    x_R03_T1_A7  slot_T1_A7  1
    x_R03_T1_B7  Obj       2417.5949167735198
    x_R03_T1_B7  once_R03  1
    x_R03_T1_B7  slot_T1_B7  1
    x_R03_T1_B7  seq_R02_R03_t15  -1
    x_R03_T1_A8  Obj       2817.6479112250872
    x_R03_T1_A8  once_R03  1
    x_R03_T1_A8  slot_T1_A8  1
    x_R03_T1_A8  seq_R02_R03_t15  -1
    x_R03_T1_A8  seq_R02_R03_t16  -1
    x_R03_T1_B8  Obj       3217.7009056766556
    x_R03_T1_B8  once_R03  1
    x_R03_T1_B8  slot_T1_B8  1
    x_R03_T1_B8  seq_R02_R03_t15  -1
    x_R03_T1_B8  seq_R02_R03_t16  -1
    x_R03_T1_B8  seq_R02_R03_t17  -1
    x_R03_T1_A9  Obj       3617.753900128223
    x_R03_T1_A9  once_R03  1
    x_R03_T1_A9  slot_T1_A9  1
    x_R03_T1_A9  seq_R02_R03_t15  -1
    x_R03_T1_A9  seq_R02_R03_t16  -1
    x_R03_T1_A9  seq_R02_R03_t17  -1
    x_R03_T1_A9  seq_R02_R03_t18  -1
    x_R03_T1_A9  seq_R03_R04_t18  1
    x_R04_T1_B8  Obj       1060.300905676655
    x_R04_T1_B8  once_R04  1
    x_R04_T1_B8  slot_T1_B8  1
    x_R04_T1_A9  Obj       1460.3539001282224
    x_R04_T1_A9  once_R04  1
    x_R04_T1_A9  slot_T1_A9  1
    x_R04_T1_A9  seq_R03_R04_t18  -1
    x_R04_T1_B9  Obj       1860.4068945797908
    x_R04_T1_B9  once_R04  1
    x_R04_T1_B9  slot_T1_B9  1
    x_R04_T1_B9  seq_R03_R04_t18  -1
    x_R04_T1_B9  seq_R04_R05_t19  1
    x_R04_T1_A10  Obj       2260.4598890313582
    x_R04_T1_A10  once_R04  1
    x_R04_T1_A10  slot_T1_A10  1
    x_R04_T1_A10  seq_R03_R04_t18  -1
    x_R04_T1_A10  seq_R04_R05_t19  1
    x_R04_T1_A10  seq_R04_R05_t20  1
    x_R04_T1_B10  Obj       2660.5128834829266
    x_R04_T1_B10  once_R04  1
    x_R04_T1_B10  slot_T1_B10  1
    x_R04_T1_B10  seq_R03_R04_t18  -1
    x_R04_T1_B10  seq_R04_R05_t19  1
    x_R04_T1_B10  seq_R04_R05_t20  1
    x_R04_T1_B10  seq_R04_R05_t21  1
    x_R04_T1_B10  cap_T1_B10  1
    x_R05_T1_A9  Obj       1532.6539001282226
    x_R05_T1_A9  once_R05  1
    x_R05_T1_A9  slot_T1_A9  1
    x_R05_T1_B9  Obj       1932.706894579791
    x_R05_T1_B9  once_R05  1
    x_R05_T1_B9  slot_T1_B9  1
    x_R05_T1_B9  seq_R04_R05_t19  -1
    x_R05_T1_A10  Obj       2332.7598890313584
    x_R05_T1_A10  once_R05  1
    x_R05_T1_A10  slot_T1_A10  1
    x_R05_T1_A10  seq_R04_R05_t19  -1
    x_R05_T1_A10  seq_R04_R05_t20  -1
    x_R05_T1_B10  Obj       2732.8128834829267
    x_R05_T1_B10  once_R05  1
    x_R05_T1_B10  slot_T1_B10  1
    x_R05_T1_B10  seq_R04_R05_t19  -1
    x_R05_T1_B10  seq_R04_R05_t20  -1
    x_R05_T1_B10  seq_R04_R05_t21  -1
    x_R05_T1_B10  seq_R05_R06_t21  1
    x_R05_T1_B10  cap_T1_B10  1
    x_R06_T1_A10  Obj       916.2598890313584
    x_R06_T1_A10  once_R06  1
    x_R06_T1_A10  slot_T1_A10  1
    x_R06_T1_B10  Obj       1316.3128834829267
    x_R06_T1_B10  once_R06  1
    x_R06_T1_B10  slot_T1_B10  1
    x_R06_T1_B10  seq_R05_R06_t21  -1
    x_R06_T1_B10  cap_T1_B10  1
    x_R06_T1_A11  Obj       1716.3658779344942
    x_R06_T1_A11  once_R06  1
    x_R06_T1_A11  slot_T1_A11  1
    x_R06_T1_A11  seq_R05_R06_t21  -1
    x_R06_T1_A11  seq_R06_R07_t22  1
    x_R06_T1_B11  Obj       2116.4188723860616
    x_R06_T1_B11  once_R06  1
    x_R06_T1_B11  slot_T1_B11  1
    x_R06_T1_B11  seq_R05_R06_t21  -1
    x_R06_T1_B11  seq_R06_R07_t22  1
    x_R06_T1_B11  seq_R06_R07_t23  1
    x_R06_T1_B11  cap_T1_B10  1
    x_R06_T1_A12  Obj       2516.4718668376308
    x_R06_T1_A12  once_R06  1
    x_R06_T1_A12  slot_T1_A12  1
    x_R06_T1_A12  seq_R05_R06_t21  -1
    x_R06_T1_A12  seq_R06_R07_t22  1
    x_R06_T1_A12  seq_R06_R07_t23  1
    x_R06_T1_A12  seq_R06_R07_t24  1
    x_R06_T1_B12  Obj       2916.5248612891983
    x_R06_T1_B12  once_R06  1
    x_R06_T1_B12  slot_T1_B12  1
    x_R06_T1_B12  seq_R05_R06_t21  -1
    x_R06_T1_B12  seq_R06_R07_t22  1
    x_R06_T1_B12  seq_R06_R07_t23  1
    x_R06_T1_B12  seq_R06_R07_t24  1
    x_R06_T1_B12  seq_R06_R07_t25  1
    x_R06_T1_B12  cap_T1_B10  1
    x_R07_T1_B10  Obj       1279.2128834829273
    x_R07_T1_B10  once_R07  1
    x_R07_T1_B10  slot_T1_B10  1
    x_R07_T1_A11  Obj       1679.2658779344947
    x_R07_T1_A11  once_R07  1
    x_R07_T1_A11  slot_T1_A11  1
    x_R07_T1_A11  seq_R06_R07_t22  -1
    x_R07_T1_A11  seq_R07_R08_t22  1
    x_R07_T1_B11  Obj       2079.3188723860621
    x_R07_T1_B11  once_R07  1
    x_R07_T1_B11  slot_T1_B11  1
    x_R07_T1_B11  seq_R06_R07_t22  -1
    x_R07_T1_B11  seq_R06_R07_t23  -1
    x_R07_T1_B11  seq_R07_R08_t22  1
    x_R07_T1_B11  seq_R07_R08_t23  1
    x_R07_T1_A12  Obj       2479.3718668376314
    x_R07_T1_A12  once_R07  1
    x_R07_T1_A12  slot_T1_A12  1
    x_R07_T1_A12  seq_R06_R07_t22  -1
    x_R07_T1_A12  seq_R06_R07_t23  -1
    x_R07_T1_A12  seq_R06_R07_t24  -1
    x_R07_T1_A12  seq_R07_R08_t22  1
    x_R07_T1_A12  seq_R07_R08_t23  1
    x_R07_T1_A12  seq_R07_R08_t24  1
    x_R07_T1_B12  Obj       2879.4248612891988
    x_R07_T1_B12  once_R07  1
    x_R07_T1_B12  slot_T1_B12  1
    x_R07_T1_B12  seq_R06_R07_t22  -1
    x_R07_T1_B12  seq_R06_R07_t23  -1
    x_R07_T1_B12  seq_R06_R07_t24  -1
    x_R07_T1_B12  seq_R06_R07_t25  -1
    x_R07_T1_B12  seq_R07_R08_t22  1
    x_R07_T1_B12  seq_R07_R08_t23  1
    x_R07_T1_B12  seq_R07_R08_t24  1
    x_R07_T1_B12  seq_R07_R08_t25  1
    x_R08_T1_B10  Obj       944.01288348292655
    x_R08_T1_B10  once_R08  1
    x_R08_T1_B10  slot_T1_B10  1
    x_R08_T1_B10  cap_T1_B10  1
    x_R08_T1_A11  Obj       1344.065877934494
    x_R08_T1_A11  once_R08  1
    x_R08_T1_A11  slot_T1_A11  1
    x_R08_T1_A11  seq_R07_R08_t22  -1
    x_R08_T1_B11  Obj       1744.1188723860614
    x_R08_T1_B11  once_R08  1
    x_R08_T1_B11  slot_T1_B11  1
    x_R08_T1_B11  seq_R07_R08_t22  -1
    x_R08_T1_B11  seq_R07_R08_t23  -1
    x_R08_T1_B11  cap_T1_B10  1
    x_R08_T1_A12  Obj       2144.1718668376307
    x_R08_T1_A12  once_R08  1
    x_R08_T1_A12  slot_T1_A12  1
    x_R08_T1_A12  seq_R07_R08_t22  -1
    x_R08_T1_A12  seq_R07_R08_t23  -1
    x_R08_T1_A12  seq_R07_R08_t24  -1
    x_R08_T1_B12  Obj       2544.2248612891981
    x_R08_T1_B12  once_R08  1
    x_R08_T1_B12  slot_T1_B12  1
    x_R08_T1_B12  seq_R07_R08_t22  -1
    x_R08_T1_B12  seq_R07_R08_t23  -1
    x_R08_T1_B12  seq_R07_R08_t24  -1
    x_R08_T1_B12  seq_R07_R08_t25  -1
    x_R08_T1_B12  seq_R08_R09_t25  1
    x_R08_T1_B12  cap_T1_B10  1
    x_R08_T1_A13  Obj       2944.2778557407655
    x_R08_T1_A13  once_R08  1
    x_R08_T1_A13  slot_T1_A13  1
    x_R08_T1_A13  seq_R07_R08_t22  -1
    x_R08_T1_A13  seq_R07_R08_t23  -1
    x_R08_T1_A13  seq_R07_R08_t24  -1
    x_R08_T1_A13  seq_R07_R08_t25  -1
    x_R08_T1_A13  seq_R08_R09_t25  1
    x_R08_T1_A13  seq_R08_R09_t26  1
    x_R08_T1_B13  Obj       3344.3308501923329
    x_R08_T1_B13  once_R08  1
    x_R08_T1_B13  slot_T1_B13  1
    x_R08_T1_B13  seq_R07_R08_t22  -1
    x_R08_T1_B13  seq_R07_R08_t23  -1
    x_R08_T1_B13  seq_R07_R08_t24  -1
    x_R08_T1_B13  seq_R07_R08_t25  -1
    x_R08_T1_B13  seq_R08_R09_t25  1
    x_R08_T1_B13  seq_R08_R09_t26  1
    x_R08_T1_B13  seq_R08_R09_t27  1
    x_R08_T1_B13  cap_T1_B10  1
    x_R08_T1_A14  Obj       3744.3838446439022
    x_R08_T1_A14  once_R08  1
    x_R08_T1_A14  slot_T1_A14  1
    x_R08_T1_A14  seq_R07_R08_t22  -1
    x_R08_T1_A14  seq_R07_R08_t23  -1
    x_R08_T1_A14  seq_R07_R08_t24  -1
    x_R08_T1_A14  seq_R07_R08_t25  -1
    x_R08_T1_A14  seq_R08_R09_t25  1
    x_R08_T1_A14  seq_R08_R09_t26  1
    x_R08_T1_A14  seq_R08_R09_t27  1
    x_R08_T1_A14  seq_R08_R09_t28  1
    x_R08_T1_B14  Obj       4144.4368390954696
    x_R08_T1_B14  once_R08  1
    x_R08_T1_B14  slot_T1_B14  1
    x_R08_T1_B14  seq_R07_R08_t22  -1
    x_R08_T1_B14  seq_R07_R08_t23  -1
    x_R08_T1_B14  seq_R07_R08_t24  -1
    x_R08_T1_B14  seq_R07_R08_t25  -1
    x_R08_T1_B14  seq_R08_R09_t25  1
    x_R08_T1_B14  seq_R08_R09_t26  1
    x_R08_T1_B14  seq_R08_R09_t27  1
    x_R08_T1_B14  seq_R08_R09_t28  1
    x_R08_T1_B14  seq_R08_R09_t29  1
    x_R08_T1_B14  cap_T1_B10  1
    x_R09_T1_A12  Obj       635.77186683763102
    x_R09_T1_A12  once_R09  1
    x_R09_T1_A12  slot_T1_A12  1
    x_R09_T1_A12  seq_R09_R10_t24  1
    x_R09_T1_B12  Obj       1035.8248612891985
    x_R09_T1_B12  once_R09  1
    x_R09_T1_B12  slot_T1_B12  1
    x_R09_T1_B12  seq_R08_R09_t25  -1
    x_R09_T1_B12  seq_R09_R10_t24  1
    x_R09_T1_B12  seq_R09_R10_t25  1
    x_R09_T1_A13  Obj       1435.8778557407659
    x_R09_T1_A13  once_R09  1
    x_R09_T1_A13  slot_T1_A13  1
    x_R09_T1_A13  seq_R08_R09_t25  -1
    x_R09_T1_A13  seq_R08_R09_t26  -1
    x_R09_T1_A13  seq_R09_R10_t24  1
    x_R09_T1_A13  seq_R09_R10_t25  1
    x_R09_T1_A13  seq_R09_R10_t26  1
    x_R09_T1_B13  Obj       1835.9308501923333
    x_R09_T1_B13  once_R09  1
    x_R09_T1_B13  slot_T1_B13  1
    x_R09_T1_B13  seq_R08_R09_t25  -1
    x_R09_T1_B13  seq_R08_R09_t26  -1
    x_R09_T1_B13  seq_R08_R09_t27  -1
    x_R09_T1_B13  seq_R09_R10_t24  1
    x_R09_T1_B13  seq_R09_R10_t25  1
    x_R09_T1_B13  seq_R09_R10_t26  1
    x_R09_T1_B13  seq_R09_R10_t27  1
    x_R09_T1_A14  Obj       2235.9838446439026
    x_R09_T1_A14  once_R09  1
    x_R09_T1_A14  slot_T1_A14  1
    x_R09_T1_A14  seq_R08_R09_t25  -1
    x_R09_T1_A14  seq_R08_R09_t26  -1
    x_R09_T1_A14  seq_R08_R09_t27  -1
    x_R09_T1_A14  seq_R08_R09_t28  -1
    x_R09_T1_A14  seq_R09_R10_t24  1
    x_R09_T1_A14  seq_R09_R10_t25  1
    x_R09_T1_A14  seq_R09_R10_t26  1
    x_R09_T1_A14  seq_R09_R10_t27  1
    x_R09_T1_A14  seq_R09_R10_t28  1
    x_R10_T1_B11  Obj       1581.2188723860618
    x_R10_T1_B11  once_R10  1
    x_R10_T1_B11  slot_T1_B11  1
    x_R10_T1_A12  Obj       1981.271866837631
    x_R10_T1_A12  once_R10  1
    x_R10_T1_A12  slot_T1_A12  1
    x_R10_T1_A12  seq_R09_R10_t24  -1
    x_R10_T1_B12  Obj       2381.3248612891985
    x_R10_T1_B12  once_R10  1
    x_R10_T1_B12  slot_T1_B12  1
    x_R10_T1_B12  seq_R09_R10_t24  -1
    x_R10_T1_B12  seq_R09_R10_t25  -1
    x_R10_T1_A13  Obj       2781.3778557407659
    x_R10_T1_A13  once_R10  1
    x_R10_T1_A13  slot_T1_A13  1
    x_R10_T1_A13  seq_R09_R10_t24  -1
    x_R10_T1_A13  seq_R09_R10_t25  -1
    x_R10_T1_A13  seq_R09_R10_t26  -1
    x_R10_T1_B13  Obj       3181.4308501923333
    x_R10_T1_B13  once_R10  1
    x_R10_T1_B13  slot_T1_B13  1
    x_R10_T1_B13  seq_R09_R10_t24  -1
    x_R10_T1_B13  seq_R09_R10_t25  -1
    x_R10_T1_B13  seq_R09_R10_t26  -1
    x_R10_T1_B13  seq_R09_R10_t27  -1
    x_R10_T1_B13  seq_R10_R11_t27  1
    x_R11_T1_A13  Obj       1139.0778557407666
    x_R11_T1_A13  once_R11  1
    x_R11_T1_A13  slot_T1_A13  1
    x_R11_T1_B13  Obj       1539.130850192334
    x_R11_T1_B13  once_R11  1
    x_R11_T1_B13  slot_T1_B13  1
    x_R11_T1_B13  seq_R10_R11_t27  -1
    x_R11_T1_B13  seq_R11_R12_t27  1
    x_R11_T1_A14  Obj       1939.1838446439033
    x_R11_T1_A14  once_R11  1
    x_R11_T1_A14  slot_T1_A14  1
    x_R11_T1_A14  seq_R10_R11_t27  -1
    x_R11_T1_A14  seq_R11_R12_t27  1
    x_R11_T1_A14  seq_R11_R12_t28  1
    x_R11_T1_B14  Obj       2339.2368390954707
    x_R11_T1_B14  once_R11  1
    x_R11_T1_B14  slot_T1_B14  1
    x_R11_T1_B14  seq_R10_R11_t27  -1
    x_R11_T1_B14  seq_R11_R12_t27  1
    x_R11_T1_B14  seq_R11_R12_t28  1
    x_R11_T1_B14  seq_R11_R12_t29  1
    x_R11_T1_A15  Obj       2739.2898335470381
    x_R11_T1_A15  once_R11  1
    x_R11_T1_A15  seq_R10_R11_t27  -1
    x_R11_T1_A15  seq_R11_R12_t27  1
    x_R11_T1_A15  seq_R11_R12_t28  1
    x_R11_T1_A15  seq_R11_R12_t29  1
    x_R11_T1_A15  seq_R11_R12_t30  1
    x_R12_T1_A13  Obj       926.77785574076552
    x_R12_T1_A13  once_R12  1
    x_R12_T1_A13  slot_T1_A13  1
    x_R12_T1_B13  Obj       1326.8308501923329
    x_R12_T1_B13  once_R12  1
    x_R12_T1_B13  slot_T1_B13  1
    x_R12_T1_B13  seq_R11_R12_t27  -1
    x_R12_T1_A14  Obj       1726.8838446439022
    x_R12_T1_A14  once_R12  1
    x_R12_T1_A14  slot_T1_A14  1
    x_R12_T1_A14  seq_R11_R12_t27  -1
    x_R12_T1_A14  seq_R11_R12_t28  -1
    x_R12_T1_B14  Obj       2126.9368390954696
    x_R12_T1_B14  once_R12  1
    x_R12_T1_B14  slot_T1_B14  1
    x_R12_T1_B14  seq_R11_R12_t27  -1
    x_R12_T1_B14  seq_R11_R12_t28  -1
    x_R12_T1_B14  seq_R11_R12_t29  -1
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
    RHS_V     slot_T1_A7  1
    RHS_V     slot_T1_B7  1
    RHS_V     slot_T1_A8  1
    RHS_V     slot_T1_B8  1
    RHS_V     slot_T1_A9  1
    RHS_V     slot_T1_B9  1
    RHS_V     slot_T1_A10  1
    RHS_V     slot_T1_B10  1
    RHS_V     slot_T1_A11  1
    RHS_V     slot_T1_B11  1
    RHS_V     slot_T1_A12  1
    RHS_V     slot_T1_B12  1
    RHS_V     slot_T1_A13  1
    RHS_V     slot_T1_B13  1
    RHS_V     slot_T1_A14  1
    RHS_V     slot_T1_B14  1
    RHS_V     cap_T1_B10  3
BOUNDS
 BV BOUND     x_R01_T1_A7
 BV BOUND     x_R01_T1_B7
 BV BOUND     x_R01_T1_A8
 BV BOUND     x_R01_T1_B8
 BV BOUND     x_R01_T1_A9
 BV BOUND     x_R02_T1_B7
 BV BOUND     x_R02_T1_A8
 BV BOUND     x_R02_T1_B8
 BV BOUND     x_R02_T1_A9
 BV BOUND     x_R02_T1_B9
 BV BOUND     x_R03_T1_A6
 BV BOUND     x_R03_T1_B6
 BV BOUND     x_R03_T1_A7
 BV BOUND     x_R03_T1_B7
 BV BOUND     x_R03_T1_A8
 BV BOUND     x_R03_T1_B8
 BV BOUND     x_R03_T1_A9
 BV BOUND     x_R04_T1_B8
 BV BOUND     x_R04_T1_A9
 BV BOUND     x_R04_T1_B9
 BV BOUND     x_R04_T1_A10
 BV BOUND     x_R04_T1_B10
 BV BOUND     x_R05_T1_A9
 BV BOUND     x_R05_T1_B9
 BV BOUND     x_R05_T1_A10
 BV BOUND     x_R05_T1_B10
 BV BOUND     x_R06_T1_A10
 BV BOUND     x_R06_T1_B10
 BV BOUND     x_R06_T1_A11
 BV BOUND     x_R06_T1_B11
 BV BOUND     x_R06_T1_A12
 BV BOUND     x_R06_T1_B12
 BV BOUND     x_R07_T1_B10
 BV BOUND     x_R07_T1_A11
 BV BOUND     x_R07_T1_B11
 BV BOUND     x_R07_T1_A12
 BV BOUND     x_R07_T1_B12
 BV BOUND     x_R08_T1_B10
 BV BOUND     x_R08_T1_A11
 BV BOUND     x_R08_T1_B11
 BV BOUND     x_R08_T1_A12
 BV BOUND     x_R08_T1_B12
 BV BOUND     x_R08_T1_A13
 BV BOUND     x_R08_T1_B13
 BV BOUND     x_R08_T1_A14
 BV BOUND     x_R08_T1_B14
 BV BOUND     x_R09_T1_A12
 BV BOUND     x_R09_T1_B12
 BV BOUND     x_R09_T1_A13
 BV BOUND     x_R09_T1_B13
 BV BOUND     x_R09_T1_A14
 BV BOUND     x_R10_T1_B11
 BV BOUND     x_R10_T1_A12
 BV BOUND     x_R10_T1_B12
 BV BOUND     x_R10_T1_A13
 BV BOUND     x_R10_T1_B13
 BV BOUND     x_R11_T1_A13
 BV BOUND     x_R11_T1_B13
 BV BOUND     x_R11_T1_A14
 BV BOUND     x_R11_T1_B14
 BV BOUND     x_R11_T1_A15
 BV BOUND     x_R12_T1_A13
 BV BOUND     x_R12_T1_B13
 BV BOUND     x_R12_T1_A14
 BV BOUND     x_R12_T1_B14
ENDATA

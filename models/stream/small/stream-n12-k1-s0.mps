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
 L  seq_R02_R03_t15
 L  seq_R02_R03_t16
 L  seq_R02_R03_t17
 L  seq_R02_R03_t18
 L  seq_R02_R03_t19
 L  seq_R03_R04_t18
 L  seq_R04_R05_t19
 L  seq_R04_R05_t20
 L  seq_R04_R05_t21
 L  seq_R05_R06_t20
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
    x_R01_T1_A7  Obj       788.14192232195091
    x_R01_T1_A7  once_R01  1
    x_R01_T1_A7  slot_T1_A7  1
    x_R01_T1_B7  Obj       1188.1949167735193
    x_R01_T1_B7  once_R01  1
    x_R01_T1_B7  slot_T1_B7  1
    x_R01_T1_A8  Obj       1588.2479112250867
    x_R01_T1_A8  once_R01  1
    x_R01_T1_A8  slot_T1_A8  1
    x_R01_T1_A8  seq_R01_R02_t16  1
    x_R01_T1_B8  Obj       1988.300905676655
    x_R01_T1_B8  once_R01  1
    x_R01_T1_B8  slot_T1_B8  1
    x_R01_T1_B8  seq_R01_R02_t16  1
    x_R01_T1_B8  seq_R01_R02_t17  1
    x_R02_T1_B7  Obj       1350.89491677352
    x_R02_T1_B7  once_R02  1
    x_R02_T1_B7  slot_T1_B7  1
    x_R02_T1_B7  seq_R02_R03_t15  1
    x_R02_T1_A8  Obj       1750.9479112250874
    x_R02_T1_A8  once_R02  1
    x_R02_T1_A8  slot_T1_A8  1
    x_R02_T1_A8  seq_R01_R02_t16  -1
    x_R02_T1_A8  seq_R02_R03_t15  1
    x_R02_T1_A8  seq_R02_R03_t16  1
    x_R02_T1_B8  Obj       2151.0009056766557
    x_R02_T1_B8  once_R02  1
    x_R02_T1_B8  slot_T1_B8  1
    x_R02_T1_B8  seq_R01_R02_t16  -1
    x_R02_T1_B8  seq_R01_R02_t17  -1
    x_R02_T1_B8  seq_R02_R03_t15  1
    x_R02_T1_B8  seq_R02_R03_t16  1
    x_R02_T1_B8  seq_R02_R03_t17  1
    x_R02_T1_A9  Obj       2551.0539001282232
    x_R02_T1_A9  once_R02  1
    x_R02_T1_A9  slot_T1_A9  1
    x_R02_T1_A9  seq_R01_R02_t16  -1
    x_R02_T1_A9  seq_R01_R02_t17  -1
    x_R02_T1_A9  seq_R02_R03_t15  1
    x_R02_T1_A9  seq_R02_R03_t16  1
    x_R02_T1_A9  seq_R02_R03_t17  1
    x_R02_T1_A9  seq_R02_R03_t18  1
    x_R02_T1_B9  Obj       2951.1068945797915
    x_R02_T1_B9  once_R02  1
    x_R02_T1_B9  slot_T1_B9  1
    x_R02_T1_B9  seq_R01_R02_t16  -1
    x_R02_T1_B9  seq_R01_R02_t17  -1
    x_R02_T1_B9  seq_R02_R03_t15  1
    x_R02_T1_B9  seq_R02_R03_t16  1
    x_R02_T1_B9  seq_R02_R03_t17  1
    x_R02_T1_B9  seq_R02_R03_t18  1
    x_R02_T1_B9  seq_R02_R03_t19  1
    x_R03_T1_A6  Obj       1213.0359334188156
    x_R03_T1_A6  once_R03  1
    x_R03_T1_B6  Obj       1613.0889278703839
    x_R03_T1_B6  once_R03  1
    x_R03_T1_A7  Obj       2013.1419223219514
    x_R03_T1_A7  once_R03  1
    x_R03_T1_A7  slot_T1_A7  1
    x_R03_T1_B7  Obj       2413.1949167735197
    x_R03_T1_B7  once_R03  1
    x_R03_T1_B7  slot_T1_B7  1
    x_R03_T1_B7  seq_R02_R03_t15  -1
    x_R03_T1_A8  Obj       2813.2479112250871
    x_R03_T1_A8  once_R03  1
    x_R03_T1_A8  slot_T1_A8  1
    x_R03_T1_A8  seq_R02_R03_t15  -1
    x_R03_T1_A8  seq_R02_R03_t16  -1
    x_R03_T1_B8  Obj       3213.3009056766555
    x_R03_T1_B8  once_R03  1
    x_R03_T1_B8  slot_T1_B8  1
    x_R03_T1_B8  seq_R02_R03_t15  -1
    x_R03_T1_B8  seq_R02_R03_t16  -1
    x_R03_T1_B8  seq_R02_R03_t17  -1
    x_R03_T1_A9  Obj       3613.3539001282229
    x_R03_T1_A9  once_R03  1
    x_R03_T1_A9  slot_T1_A9  1
    x_R03_T1_A9  seq_R02_R03_t15  -1
    x_R03_T1_A9  seq_R02_R03_t16  -1
    x_R03_T1_A9  seq_R02_R03_t17  -1
    x_R03_T1_A9  seq_R02_R03_t18  -1
    x_R03_T1_A9  seq_R03_R04_t18  1
    x_R04_T1_B8  Obj       1053.9009056766554
    x_R04_T1_B8  once_R04  1
    x_R04_T1_B8  slot_T1_B8  1
    x_R04_T1_A9  Obj       1453.9539001282228
    x_R04_T1_A9  once_R04  1
    x_R04_T1_A9  slot_T1_A9  1
    x_R04_T1_A9  seq_R03_R04_t18  -1
    x_R04_T1_B9  Obj       1854.0068945797912
    x_R04_T1_B9  once_R04  1
    x_R04_T1_B9  slot_T1_B9  1
    x_R04_T1_B9  seq_R03_R04_t18  -1
    x_R04_T1_B9  seq_R04_R05_t19  1
    x_R04_T1_A10  Obj       2254.0598890313586
    x_R04_T1_A10  once_R04  1
    x_R04_T1_A10  slot_T1_A10  1
    x_R04_T1_A10  seq_R03_R04_t18  -1
    x_R04_T1_A10  seq_R04_R05_t19  1
    x_R04_T1_A10  seq_R04_R05_t20  1
    x_R04_T1_B10  Obj       2654.1128834829269
    x_R04_T1_B10  once_R04  1
    x_R04_T1_B10  slot_T1_B10  1
    x_R04_T1_B10  seq_R03_R04_t18  -1
    x_R04_T1_B10  seq_R04_R05_t19  1
    x_R04_T1_B10  seq_R04_R05_t20  1
    x_R04_T1_B10  seq_R04_R05_t21  1
    x_R04_T1_B10  cap_T1_B10  1
    x_R05_T1_A9  Obj       1516.753900128223
    x_R05_T1_A9  once_R05  1
    x_R05_T1_A9  slot_T1_A9  1
    x_R05_T1_B9  Obj       1916.8068945797913
    x_R05_T1_B9  once_R05  1
    x_R05_T1_B9  slot_T1_B9  1
    x_R05_T1_B9  seq_R04_R05_t19  -1
    x_R05_T1_A10  Obj       2316.8598890313588
    x_R05_T1_A10  once_R05  1
    x_R05_T1_A10  slot_T1_A10  1
    x_R05_T1_A10  seq_R04_R05_t19  -1
    x_R05_T1_A10  seq_R04_R05_t20  -1
    x_R05_T1_A10  seq_R05_R06_t20  1
    x_R05_T1_B10  Obj       2716.9128834829271
    x_R05_T1_B10  once_R05  1
    x_R05_T1_B10  slot_T1_B10  1
    x_R05_T1_B10  seq_R04_R05_t19  -1
    x_R05_T1_B10  seq_R04_R05_t20  -1
    x_R05_T1_B10  seq_R04_R05_t21  -1
    x_R05_T1_B10  seq_R05_R06_t20  1
    x_R05_T1_B10  seq_R05_R06_t21  1
    x_R05_T1_B10  cap_T1_B10  1
    x_R06_T1_B9  Obj       456.50689457979115
    x_R06_T1_B9  once_R06  1
    x_R06_T1_B9  slot_T1_B9  1
    x_R06_T1_A10  Obj       856.55988903135858
    x_R06_T1_A10  once_R06  1
    x_R06_T1_A10  slot_T1_A10  1
    x_R06_T1_A10  seq_R05_R06_t20  -1
    x_R06_T1_B10  Obj       1256.6128834829269
    x_R06_T1_B10  once_R06  1
    x_R06_T1_B10  slot_T1_B10  1
    x_R06_T1_B10  seq_R05_R06_t20  -1
    x_R06_T1_B10  seq_R05_R06_t21  -1
    x_R06_T1_B10  cap_T1_B10  1
    x_R06_T1_A11  Obj       1656.6658779344943
    x_R06_T1_A11  once_R06  1
    x_R06_T1_A11  slot_T1_A11  1
    x_R06_T1_A11  seq_R05_R06_t20  -1
    x_R06_T1_A11  seq_R05_R06_t21  -1
    x_R06_T1_A11  seq_R06_R07_t22  1
    x_R06_T1_B11  Obj       2056.7188723860618
    x_R06_T1_B11  once_R06  1
    x_R06_T1_B11  slot_T1_B11  1
    x_R06_T1_B11  seq_R05_R06_t20  -1
    x_R06_T1_B11  seq_R05_R06_t21  -1
    x_R06_T1_B11  seq_R06_R07_t22  1
    x_R06_T1_B11  seq_R06_R07_t23  1
    x_R06_T1_B11  cap_T1_B10  1
    x_R06_T1_A12  Obj       2456.771866837631
    x_R06_T1_A12  once_R06  1
    x_R06_T1_A12  slot_T1_A12  1
    x_R06_T1_A12  seq_R05_R06_t20  -1
    x_R06_T1_A12  seq_R05_R06_t21  -1
    x_R06_T1_A12  seq_R06_R07_t22  1
    x_R06_T1_A12  seq_R06_R07_t23  1
    x_R06_T1_A12  seq_R06_R07_t24  1
    x_R06_T1_B12  Obj       2856.8248612891985
    x_R06_T1_B12  once_R06  1
    x_R06_T1_B12  slot_T1_B12  1
    x_R06_T1_B12  seq_R05_R06_t20  -1
    x_R06_T1_B12  seq_R05_R06_t21  -1
    x_R06_T1_B12  seq_R06_R07_t22  1
    x_R06_T1_B12  seq_R06_R07_t23  1
    x_R06_T1_B12  seq_R06_R07_t24  1
    x_R06_T1_B12  seq_R06_R07_t25  1
    x_R06_T1_B12  cap_T1_B10  1
    x_R07_T1_B10  Obj       1114.9128834829271
    x_R07_T1_B10  once_R07  1
    x_R07_T1_B10  slot_T1_B10  1
    x_R07_T1_A11  Obj       1514.9658779344945
    x_R07_T1_A11  once_R07  1
    x_R07_T1_A11  slot_T1_A11  1
    x_R07_T1_A11  seq_R06_R07_t22  -1
    x_R07_T1_A11  seq_R07_R08_t22  1
    x_R07_T1_B11  Obj       1915.018872386062
    x_R07_T1_B11  once_R07  1
    x_R07_T1_B11  slot_T1_B11  1
    x_R07_T1_B11  seq_R06_R07_t22  -1
    x_R07_T1_B11  seq_R06_R07_t23  -1
    x_R07_T1_B11  seq_R07_R08_t22  1
    x_R07_T1_B11  seq_R07_R08_t23  1
    x_R07_T1_A12  Obj       2315.0718668376312
    x_R07_T1_A12  once_R07  1
    x_R07_T1_A12  slot_T1_A12  1
    x_R07_T1_A12  seq_R06_R07_t22  -1
    x_R07_T1_A12  seq_R06_R07_t23  -1
    x_R07_T1_A12  seq_R06_R07_t24  -1
    x_R07_T1_A12  seq_R07_R08_t22  1
    x_R07_T1_A12  seq_R07_R08_t23  1
    x_R07_T1_A12  seq_R07_R08_t24  1
    x_R07_T1_B12  Obj       2715.1248612891986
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
    x_R08_T1_B10  Obj       779.21288348292728
    x_R08_T1_B10  once_R08  1
    x_R08_T1_B10  slot_T1_B10  1
    x_R08_T1_B10  cap_T1_B10  1
    x_R08_T1_A11  Obj       1179.2658779344947
    x_R08_T1_A11  once_R08  1
    x_R08_T1_A11  slot_T1_A11  1
    x_R08_T1_A11  seq_R07_R08_t22  -1
    x_R08_T1_B11  Obj       1579.3188723860621
    x_R08_T1_B11  once_R08  1
    x_R08_T1_B11  slot_T1_B11  1
    x_R08_T1_B11  seq_R07_R08_t22  -1
    x_R08_T1_B11  seq_R07_R08_t23  -1
    x_R08_T1_B11  cap_T1_B10  1
    x_R08_T1_A12  Obj       1979.3718668376314
    x_R08_T1_A12  once_R08  1
    x_R08_T1_A12  slot_T1_A12  1
    x_R08_T1_A12  seq_R07_R08_t22  -1
    x_R08_T1_A12  seq_R07_R08_t23  -1
    x_R08_T1_A12  seq_R07_R08_t24  -1
    x_R08_T1_B12  Obj       2379.4248612891988
    x_R08_T1_B12  once_R08  1
    x_R08_T1_B12  slot_T1_B12  1
    x_R08_T1_B12  seq_R07_R08_t22  -1
    x_R08_T1_B12  seq_R07_R08_t23  -1
    x_R08_T1_B12  seq_R07_R08_t24  -1
    x_R08_T1_B12  seq_R07_R08_t25  -1
    x_R08_T1_B12  seq_R08_R09_t25  1
    x_R08_T1_B12  cap_T1_B10  1
    x_R08_T1_A13  Obj       2779.4778557407662
    x_R08_T1_A13  once_R08  1
    x_R08_T1_A13  slot_T1_A13  1
    x_R08_T1_A13  seq_R07_R08_t22  -1
    x_R08_T1_A13  seq_R07_R08_t23  -1
    x_R08_T1_A13  seq_R07_R08_t24  -1
    x_R08_T1_A13  seq_R07_R08_t25  -1
    x_R08_T1_A13  seq_R08_R09_t25  1
    x_R08_T1_A13  seq_R08_R09_t26  1
    x_R08_T1_B13  Obj       3179.5308501923337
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
    x_R08_T1_A14  Obj       3579.5838446439029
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
    x_R09_T1_A12  Obj       614.5718668376303
    x_R09_T1_A12  once_R09  1
    x_R09_T1_A12  slot_T1_A12  1
    x_R09_T1_A12  seq_R09_R10_t24  1
    x_R09_T1_B12  Obj       1014.6248612891977
    x_R09_T1_B12  once_R09  1
    x_R09_T1_B12  slot_T1_B12  1
    x_R09_T1_B12  seq_R08_R09_t25  -1
    x_R09_T1_B12  seq_R09_R10_t24  1
    x_R09_T1_B12  seq_R09_R10_t25  1
    x_R09_T1_A13  Obj       1414.6778557407652
    x_R09_T1_A13  once_R09  1
    x_R09_T1_A13  slot_T1_A13  1
    x_R09_T1_A13  seq_R08_R09_t25  -1
    x_R09_T1_A13  seq_R08_R09_t26  -1
    x_R09_T1_A13  seq_R09_R10_t24  1
    x_R09_T1_A13  seq_R09_R10_t25  1
    x_R09_T1_A13  seq_R09_R10_t26  1
    x_R09_T1_B13  Obj       1814.7308501923326
    x_R09_T1_B13  once_R09  1
    x_R09_T1_B13  slot_T1_B13  1
    x_R09_T1_B13  seq_R08_R09_t25  -1
    x_R09_T1_B13  seq_R08_R09_t26  -1
    x_R09_T1_B13  seq_R08_R09_t27  -1
    x_R09_T1_B13  seq_R09_R10_t24  1
    x_R09_T1_B13  seq_R09_R10_t25  1
    x_R09_T1_B13  seq_R09_R10_t26  1
    x_R09_T1_B13  seq_R09_R10_t27  1
    x_R09_T1_A14  Obj       2214.7838446439018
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
    x_R10_T1_B11  Obj       1531.3188723860621
    x_R10_T1_B11  once_R10  1
    x_R10_T1_B11  slot_T1_B11  1
    x_R10_T1_A12  Obj       1931.3718668376314
    x_R10_T1_A12  once_R10  1
    x_R10_T1_A12  slot_T1_A12  1
    x_R10_T1_A12  seq_R09_R10_t24  -1
    x_R10_T1_B12  Obj       2331.4248612891988
    x_R10_T1_B12  once_R10  1
    x_R10_T1_B12  slot_T1_B12  1
    x_R10_T1_B12  seq_R09_R10_t24  -1
    x_R10_T1_B12  seq_R09_R10_t25  -1
    x_R10_T1_A13  Obj       2731.4778557407662
    x_R10_T1_A13  once_R10  1
    x_R10_T1_A13  slot_T1_A13  1
    x_R10_T1_A13  seq_R09_R10_t24  -1
    x_R10_T1_A13  seq_R09_R10_t25  -1
    x_R10_T1_A13  seq_R09_R10_t26  -1
    x_R10_T1_B13  Obj       3131.5308501923337
    x_R10_T1_B13  once_R10  1
    x_R10_T1_B13  slot_T1_B13  1
    x_R10_T1_B13  seq_R09_R10_t24  -1
    x_R10_T1_B13  seq_R09_R10_t25  -1
    x_R10_T1_B13  seq_R09_R10_t26  -1
    x_R10_T1_B13  seq_R09_R10_t27  -1
    x_R10_T1_B13  seq_R10_R11_t27  1
    x_R11_T1_A13  Obj       1043.3778557407659
    x_R11_T1_A13  once_R11  1
    x_R11_T1_A13  slot_T1_A13  1
    x_R11_T1_B13  Obj       1443.4308501923333
    x_R11_T1_B13  once_R11  1
    x_R11_T1_B13  slot_T1_B13  1
    x_R11_T1_B13  seq_R10_R11_t27  -1
    x_R11_T1_B13  seq_R11_R12_t27  1
    x_R11_T1_A14  Obj       1843.4838446439026
    x_R11_T1_A14  once_R11  1
    x_R11_T1_A14  slot_T1_A14  1
    x_R11_T1_A14  seq_R10_R11_t27  -1
    x_R11_T1_A14  seq_R11_R12_t27  1
    x_R11_T1_A14  seq_R11_R12_t28  1
    x_R11_T1_B14  Obj       2243.53683909547
    x_R11_T1_B14  once_R11  1
    x_R11_T1_B14  slot_T1_B14  1
    x_R11_T1_B14  seq_R10_R11_t27  -1
    x_R11_T1_B14  seq_R11_R12_t27  1
    x_R11_T1_B14  seq_R11_R12_t28  1
    x_R11_T1_B14  seq_R11_R12_t29  1
    x_R11_T1_A15  Obj       2643.5898335470374
    x_R11_T1_A15  once_R11  1
    x_R11_T1_A15  seq_R10_R11_t27  -1
    x_R11_T1_A15  seq_R11_R12_t27  1
    x_R11_T1_A15  seq_R11_R12_t28  1
    x_R11_T1_A15  seq_R11_R12_t29  1
    x_R11_T1_A15  seq_R11_R12_t30  1
    x_R12_T1_A13  Obj       774.87785574076588
    x_R12_T1_A13  once_R12  1
    x_R12_T1_A13  slot_T1_A13  1
    x_R12_T1_B13  Obj       1174.9308501923333
    x_R12_T1_B13  once_R12  1
    x_R12_T1_B13  slot_T1_B13  1
    x_R12_T1_B13  seq_R11_R12_t27  -1
    x_R12_T1_A14  Obj       1574.9838446439026
    x_R12_T1_A14  once_R12  1
    x_R12_T1_A14  slot_T1_A14  1
    x_R12_T1_A14  seq_R11_R12_t27  -1
    x_R12_T1_A14  seq_R11_R12_t28  -1
    x_R12_T1_B14  Obj       1975.03683909547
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
 BV BOUND     x_R06_T1_B9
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

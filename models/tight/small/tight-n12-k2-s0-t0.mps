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
 L  slot_T1_A1
 L  slot_T2_A1
 L  slot_T1_B1
 L  slot_T2_B1
 L  slot_T1_A2
 L  slot_T2_A2
 L  slot_T1_B2
 L  slot_T2_B2
 L  slot_T1_A3
 L  slot_T2_A3
 L  seq_R01_R03_t3
 L  seq_R01_R03_t4
 L  seq_R02_R01_t4
 L  seq_R03_R04_t4
 L  seq_R03_R04_t5
 L  seq_R04_R05_t5
 L  seq_R05_R06_t5
 L  seq_R05_R06_t6
 L  seq_R06_R07_t5
 L  seq_R06_R07_t6
 L  seq_R08_R09_t3
 L  seq_R08_R09_t4
 L  seq_R09_R02_t3
 L  seq_R09_R02_t4
COLUMNS
    MARK0000  'MARKER'                 'INTORG'
    x_R01_T1_A1  Obj       793.30598890313593
    x_R01_T1_A1  once_R01  1
    x_R01_T1_A1  slot_T1_A1  1
    x_R01_T1_B1  Obj       1193.3589833547039
    x_R01_T1_B1  once_R01  1
    x_R01_T1_B1  slot_T1_B1  1
    x_R01_T1_B1  seq_R01_R03_t3  1
    x_R01_T1_A2  Obj       1593.4119778062718
    x_R01_T1_A2  once_R01  1
    x_R01_T1_A2  slot_T1_A2  1
    x_R01_T1_A2  seq_R01_R03_t3  1
    x_R01_T1_A2  seq_R01_R03_t4  1
    x_R01_T1_A2  seq_R02_R01_t4  -1
    x_R01_T2_A2  Obj       1593.4119778062718
    x_R01_T2_A2  once_R01  1
    x_R01_T2_A2  slot_T2_A2  1
    x_R01_T2_A2  seq_R01_R03_t3  1
    x_R01_T2_A2  seq_R01_R03_t4  1
    x_R01_T2_A2  seq_R02_R01_t4  -1
    x_R02_T1_A1  Obj       793.30598890313593
    x_R02_T1_A1  once_R02  1
    x_R02_T1_A1  slot_T1_A1  1
    x_R02_T1_A2  Obj       1593.4119778062718
    x_R02_T1_A2  once_R02  1
    x_R02_T1_A2  slot_T1_A2  1
    x_R02_T1_A2  seq_R02_R01_t4  1
    x_R02_T1_A2  seq_R09_R02_t3  -1
    x_R02_T1_A2  seq_R09_R02_t4  -1
    x_R02_T2_A2  Obj       1593.4119778062718
    x_R02_T2_A2  once_R02  1
    x_R02_T2_A2  slot_T2_A2  1
    x_R02_T2_A2  seq_R02_R01_t4  1
    x_R02_T2_A2  seq_R09_R02_t3  -1
    x_R02_T2_A2  seq_R09_R02_t4  -1
    x_R03_T1_A1  Obj       793.30598890313593
    x_R03_T1_A1  once_R03  1
    x_R03_T1_A1  slot_T1_A1  1
    x_R03_T1_B1  Obj       1193.3589833547039
    x_R03_T1_B1  once_R03  1
    x_R03_T1_B1  slot_T1_B1  1
    x_R03_T1_B1  seq_R01_R03_t3  -1
    x_R03_T1_A2  Obj       1593.4119778062718
    x_R03_T1_A2  once_R03  1
    x_R03_T1_A2  slot_T1_A2  1
    x_R03_T1_A2  seq_R01_R03_t3  -1
    x_R03_T1_A2  seq_R01_R03_t4  -1
    x_R03_T1_A2  seq_R03_R04_t4  1
    x_R03_T2_A2  Obj       1593.4119778062718
    x_R03_T2_A2  once_R03  1
    x_R03_T2_A2  slot_T2_A2  1
    x_R03_T2_A2  seq_R01_R03_t3  -1
    x_R03_T2_A2  seq_R01_R03_t4  -1
    x_R03_T2_A2  seq_R03_R04_t4  1
    x_R03_T1_B2  Obj       1993.4649722578397
    x_R03_T1_B2  once_R03  1
    x_R03_T1_B2  slot_T1_B2  1
    x_R03_T1_B2  seq_R01_R03_t3  -1
    x_R03_T1_B2  seq_R01_R03_t4  -1
    x_R03_T1_B2  seq_R03_R04_t4  1
    x_R03_T1_B2  seq_R03_R04_t5  1
    x_R04_T2_B1  Obj       1136.7589833547038
    x_R04_T2_B1  once_R04  1
    x_R04_T2_B1  slot_T2_B1  1
    x_R04_T1_A2  Obj       1536.8119778062717
    x_R04_T1_A2  once_R04  1
    x_R04_T1_A2  slot_T1_A2  1
    x_R04_T1_A2  seq_R03_R04_t4  -1
    x_R04_T2_A2  Obj       1536.8119778062717
    x_R04_T2_A2  once_R04  1
    x_R04_T2_A2  slot_T2_A2  1
    x_R04_T2_A2  seq_R03_R04_t4  -1
    x_R04_T1_B2  Obj       1936.8649722578396
    x_R04_T1_B2  once_R04  1
    x_R04_T1_B2  slot_T1_B2  1
    x_R04_T1_B2  seq_R03_R04_t4  -1
    x_R04_T1_B2  seq_R03_R04_t5  -1
    x_R04_T1_B2  seq_R04_R05_t5  1
    x_R04_T2_B2  Obj       1936.8649722578396
    x_R04_T2_B2  once_R04  1
    x_R04_T2_B2  slot_T2_B2  1
    x_R04_T2_B2  seq_R03_R04_t4  -1
    x_R04_T2_B2  seq_R03_R04_t5  -1
    x_R04_T2_B2  seq_R04_R05_t5  1
    x_R05_T1_A2  Obj       1536.8119778062717
    x_R05_T1_A2  once_R05  1
    x_R05_T1_A2  slot_T1_A2  1
    x_R05_T2_A2  Obj       1536.8119778062717
    x_R05_T2_A2  once_R05  1
    x_R05_T2_A2  slot_T2_A2  1
    x_R05_T1_B2  Obj       1936.8649722578396
    x_R05_T1_B2  once_R05  1
    x_R05_T1_B2  slot_T1_B2  1
    x_R05_T1_B2  seq_R04_R05_t5  -1
    x_R05_T1_B2  seq_R05_R06_t5  1
    x_R05_T2_B2  Obj       1936.8649722578396
    x_R05_T2_B2  once_R05  1
    x_R05_T2_B2  slot_T2_B2  1
    x_R05_T2_B2  seq_R04_R05_t5  -1
    x_R05_T2_B2  seq_R05_R06_t5  1
    x_R05_T1_A3  Obj       2336.9179667094077
    x_R05_T1_A3  once_R05  1
    x_R05_T1_A3  slot_T1_A3  1
    x_R05_T1_A3  seq_R04_R05_t5  -1
    x_R05_T1_A3  seq_R05_R06_t5  1
    x_R05_T1_A3  seq_R05_R06_t6  1
    x_R05_T2_A3  Obj       2336.9179667094077
    x_R05_T2_A3  once_R05  1
    x_R05_T2_A3  slot_T2_A3  1
    x_R05_T2_A3  seq_R04_R05_t5  -1
    x_R05_T2_A3  seq_R05_R06_t5  1
    x_R05_T2_A3  seq_R05_R06_t6  1
    x_R06_T1_A2  Obj       1469.3119778062717
    x_R06_T1_A2  once_R06  1
    x_R06_T1_A2  slot_T1_A2  1
    x_R06_T2_A2  Obj       1469.3119778062717
    x_R06_T2_A2  once_R06  1
    x_R06_T2_A2  slot_T2_A2  1
    x_R06_T1_B2  Obj       1869.3649722578396
    x_R06_T1_B2  once_R06  1
    x_R06_T1_B2  slot_T1_B2  1
    x_R06_T1_B2  seq_R05_R06_t5  -1
    x_R06_T1_B2  seq_R06_R07_t5  1
    x_R06_T2_B2  Obj       1869.3649722578396
    x_R06_T2_B2  once_R06  1
    x_R06_T2_B2  slot_T2_B2  1
    x_R06_T2_B2  seq_R05_R06_t5  -1
    x_R06_T2_B2  seq_R06_R07_t5  1
    x_R06_T1_A3  Obj       2269.4179667094077
    x_R06_T1_A3  once_R06  1
    x_R06_T1_A3  slot_T1_A3  1
    x_R06_T1_A3  seq_R05_R06_t5  -1
    x_R06_T1_A3  seq_R05_R06_t6  -1
    x_R06_T1_A3  seq_R06_R07_t5  1
    x_R06_T1_A3  seq_R06_R07_t6  1
    x_R06_T2_A3  Obj       2269.4179667094077
    x_R06_T2_A3  once_R06  1
    x_R06_T2_A3  slot_T2_A3  1
    x_R06_T2_A3  seq_R05_R06_t5  -1
    x_R06_T2_A3  seq_R05_R06_t6  -1
    x_R06_T2_A3  seq_R06_R07_t5  1
    x_R06_T2_A3  seq_R06_R07_t6  1
    x_R07_T1_A2  Obj       1469.3119778062717
    x_R07_T1_A2  once_R07  1
    x_R07_T1_A2  slot_T1_A2  1
    x_R07_T2_A2  Obj       1469.3119778062717
    x_R07_T2_A2  once_R07  1
    x_R07_T2_A2  slot_T2_A2  1
    x_R07_T1_B2  Obj       1869.3649722578396
    x_R07_T1_B2  once_R07  1
    x_R07_T1_B2  slot_T1_B2  1
    x_R07_T1_B2  seq_R06_R07_t5  -1
    x_R07_T2_B2  Obj       1869.3649722578396
    x_R07_T2_B2  once_R07  1
    x_R07_T2_B2  slot_T2_B2  1
    x_R07_T2_B2  seq_R06_R07_t5  -1
    x_R07_T1_A3  Obj       2269.4179667094077
    x_R07_T1_A3  once_R07  1
    x_R07_T1_A3  slot_T1_A3  1
    x_R07_T1_A3  seq_R06_R07_t5  -1
    x_R07_T1_A3  seq_R06_R07_t6  -1
    x_R07_T2_A3  Obj       2269.4179667094077
    x_R07_T2_A3  once_R07  1
    x_R07_T2_A3  slot_T2_A3  1
    x_R07_T2_A3  seq_R06_R07_t5  -1
    x_R07_T2_A3  seq_R06_R07_t6  -1
    x_R07_T1_B3  Obj       2669.4709611609755
    x_R07_T1_B3  once_R07  1
    x_R07_T1_B3  seq_R06_R07_t5  -1
    x_R07_T1_B3  seq_R06_R07_t6  -1
    x_R07_T2_B3  Obj       2669.4709611609755
    x_R07_T2_B3  once_R07  1
    x_R07_T2_B3  seq_R06_R07_t5  -1
    x_R07_T2_B3  seq_R06_R07_t6  -1
    x_R08_T1_A1  Obj       779.50598890313586
    x_R08_T1_A1  once_R08  1
    x_R08_T1_A1  slot_T1_A1  1
    x_R08_T2_A1  Obj       779.50598890313586
    x_R08_T2_A1  once_R08  1
    x_R08_T2_A1  slot_T2_A1  1
    x_R08_T1_B1  Obj       1179.558983354704
    x_R08_T1_B1  once_R08  1
    x_R08_T1_B1  slot_T1_B1  1
    x_R08_T1_B1  seq_R08_R09_t3  1
    x_R08_T2_B1  Obj       1179.558983354704
    x_R08_T2_B1  once_R08  1
    x_R08_T2_B1  slot_T2_B1  1
    x_R08_T2_B1  seq_R08_R09_t3  1
    x_R08_T1_A2  Obj       1579.6119778062719
    x_R08_T1_A2  once_R08  1
    x_R08_T1_A2  slot_T1_A2  1
    x_R08_T1_A2  seq_R08_R09_t3  1
    x_R08_T1_A2  seq_R08_R09_t4  1
    x_R08_T2_A2  Obj       1579.6119778062719
    x_R08_T2_A2  once_R08  1
    x_R08_T2_A2  slot_T2_A2  1
    x_R08_T2_A2  seq_R08_R09_t3  1
    x_R08_T2_A2  seq_R08_R09_t4  1
    x_R09_T1_A1  Obj       779.50598890313586
    x_R09_T1_A1  once_R09  1
    x_R09_T1_A1  slot_T1_A1  1
    x_R09_T2_A1  Obj       779.50598890313586
    x_R09_T2_A1  once_R09  1
    x_R09_T2_A1  slot_T2_A1  1
    x_R09_T1_B1  Obj       1179.558983354704
    x_R09_T1_B1  once_R09  1
    x_R09_T1_B1  slot_T1_B1  1
    x_R09_T1_B1  seq_R08_R09_t3  -1
    x_R09_T1_B1  seq_R09_R02_t3  1
    x_R09_T2_B1  Obj       1179.558983354704
    x_R09_T2_B1  once_R09  1
    x_R09_T2_B1  slot_T2_B1  1
    x_R09_T2_B1  seq_R08_R09_t3  -1
    x_R09_T2_B1  seq_R09_R02_t3  1
    x_R09_T1_A2  Obj       1579.6119778062719
    x_R09_T1_A2  once_R09  1
    x_R09_T1_A2  slot_T1_A2  1
    x_R09_T1_A2  seq_R08_R09_t3  -1
    x_R09_T1_A2  seq_R08_R09_t4  -1
    x_R09_T1_A2  seq_R09_R02_t3  1
    x_R09_T1_A2  seq_R09_R02_t4  1
    x_R09_T2_A2  Obj       1579.6119778062719
    x_R09_T2_A2  once_R09  1
    x_R09_T2_A2  slot_T2_A2  1
    x_R09_T2_A2  seq_R08_R09_t3  -1
    x_R09_T2_A2  seq_R08_R09_t4  -1
    x_R09_T2_A2  seq_R09_R02_t3  1
    x_R09_T2_A2  seq_R09_R02_t4  1
    x_R10_T1_A1  Obj       779.50598890313586
    x_R10_T1_A1  once_R10  1
    x_R10_T1_A1  slot_T1_A1  1
    x_R10_T2_A1  Obj       779.50598890313586
    x_R10_T2_A1  once_R10  1
    x_R10_T2_A1  slot_T2_A1  1
    x_R11_T1_A1  Obj       779.50598890313586
    x_R11_T1_A1  once_R11  1
    x_R11_T1_A1  slot_T1_A1  1
    x_R11_T2_A1  Obj       779.50598890313586
    x_R11_T2_A1  once_R11  1
    x_R11_T2_A1  slot_T2_A1  1
    x_R12_T1_A4  Obj       1127.1239556125433
    x_R12_T1_A4  once_R12  1
    x_R12_T2_A4  Obj       1127.1239556125433
    x_R12_T2_A4  once_R12  1
    x_R12_T1_A5  Obj       1927.2299445156791
    x_R12_T1_A5  once_R12  1
    x_R12_T2_A5  Obj       1927.2299445156791
    x_R12_T2_A5  once_R12  1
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
    RHS_V     slot_T1_A1  1
    RHS_V     slot_T2_A1  1
    RHS_V     slot_T1_B1  1
    RHS_V     slot_T2_B1  1
    RHS_V     slot_T1_A2  1
    RHS_V     slot_T2_A2  1
    RHS_V     slot_T1_B2  1
    RHS_V     slot_T2_B2  1
    RHS_V     slot_T1_A3  1
    RHS_V     slot_T2_A3  1
BOUNDS
 BV BOUND     x_R01_T1_A1
 BV BOUND     x_R01_T1_B1
 BV BOUND     x_R01_T1_A2
 BV BOUND     x_R01_T2_A2
 BV BOUND     x_R02_T1_A1
 BV BOUND     x_R02_T1_A2
 BV BOUND     x_R02_T2_A2
 BV BOUND     x_R03_T1_A1
 BV BOUND     x_R03_T1_B1
 BV BOUND     x_R03_T1_A2
 BV BOUND     x_R03_T2_A2
 BV BOUND     x_R03_T1_B2
 BV BOUND     x_R04_T2_B1
 BV BOUND     x_R04_T1_A2
 BV BOUND     x_R04_T2_A2
 BV BOUND     x_R04_T1_B2
 BV BOUND     x_R04_T2_B2
 BV BOUND     x_R05_T1_A2
 BV BOUND     x_R05_T2_A2
 BV BOUND     x_R05_T1_B2
 BV BOUND     x_R05_T2_B2
 BV BOUND     x_R05_T1_A3
 BV BOUND     x_R05_T2_A3
 BV BOUND     x_R06_T1_A2
 BV BOUND     x_R06_T2_A2
 BV BOUND     x_R06_T1_B2
 BV BOUND     x_R06_T2_B2
 BV BOUND     x_R06_T1_A3
 BV BOUND     x_R06_T2_A3
 BV BOUND     x_R07_T1_A2
 BV BOUND     x_R07_T2_A2
 BV BOUND     x_R07_T1_B2
 BV BOUND     x_R07_T2_B2
 BV BOUND     x_R07_T1_A3
 BV BOUND     x_R07_T2_A3
 BV BOUND     x_R07_T1_B3
 BV BOUND     x_R07_T2_B3
 BV BOUND     x_R08_T1_A1
 BV BOUND     x_R08_T2_A1
 BV BOUND     x_R08_T1_B1
 BV BOUND     x_R08_T2_B1
 BV BOUND     x_R08_T1_A2
 BV BOUND     x_R08_T2_A2
 BV BOUND     x_R09_T1_A1
 BV BOUND     x_R09_T2_A1
 BV BOUND     x_R09_T1_B1
 BV BOUND     x_R09_T2_B1
 BV BOUND     x_R09_T1_A2
 BV BOUND     x_R09_T2_A2
 BV BOUND     x_R10_T1_A1
 BV BOUND     x_R10_T2_A1
 BV BOUND     x_R11_T1_A1
 BV BOUND     x_R11_T2_A1
 BV BOUND     x_R12_T1_A4
 BV BOUND     x_R12_T2_A4
 BV BOUND     x_R12_T1_A5
 BV BOUND     x_R12_T2_A5
ENDATA

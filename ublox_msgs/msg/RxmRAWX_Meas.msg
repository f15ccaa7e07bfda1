# One measurement block of ublox_msgs/RxmRAWX (one signal of one satellite).
# Wire-identical to ublox_msgs/RxmRAWX_Meas of the ublox driver 1.5.0 (ROS Noetic), MD5 d6a580262875bf83a377ba14dcdd659f.
# Do not edit the fields or constants: their names, types and order make the MD5.

float64 prMes           # pseudorange [m]
float64 cpMes           # carrier phase [cycles]
float32 doMes           # Doppler, positive for approaching satellites [Hz]
uint8 gnssId            # GNSS identifier (0 GPS, 1 SBAS, 2 Galileo, 3 BeiDou, 5 QZSS, 6 GLONASS)
uint8 svId              # satellite number within its GNSS
uint8 reserved0         # on UBX protocol 27 and later the signal identifier (sigId)
uint8 freqId            # GLONASS only: frequency slot + 7 (0..13)
uint16 locktime         # carrier phase lock time, at most 64500 [ms]
int8 cno                # carrier-to-noise density ratio [dB-Hz]
uint8 prStdev           # pseudorange standard deviation, 0.01 * 2^n [m]
uint8 cpStdev           # carrier phase standard deviation, 0.004 * n (15: invalid) [cycles]
uint8 doStdev           # Doppler standard deviation, 0.002 * 2^n [Hz]

uint8 trkStat           # tracking status bits
uint8 TRK_STAT_PR_VALID = 1       # pseudorange valid
uint8 TRK_STAT_CP_VALID = 2       # carrier phase valid
uint8 TRK_STAT_HALF_CYC = 4       # half-cycle ambiguity resolved
uint8 TRK_STAT_SUB_HALF_CYC = 8   # half cycle subtracted from the phase

uint8 reserved1         # reserved

# UBX-RXM-RAWX (class 0x02, id 0x15): one epoch of multi-GNSS raw measurements.
# Wire-identical to ublox_msgs/RxmRAWX of the ublox driver 1.5.0 (ROS Noetic), MD5 a2df4b27b6a2a1565e42f5669dbb11b5.
# Do not edit the fields or constants: their names, types and order make the MD5.

uint8 CLASS_ID = 2
uint8 MESSAGE_ID = 21

float64 rcvTOW          # receiver time of week of the measurements, about aligned to GPS time [s]
uint16 week             # GPS week of the receiver time [weeks]
int8 leapS              # GPS - UTC leap seconds as the receiver knows them [s]
uint8 numMeas           # number of measurement blocks that follow
uint8 recStat           # receiver tracking status bits
uint8 REC_STAT_LEAP_SEC = 1   # leapS is determined
uint8 REC_STAT_CLK_RESET = 2  # a receiver clock reset (whole milliseconds) was applied
uint8 version           # message version (1)
uint8[2] reserved1      # reserved

RxmRAWX_Meas[] meas

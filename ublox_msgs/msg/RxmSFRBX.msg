# UBX-RXM-SFRBX (class 0x02, id 0x13): one broadcast navigation subframe (or string, or page) of one signal.
# Wire-identical to ublox_msgs/RxmSFRBX of the ublox driver 1.5.0 (ROS Noetic), MD5 c76473d828cc8e80de3a2d83cd6b9dff.
# Do not edit the fields or constants: their names, types and order make the MD5.

uint8 CLASS_ID = 2
uint8 MESSAGE_ID = 19

uint8 gnssId            # GNSS identifier
uint8 svId              # satellite number within its GNSS
uint8 reserved0         # on UBX protocol 27 and later the signal identifier (sigId)
uint8 freqId            # GLONASS only: frequency slot + 7 (0..13)
uint8 numWords          # number of 32-bit data words
uint8 chn               # tracking channel
uint8 version           # message version (2)
uint8 reserved1         # reserved

uint32[] dwrd           # the data words, numWords of them

#include "rfgo/gnss/gnss_constants.h"

#include "rfgo/common/geodesy.h"

namespace rfgo::gnss {

OrbitConstants orbitConstants(Constellation constellation) {
  switch (constellation) {
    case Constellation::kGalileo:
      return {3.986004418e14, geodesy::Wgs84::kEarthRotationRateRadPerS};
    case Constellation::kBeidou:
      return {3.986004418e14, 7.2921150e-5};
    case Constellation::kGlonass:
      return {3.9860044e14, 7.292115e-5};
    case Constellation::kGps:
    case Constellation::kQzss:
    default:
      return {3.986005e14, geodesy::Wgs84::kEarthRotationRateRadPerS};
  }
}

double signalFrequencyHz(Constellation constellation, const std::string& signal_code, int glonass_frequency_channel) {
  if (signal_code.empty()) return 0.0;
  const char band = signal_code[0];
  const char attribute = signal_code.size() > 1 ? signal_code[1] : ' ';
  switch (constellation) {
    case Constellation::kGps:
    case Constellation::kQzss:
    case Constellation::kSbas:
      if (band == '1') return kGpsL1FrequencyHz;
      if (band == '2') return kGpsL2FrequencyHz;
      if (band == '5') return kGpsL5FrequencyHz;
      if (band == '6') return kGalileoE6FrequencyHz;  // QZSS L6
      return 0.0;
    case Constellation::kGalileo:
      if (band == '1') return kGpsL1FrequencyHz;
      if (band == '5') return kGpsL5FrequencyHz;
      if (band == '7') return kGalileoE5bFrequencyHz;
      if (band == '8') return 1191.795e6;
      if (band == '6') return kGalileoE6FrequencyHz;
      return 0.0;
    case Constellation::kBeidou:
      if (band == '2') return kBeidouB1iFrequencyHz;
      if (band == '1') {
        // RINEX 3.02 wrote B1I as C1I/C1Q; B1C is 1D/1P/1X (RINEX 3.04).
        return (attribute == 'I' || attribute == 'Q') ? kBeidouB1iFrequencyHz : kGpsL1FrequencyHz;
      }
      if (band == '5') return kGpsL5FrequencyHz;
      if (band == '7') return kGalileoE5bFrequencyHz;
      if (band == '8') return 1191.795e6;
      if (band == '6') return kBeidouB3FrequencyHz;
      return 0.0;
    case Constellation::kGlonass:
      if (band == '1') return kGlonassG1BaseFrequencyHz + glonass_frequency_channel * kGlonassG1ChannelStepHz;
      if (band == '2') return kGlonassG2BaseFrequencyHz + glonass_frequency_channel * kGlonassG2ChannelStepHz;
      if (band == '3') return 1202.025e6;
      if (band == '4') return 1600.995e6;
      if (band == '6') return 1248.06e6;
      return 0.0;
    case Constellation::kNavic:
      if (band == '5') return kGpsL5FrequencyHz;
      if (band == '9') return 2492.028e6;
      return 0.0;
  }
  return 0.0;
}

}  // namespace rfgo::gnss

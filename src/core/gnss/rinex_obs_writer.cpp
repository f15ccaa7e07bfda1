#include "rfgo/gnss/rinex_obs_writer.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "rinex_text.h"

namespace rfgo::gnss {
namespace {

using rinex_text::format;
using rinex_text::headerLine;

constexpr double kMaxF143 = 9999999999.999;  // largest magnitude an F14.3 field holds

// Time rounded to 100 ns, the resolution of the epoch record.
GnssTime roundTo100Nanoseconds(const GnssTime& time) {
  const double fraction = std::round(time.fractionSeconds() * 1e7) / 1e7;
  return GnssTime(time.wholeSeconds(), fraction);
}

std::string systemDescription(char system) {
  switch (system) {
    case 'G': return "G: GPS";
    case 'R': return "R: GLONASS";
    case 'E': return "E: GALILEO";
    case 'C': return "C: BEIDOU";
    case 'J': return "J: QZSS";
    case 'S': return "S: SBAS";
    case 'I': return "I: IRNSS";
    default: return "M: MIXED";
  }
}

std::string timeLine(const GnssTime& time, TimeSystem system, int leap) {
  const CalendarTime c = roundTo100Nanoseconds(time).toCalendar(system, leap);
  return format("%6d%6d%6d%6d%6d%13.7f     %s", c.year, c.month, c.day, c.hour, c.minute, c.second,
                timeSystemName(system).c_str());
}

std::string utcNowText() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y%m%d %H%M%S UTC", &utc);
  return text;
}

}  // namespace

void setObservationTypesFromEpochs(const std::vector<ObservationEpoch>& epochs, RinexObservationHeader* header) {
  std::map<Constellation, std::set<std::pair<std::string, char>>> present;  // (code, kind order)
  for (const ObservationEpoch& epoch : epochs) {
    for (const SatelliteObservation& satellite : epoch.satellites) {
      auto& set = present[satellite.satellite.constellation];
      for (const SignalObservation& signal : satellite.signals) {
        if (signal.code.size() != 2) continue;
        if (std::isfinite(signal.pseudorange_m)) set.insert({signal.code, 0});
        if (std::isfinite(signal.carrier_phase_cycles)) set.insert({signal.code, 1});
        if (std::isfinite(signal.doppler_hz)) set.insert({signal.code, 2});
        if (std::isfinite(signal.cn0_dbhz)) set.insert({signal.code, 3});
      }
    }
  }
  static const char kKinds[4] = {'C', 'L', 'D', 'S'};
  for (const auto& [system, set] : present) {
    std::vector<std::string>& types = header->observation_types[system];
    types.clear();
    for (const auto& [code, kind] : set) types.push_back(std::string(1, kKinds[static_cast<int>(kind)]) + code);
  }
}

struct RinexObservationWriter::Impl {
  std::ostream& stream;
  RinexObservationHeader header;
  bool header_written = false;
  std::size_t epochs = 0;
  std::size_t not_written = 0;
  int leap = kCurrentGpsMinusUtcSeconds;

  Impl(std::ostream& output, const RinexObservationHeader& file_header) : stream(output), header(file_header) {
    header.version = 3.04;
    // Keep only valid RINEX 3 types (a header read from RINEX 2 has "" for unmapped types) and drop systems
    // left without any.
    for (auto it = header.observation_types.begin(); it != header.observation_types.end();) {
      std::vector<std::string>& types = it->second;
      types.erase(std::remove_if(types.begin(), types.end(),
                                 [](const std::string& type) {
                                   return type.size() != 3 || std::string("CLDS").find(type[0]) == std::string::npos;
                                 }),
                  types.end());
      it = types.empty() ? header.observation_types.erase(it) : std::next(it);
    }
  }

  void writeHeader(const GnssTime* first_epoch) {
    const LeapSecondTable table;
    const GnssTime reference = header.has_first_observation ? header.first_observation
                                                            : (first_epoch ? *first_epoch : GnssTime());
    leap = header.leap_seconds >= 0 ? header.leap_seconds : table.gpsMinusUtcAtGps(reference);
    char system = header.file_system;
    if (header.observation_types.size() > 1) system = 'M';
    if (header.observation_types.size() == 1) system = constellationLetter(header.observation_types.begin()->first);
    std::string out;
    out += headerLine(format("%9.2f%11s%-20s%-20s", 3.04, "", "OBSERVATION DATA", systemDescription(system).c_str()),
                      "RINEX VERSION / TYPE");
    out += headerLine(format("%-20.20s%-20.20s%-20.20s", header.program.c_str(), header.run_by.c_str(),
                             utcNowText().c_str()),
                      "PGM / RUN BY / DATE");
    for (const std::string& comment : header.comments) out += headerLine(comment.substr(0, 60), "COMMENT");
    out += headerLine(header.marker_name.substr(0, 60), "MARKER NAME");
    out += headerLine("NON_GEODETIC", "MARKER TYPE");
    out += headerLine(format("%-20.20s%-40.40s", header.observer.c_str(), header.agency.c_str()), "OBSERVER / AGENCY");
    out += headerLine(format("%-20.20s%-20.20s%-20.20s", header.receiver_number.c_str(), header.receiver_type.c_str(),
                             header.receiver_version.c_str()),
                      "REC # / TYPE / VERS");
    out += headerLine(format("%-20.20s%-20.20s", header.antenna_number.c_str(), header.antenna_type.c_str()),
                      "ANT # / TYPE");
    const Eigen::Vector3d& p = header.approximate_position_m;
    out += headerLine(format("%14.4f%14.4f%14.4f", p.x(), p.y(), p.z()), "APPROX POSITION XYZ");
    const Eigen::Vector3d& d = header.antenna_delta_hen_m;
    out += headerLine(format("%14.4f%14.4f%14.4f", d.x(), d.y(), d.z()), "ANTENNA: DELTA H/E/N");
    for (const auto& [constellation, types] : header.observation_types) {
      std::string line = format("%c  %3zu", constellationLetter(constellation), types.size());
      for (std::size_t i = 0; i < types.size(); ++i) {
        if (i > 0 && i % 13 == 0) {
          out += headerLine(line, "SYS / # / OBS TYPES");
          line = "      ";
        }
        line += " " + types[i];
      }
      out += headerLine(line, "SYS / # / OBS TYPES");
    }
    if (header.interval_s > 0.0) out += headerLine(format("%10.3f", header.interval_s), "INTERVAL");
    out += headerLine(timeLine(reference, header.time_system, leap), "TIME OF FIRST OBS");
    if (header.has_last_observation) {
      out += headerLine(timeLine(header.last_observation, header.time_system, leap), "TIME OF LAST OBS");
    }
    if (header.observation_types.count(Constellation::kGlonass) > 0) {
      const auto& channels = header.glonass_frequency_channels;
      std::string line = format("%3zu ", channels.size());
      std::size_t on_line = 0;
      for (const auto& [slot, channel] : channels) {
        if (on_line == 8) {
          out += headerLine(line, "GLONASS SLOT / FRQ #");
          line = "    ";
          on_line = 0;
        }
        line += format("R%02d %2d ", slot, channel);
        ++on_line;
      }
      out += headerLine(line, "GLONASS SLOT / FRQ #");
      out += headerLine(" C1C    0.000 C1P    0.000 C2C    0.000 C2P    0.000", "GLONASS COD/PHS/BIS");
    }
    if (header.leap_seconds >= 0) out += headerLine(format("%6d", header.leap_seconds), "LEAP SECONDS");
    out += headerLine("", "END OF HEADER");
    stream << out;
    header_written = true;
  }

  void write(const ObservationEpoch& epoch) {
    if (!header_written) writeHeader(&epoch.time);
    const CalendarTime c = roundTo100Nanoseconds(epoch.time).toCalendar(header.time_system, leap);
    std::string out = format("> %4d %02d %02d %02d %02d%11.7f  %1d%3zu", c.year, c.month, c.day, c.hour, c.minute,
                             c.second, epoch.epoch_flag, epoch.satellites.size());
    if (std::isfinite(epoch.receiver_clock_offset_s)) {
      out += format("      %15.12f", epoch.receiver_clock_offset_s);
    }
    out += "\n";
    for (const SatelliteObservation& satellite : epoch.satellites) {
      const std::vector<std::string>& types = header.typesOf(satellite.satellite.constellation);
      std::string line = satellite.satellite.toString();
      std::size_t written = 0;
      for (const std::string& type : types) {
        const SignalObservation* signal = type.size() == 3 ? satellite.findSignal(type.substr(1)) : nullptr;
        double value = kNotAvailable;
        int lli = 0, ssi = 0;
        if (signal) {
          switch (type[0]) {
            case 'C': value = signal->pseudorange_m; ssi = signal->signal_strength_indicator; break;
            case 'L': value = signal->carrier_phase_cycles; lli = signal->loss_of_lock_flags; break;
            case 'D': value = signal->doppler_hz; break;
            case 'S': value = signal->cn0_dbhz; break;
            default: break;
          }
        }
        if (!std::isfinite(value)) {
          line += std::string(16, ' ');
          continue;
        }
        if (std::abs(value) > kMaxF143) {
          ++not_written;
          line += std::string(16, ' ');
          continue;
        }
        line += format("%14.3f", value);
        line += lli > 0 && lli <= 9 ? static_cast<char>('0' + lli) : ' ';
        line += ssi > 0 && ssi <= 9 ? static_cast<char>('0' + ssi) : ' ';
        ++written;
      }
      for (const SignalObservation& signal : satellite.signals) {  // signals the header has no type for
        for (const char kind : {'C', 'L', 'D', 'S'}) {
          const double value = kind == 'C' ? signal.pseudorange_m
                               : kind == 'L' ? signal.carrier_phase_cycles
                               : kind == 'D' ? signal.doppler_hz : signal.cn0_dbhz;
          bool declared = false;
          for (const std::string& type : types) declared = declared || type == std::string(1, kind) + signal.code;
          if (std::isfinite(value) && !declared) ++not_written;
        }
      }
      (void)written;
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out += line + "\n";
    }
    stream << out;
    ++epochs;
  }
};

RinexObservationWriter::RinexObservationWriter(std::ostream& stream, const RinexObservationHeader& header)
    : impl_(std::make_unique<Impl>(stream, header)) {}
RinexObservationWriter::~RinexObservationWriter() = default;
void RinexObservationWriter::write(const ObservationEpoch& epoch) { impl_->write(epoch); }
void RinexObservationWriter::finish() {
  if (!impl_->header_written) impl_->writeHeader(nullptr);
  impl_->stream.flush();
}
std::size_t RinexObservationWriter::epochsWritten() const { return impl_->epochs; }
std::size_t RinexObservationWriter::valuesNotWritten() const { return impl_->not_written; }

void writeRinexObservationFile(const std::string& path, const RinexObservationHeader& header,
                               const std::vector<ObservationEpoch>& epochs) {
  RinexObservationHeader file_header = header;
  RinexObservationHeader derived;
  setObservationTypesFromEpochs(epochs, &derived);
  for (const auto& [system, types] : derived.observation_types) {
    if (file_header.typesOf(system).empty()) file_header.observation_types[system] = types;
  }
  if (!epochs.empty()) {  // only the systems that have observations
    for (auto it = file_header.observation_types.begin(); it != file_header.observation_types.end();) {
      it = derived.observation_types.count(it->first) ? std::next(it) : file_header.observation_types.erase(it);
    }
  }
  for (const ObservationEpoch& epoch : epochs) {  // GLONASS channels the header does not give
    for (const SatelliteObservation& satellite : epoch.satellites) {
      if (satellite.satellite.constellation == Constellation::kGlonass) {
        file_header.glonass_frequency_channels.emplace(satellite.satellite.prn, satellite.glonass_frequency_channel);
      }
    }
  }
  if (!epochs.empty()) {
    file_header.has_first_observation = true;
    file_header.first_observation = epochs.front().time;
    file_header.has_last_observation = true;
    file_header.last_observation = epochs.back().time;
  }
  std::ofstream stream(path, std::ios::binary);
  if (!stream) throw std::runtime_error("cannot write " + path);
  RinexObservationWriter writer(stream, file_header);
  for (const ObservationEpoch& epoch : epochs) writer.write(epoch);
  writer.finish();
  if (!stream) throw std::runtime_error("error while writing " + path);
}

}  // namespace rfgo::gnss

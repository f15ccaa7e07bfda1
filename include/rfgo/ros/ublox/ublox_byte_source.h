#pragma once
/// @file ublox_byte_source.h
/// Where rfgo_ublox_node's bytes come from, named by a URL:
///   serial:///dev/ttyACM0   a serial device (termios: raw 8N1, no flow control, the given baud rate); a USB
///                           CDC device (ttyACM) ignores the rate. A pseudo-terminal works the same way.
///   tcp://host:port         a TCP stream, e.g. RTKLIB `str2str -in serial://... -out tcpsvr://:5000`
///   file:///path/log.ubx    a recorded log (the node paces it by the RAWX time tags)
/// A source that cannot be opened (device not plugged, server not up) is retried by the caller. No ROS here.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace rfgo::ros_adapter {

enum class ByteSourceKind : std::uint8_t { kSerial, kTcp, kFile };

struct ByteSourceAddress {
  ByteSourceKind kind = ByteSourceKind::kSerial;
  std::string path;   ///< serial device or file path
  std::string host;   ///< tcp
  int port = 0;       ///< tcp
};

/// Parses a source URL; false (with error) for an unknown scheme, an empty path or a bad port.
bool parseByteSourceAddress(const std::string& url, ByteSourceAddress* address, std::string* error);

/// A byte stream. read() waits at most timeout_ms; write() sends configuration messages (serial and TCP).
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// Bytes read (> 0), 0 on timeout, -1 at the end of the stream or on an error (see error()).
  virtual long read(std::uint8_t* buffer, std::size_t size, int timeout_ms) = 0;
  /// False when the bytes could not all be written (files are read-only: always false).
  virtual bool write(const std::uint8_t* data, std::size_t size) = 0;
  virtual bool writable() const = 0;
  const std::string& error() const { return error_; }

 protected:
  std::string error_;
};

/// Opens the source; nullptr (with error) when it cannot be opened now. baud_rate: serial only, one of the
/// standard rates 4800 ... 921600.
std::unique_ptr<ByteSource> openByteSource(const ByteSourceAddress& address, int baud_rate, std::string* error);

}  // namespace rfgo::ros_adapter

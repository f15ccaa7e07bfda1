#include "rfgo/ros/ublox/ublox_byte_source.h"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace rfgo::ros_adapter {
namespace {

std::string systemError(const std::string& what) { return what + ": " + std::strerror(errno); }

/// A file descriptor (serial device or socket) read with poll().
class DescriptorSource : public ByteSource {
 public:
  explicit DescriptorSource(int descriptor) : descriptor_(descriptor) {}
  ~DescriptorSource() override { ::close(descriptor_); }
  long read(std::uint8_t* buffer, std::size_t size, int timeout_ms) override {
    pollfd request{descriptor_, POLLIN, 0};
    const int ready = ::poll(&request, 1, timeout_ms);
    if (ready == 0) return 0;
    if (ready < 0) {
      if (errno == EINTR) return 0;
      error_ = systemError("poll");
      return -1;
    }
    const ssize_t got = ::read(descriptor_, buffer, size);
    if (got > 0) return got;
    if (got < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
    error_ = got == 0 ? "end of stream (device closed or peer disconnected)" : systemError("read");
    return -1;
  }
  bool write(const std::uint8_t* data, std::size_t size) override {
    std::size_t done = 0;
    while (done < size) {
      const ssize_t wrote = ::write(descriptor_, data + done, size - done);
      if (wrote < 0 && errno == EINTR) continue;
      if (wrote <= 0) {
        error_ = systemError("write");
        return false;
      }
      done += static_cast<std::size_t>(wrote);
    }
    return true;
  }
  bool writable() const override { return true; }

 private:
  int descriptor_;
};

class FileSource : public ByteSource {
 public:
  explicit FileSource(const std::string& path) : stream_(path, std::ios::binary) {}
  bool good() const { return stream_.good(); }
  long read(std::uint8_t* buffer, std::size_t size, int) override {
    stream_.read(reinterpret_cast<char*>(buffer), static_cast<std::streamsize>(size));
    const std::streamsize got = stream_.gcount();
    if (got > 0) return got;
    error_ = "end of file";
    return -1;
  }
  bool write(const std::uint8_t*, std::size_t) override { return false; }
  bool writable() const override { return false; }

 private:
  std::ifstream stream_;
};

bool baudConstant(int baud_rate, speed_t* speed) {
  switch (baud_rate) {
    case 4800: *speed = B4800; return true;
    case 9600: *speed = B9600; return true;
    case 19200: *speed = B19200; return true;
    case 38400: *speed = B38400; return true;
    case 57600: *speed = B57600; return true;
    case 115200: *speed = B115200; return true;
    case 230400: *speed = B230400; return true;
    case 460800: *speed = B460800; return true;
    case 921600: *speed = B921600; return true;
    default: return false;
  }
}

std::unique_ptr<ByteSource> openSerial(const std::string& path, int baud_rate, std::string* error) {
  speed_t speed;
  if (!baudConstant(baud_rate, &speed)) {
    *error = "unsupported baud rate " + std::to_string(baud_rate);
    return nullptr;
  }
  const int descriptor = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (descriptor < 0) {
    *error = systemError("open " + path);
    return nullptr;
  }
  termios settings{};
  if (::tcgetattr(descriptor, &settings) != 0) {
    *error = systemError("tcgetattr " + path);
    ::close(descriptor);
    return nullptr;
  }
  ::cfmakeraw(&settings);  // raw bytes, 8 data bits, no parity, no echo, no line processing
  settings.c_cflag |= CLOCAL | CREAD;
  settings.c_cflag &= ~(CSTOPB | CRTSCTS);
  settings.c_cc[VMIN] = 0;
  settings.c_cc[VTIME] = 0;
  ::cfsetispeed(&settings, speed);
  ::cfsetospeed(&settings, speed);
  if (::tcsetattr(descriptor, TCSANOW, &settings) != 0) {
    *error = systemError("tcsetattr " + path);
    ::close(descriptor);
    return nullptr;
  }
  return std::make_unique<DescriptorSource>(descriptor);
}

std::unique_ptr<ByteSource> openTcp(const std::string& host, int port, std::string* error) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int status = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (status != 0) {
    *error = "resolve " + host + ": " + ::gai_strerror(status);
    return nullptr;
  }
  int descriptor = -1;
  for (addrinfo* candidate = found; candidate && descriptor < 0; candidate = candidate->ai_next) {
    descriptor = ::socket(candidate->ai_family, candidate->ai_socktype, candidate->ai_protocol);
    if (descriptor >= 0 && ::connect(descriptor, candidate->ai_addr, candidate->ai_addrlen) != 0) {
      *error = systemError("connect " + host + ":" + std::to_string(port));
      ::close(descriptor);
      descriptor = -1;
    }
  }
  ::freeaddrinfo(found);
  if (descriptor < 0) return nullptr;
  return std::make_unique<DescriptorSource>(descriptor);
}

}  // namespace

bool parseByteSourceAddress(const std::string& url, ByteSourceAddress* address, std::string* error) {
  const std::size_t separator = url.find("://");
  const std::string scheme = separator == std::string::npos ? "" : url.substr(0, separator);
  const std::string rest = separator == std::string::npos ? url : url.substr(separator + 3);
  *address = ByteSourceAddress();
  if (scheme == "serial" || scheme == "file") {
    address->kind = scheme == "serial" ? ByteSourceKind::kSerial : ByteSourceKind::kFile;
    address->path = rest;
    if (rest.empty()) *error = "no path in '" + url + "'";
    return !rest.empty();
  }
  if (scheme == "tcp") {
    address->kind = ByteSourceKind::kTcp;
    const std::size_t colon = rest.rfind(':');
    address->host = colon == std::string::npos ? "" : rest.substr(0, colon);
    try {
      address->port = colon == std::string::npos ? 0 : std::stoi(rest.substr(colon + 1));
    } catch (const std::exception&) {
      address->port = 0;
    }
    const bool ok = !address->host.empty() && address->port > 0 && address->port < 65536;
    if (!ok) *error = "expected tcp://host:port, got '" + url + "'";
    return ok;
  }
  *error = "unknown source '" + url + "' (serial:///dev/..., tcp://host:port or file:///path)";
  return false;
}

std::unique_ptr<ByteSource> openByteSource(const ByteSourceAddress& address, int baud_rate, std::string* error) {
  switch (address.kind) {
    case ByteSourceKind::kSerial: return openSerial(address.path, baud_rate, error);
    case ByteSourceKind::kTcp: return openTcp(address.host, address.port, error);
    case ByteSourceKind::kFile: {
      auto file = std::make_unique<FileSource>(address.path);
      if (!file->good()) {
        *error = "cannot open " + address.path;
        return nullptr;
      }
      return file;
    }
  }
  return nullptr;
}

}  // namespace rfgo::ros_adapter

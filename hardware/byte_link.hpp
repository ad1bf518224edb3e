#pragma once
/// @file
/// A byte stream to a device: a serial port (termios, raw 8N1), a TCP connection, or one end of a
/// pseudo-terminal. Reads wait at most a given time; writes are whole or throw. Errors name the endpoint.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace stylet {

class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteLink {
 public:
  /// Takes ownership of an open, non-blocking file descriptor.
  ByteLink(int fd, std::string name);
  ~ByteLink();
  ByteLink(const ByteLink&) = delete;
  ByteLink& operator=(const ByteLink&) = delete;

  /// Up to capacity bytes, waiting at most timeout_s for the first; 0 when none came. Throws LinkError when
  /// the other side closed or the link failed.
  std::size_t read(std::uint8_t* buffer, std::size_t capacity, double timeout_s);
  /// All bytes, waiting at most timeout_s in total for the link to take them; throws LinkError otherwise.
  void write(const std::uint8_t* bytes, std::size_t size, double timeout_s = 0.1);
  const std::string& name() const { return name_; }
  int fd() const { return fd_; }

 private:
  int fd_;
  bool socket_ = false;  // sockets are written with MSG_NOSIGNAL: a closed peer is an error, not SIGPIPE
  std::string name_;
};

/// A serial port in raw mode, 8 data bits, no parity, one stop bit, no flow control. Supported baud rates:
/// 9600 to 4000000 (the termios constants). The port is held exclusively while the link lives: a second
/// opener (another host) gets a LinkError naming the holder's process. Throws LinkError.
std::unique_ptr<ByteLink> openSerialPort(const std::string& path, int baud_rate);
/// True for a baud rate openSerialPort supports.
bool supportedBaudRate(int baud_rate);

/// A TCP connection (TCP_NODELAY), within timeout_s. Throws LinkError.
std::unique_ptr<ByteLink> connectTcp(const std::string& host, int port, double timeout_s);

/// Listens on 127.0.0.1 only (a port of 0 picks a free one).
class TcpListener {
 public:
  explicit TcpListener(int port);
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  int port() const { return port_; }
  /// The next connection, or nullptr when none came within timeout_s.
  std::unique_ptr<ByteLink> accept(double timeout_s);
  /// True when a connection waits to be accepted.
  bool pending() const;

 private:
  int fd_ = -1, port_ = 0;
};

/// A pseudo-terminal in raw mode: the device side keeps the master, the host opens slave_path as its serial
/// port. The slave stays open here too, so that a host closing it does not end the master's reads.
class PseudoTerminal {
 public:
  PseudoTerminal();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  const std::string& slavePath() const { return slave_path_; }
  /// The master end as a link (call once).
  std::unique_ptr<ByteLink> takeMaster();

 private:
  int master_ = -1, slave_ = -1;
  std::string slave_path_;
};

}  // namespace stylet

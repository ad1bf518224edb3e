#include "hardware/byte_link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "realtime/monotonic_clock.hpp"

namespace stylet {
namespace {

std::string lastSystemError() { return std::strerror(errno); }

int pollMilliseconds(double timeout_s) {
  if (!(timeout_s > 0.0)) return 0;
  return static_cast<int>(std::ceil(std::min(timeout_s, 3600.0) * 1e3));
}

void setNonBlocking(int fd, const std::string& name) {
  const int flags = fcntl(fd, F_GETFL);
  if (flags < 0 || fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0)
    throw LinkError(name + ": cannot make it non-blocking: " + lastSystemError());
}

// Raw bytes both ways: no echo, no line editing, no character translation, no signals, 8N1.
void makeRaw(int fd, speed_t speed, const std::string& name) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) throw LinkError(name + ": not a terminal: " + lastSystemError());
  cfmakeraw(&t);
  t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (cfsetispeed(&t, speed) != 0 || cfsetospeed(&t, speed) != 0 || tcsetattr(fd, TCSANOW, &t) != 0)
    throw LinkError(name + ": cannot set raw 8N1 mode: " + lastSystemError());
}

struct BaudRate {
  int rate;
  speed_t constant;
};
constexpr BaudRate kBaudRates[] = {{9600, B9600},       {19200, B19200},     {38400, B38400},
                                   {57600, B57600},     {115200, B115200},   {230400, B230400},
                                   {460800, B460800},   {500000, B500000},   {921600, B921600},
                                   {1000000, B1000000}, {2000000, B2000000}, {4000000, B4000000}};

}  // namespace

ByteLink::ByteLink(int fd, std::string name) : fd_(fd), name_(std::move(name)) {
  struct stat info {};
  socket_ = fstat(fd_, &info) == 0 && S_ISSOCK(info.st_mode);
}

ByteLink::~ByteLink() {
  if (fd_ >= 0) close(fd_);
}

std::size_t ByteLink::read(std::uint8_t* buffer, std::size_t capacity, double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  // ppoll: a deadline to the microsecond, so a real-time loop waiting here wakes on time.
  const double wait_s = std::clamp(timeout_s, 0.0, 3600.0);
  timespec wait{static_cast<time_t>(wait_s), static_cast<long>((wait_s - std::floor(wait_s)) * 1e9)};
  const int ready = ppoll(&p, 1, &wait, nullptr);
  if (ready < 0) {
    if (errno == EINTR) return 0;
    throw LinkError(name_ + ": poll failed: " + lastSystemError());
  }
  if (ready == 0) return 0;
  const ssize_t got = ::read(fd_, buffer, capacity);
  if (got > 0) return static_cast<std::size_t>(got);
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // A terminal whose other end went away reads EIO (a hang-up) rather than end of file.
  if (got == 0 || errno == EIO || errno == ECONNRESET)
    throw LinkError(name_ + ": the other side closed the link" +
                    (got == 0 ? "" : " (" + lastSystemError() + ")"));
  throw LinkError(name_ + ": read failed: " + lastSystemError());
}

void ByteLink::write(const std::uint8_t* bytes, std::size_t size, double timeout_s) {
  const double deadline = monotonicSeconds() + timeout_s;
  while (size > 0) {
    const ssize_t sent = socket_ ? ::send(fd_, bytes, size, MSG_NOSIGNAL) : ::write(fd_, bytes, size);
    if (sent > 0) {
      bytes += sent;
      size -= static_cast<std::size_t>(sent);
      continue;
    }
    if (sent < 0 && errno != EAGAIN && errno != EINTR)
      throw LinkError(name_ + ": write failed: " + lastSystemError());
    const double left = deadline - monotonicSeconds();
    if (left <= 0.0)
      throw LinkError(name_ + ": the link took no bytes for " + std::to_string(timeout_s) + " s");
    pollfd p{fd_, POLLOUT, 0};
    poll(&p, 1, pollMilliseconds(left));
  }
}

namespace {

// "process 1234 (stylet)": who holds a lock, for the message that refuses a second host.
std::string describeProcess(pid_t pid) {
  std::string name;
  if (FILE* comm = std::fopen(("/proc/" + std::to_string(pid) + "/comm").c_str(), "r")) {
    char buffer[64] = {};
    if (std::fgets(buffer, sizeof(buffer), comm) != nullptr) name = buffer;
    std::fclose(comm);
  }
  while (!name.empty() && (name.back() == '\n' || name.back() == '\r')) name.pop_back();
  return "process " + std::to_string(pid) + (name.empty() ? "" : " (" + name + ")");
}

// One host per port: a write lock on the device's inode (POSIX record locks hold for root too, and the kernel
// drops them when the holder exits or closes the port). Not TIOCEXCL: root ignores it, and on a
// pseudo-terminal it outlives the holder's close while the master lives, so every later host that is not
// root would get EBUSY from an emulator's port.
void claimExclusively(int fd, const std::string& path) {
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  if (fcntl(fd, F_SETLK, &lock) != 0) {
    if (errno != EACCES && errno != EAGAIN)
      throw LinkError(path + ": cannot lock the port: " + lastSystemError());
    struct flock holder {};
    holder.l_type = F_WRLCK;
    holder.l_whence = SEEK_SET;
    const bool known = fcntl(fd, F_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
    throw LinkError(path + ": in use by another host" + (known ? ", " + describeProcess(holder.l_pid) : "") +
                    "; one host per port");
  }
}

}  // namespace

bool supportedBaudRate(int baud_rate) {
  for (const BaudRate& b : kBaudRates)
    if (b.rate == baud_rate) return true;
  return false;
}

std::unique_ptr<ByteLink> openSerialPort(const std::string& path, int baud_rate) {
  speed_t speed = 0;
  for (const BaudRate& b : kBaudRates)
    if (b.rate == baud_rate) speed = b.constant;
  if (speed == 0) throw LinkError(path + ": unsupported baud rate " + std::to_string(baud_rate));
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw LinkError(path + ": cannot open: " + lastSystemError());
  auto link = std::make_unique<ByteLink>(fd, path);
  claimExclusively(fd, path);
  makeRaw(fd, speed, path);
  tcflush(fd, TCIOFLUSH);  // bytes from before this session are not ours
  return link;
}

std::unique_ptr<ByteLink> connectTcp(const std::string& host, int port, double timeout_s) {
  const std::string name = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int lookup = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (lookup != 0) throw LinkError(name + ": cannot resolve: " + gai_strerror(lookup));
  std::string problem = "no address";
  for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    auto link = std::make_unique<ByteLink>(fd, name);
    if (connect(fd, a->ai_addr, a->ai_addrlen) != 0 && errno != EINPROGRESS) {
      problem = lastSystemError();
      continue;
    }
    pollfd p{fd, POLLOUT, 0};
    int error = 0;
    socklen_t length = sizeof(error);
    if (poll(&p, 1, pollMilliseconds(timeout_s)) != 1) {
      problem = "no answer within " + std::to_string(timeout_s) + " s";
      continue;
    }
    getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
    if (error != 0) {
      problem = std::strerror(error);
      continue;
    }
    const int on = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof(on));  // a frame goes out when it is written
    freeaddrinfo(found);
    return link;
  }
  freeaddrinfo(found);
  throw LinkError(name + ": cannot connect: " + problem);
}

TcpListener::TcpListener(int port) {
  fd_ = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw LinkError("tcp listener: " + lastSystemError());
  const int on = 1;
  setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof(on));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only: the emulator serves this machine
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 || listen(fd_, 1) != 0) {
    const std::string why = lastSystemError();
    close(fd_);
    throw LinkError("127.0.0.1:" + std::to_string(port) + ": cannot listen: " + why);
  }
  socklen_t length = sizeof(address);
  getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
}

TcpListener::~TcpListener() {
  if (fd_ >= 0) close(fd_);
}

std::unique_ptr<ByteLink> TcpListener::accept(double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  if (poll(&p, 1, pollMilliseconds(timeout_s)) != 1) return nullptr;
  const int fd = accept4(fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd < 0) return nullptr;
  const int on = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof(on));
  return std::make_unique<ByteLink>(fd, "tcp client on 127.0.0.1:" + std::to_string(port_));
}

bool TcpListener::pending() const {
  pollfd p{fd_, POLLIN, 0};
  return poll(&p, 1, 0) == 1 && (p.revents & POLLIN) != 0;
}

PseudoTerminal::PseudoTerminal() {
  char name[256] = {};
  if (openpty(&master_, &slave_, name, nullptr, nullptr) != 0)
    throw LinkError(std::string("openpty failed: ") + lastSystemError());
  slave_path_ = name;
  fcntl(master_, F_SETFD, FD_CLOEXEC);
  fcntl(slave_, F_SETFD, FD_CLOEXEC);
  makeRaw(slave_, B115200, slave_path_);
  setNonBlocking(master_, "pty master");
}

PseudoTerminal::~PseudoTerminal() {
  if (master_ >= 0) close(master_);
  if (slave_ >= 0) close(slave_);
}

std::unique_ptr<ByteLink> PseudoTerminal::takeMaster() {
  if (master_ < 0) throw LinkError("pty master already taken");
  auto link = std::make_unique<ByteLink>(master_, "pty " + slave_path_);
  master_ = -1;
  return link;
}

}  // namespace stylet

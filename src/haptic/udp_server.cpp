// UDP socket of `rheo haptic`: loopback unless --allow-remote.
#include "udp_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rheo::haptic {

void DropCounts::count(Drop why) {
  switch (why) {
    case Drop::Size:
      ++size;
      break;
    case Drop::Magic:
      ++magic;
      break;
    case Drop::Version:
      ++version;
      break;
    case Drop::Value:
      ++value;
      break;
    case Drop::None:
      break;
  }
}

namespace {
bool isLoopback(const sockaddr* a) {
  if (a->sa_family == AF_INET) return (ntohl(reinterpret_cast<const sockaddr_in*>(a)->sin_addr.s_addr) >> 24) == 127;
  if (a->sa_family == AF_INET6) return IN6_IS_ADDR_LOOPBACK(&reinterpret_cast<const sockaddr_in6*>(a)->sin6_addr);
  return false;
}
}  // namespace

Result<UdpServer> UdpServer::bind(const std::string& url, bool allowRemote) {
  std::string host, error;
  std::uint16_t port = 0;
  if (!parseUdpUrl(url, host, port, &error)) return Error{"--listen " + error};
  addrinfo hints{}, *found = nullptr;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_NUMERICSERV;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || found == nullptr)
    return Error{"--listen " + url + ": cannot resolve " + host};
  if (!allowRemote && !isLoopback(found->ai_addr)) {
    freeaddrinfo(found);
    return Error{"--listen " + url + ": not a loopback address; pass --allow-remote to serve other machines"};
  }
  UdpServer server(::socket(found->ai_family, SOCK_DGRAM, 0));
  const bool ok = server.fd_ >= 0 && ::bind(server.fd_, found->ai_addr, found->ai_addrlen) == 0 &&
                  ::fcntl(server.fd_, F_SETFL, ::fcntl(server.fd_, F_GETFL) | O_NONBLOCK) == 0;
  freeaddrinfo(found);
  if (!ok) return Error{"--listen " + url + ": " + std::strerror(errno)};
  sockaddr_storage bound{};
  socklen_t length = sizeof bound;
  ::getsockname(server.fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  server.port_ = ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                                   : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  return server;
}

UdpServer::UdpServer(UdpServer&& o) noexcept
    : fd_(o.fd_), port_(o.port_), peer_(o.peer_), peerLength_(o.peerLength_), drops_(o.drops_) {
  o.fd_ = -1;
}

UdpServer::~UdpServer() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpServer::waitReadable(rt::Clock::time_point until) const {
  const auto left = until - rt::Clock::now();
  if (left <= rt::Clock::duration::zero()) return;
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
  const timespec timeout{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
  pollfd p{fd_, POLLIN, 0};
  ::ppoll(&p, 1, &timeout, nullptr);
}

bool UdpServer::receive(DevicePacket& latest) {
  bool got = false;
  unsigned char buf[kDevicePacketSize + 1];  // one byte more: a longer datagram shows as too long
  for (;;) {
    sockaddr_storage from{};
    socklen_t length = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &length);
    if (n < 0) return got;
    DevicePacket d;
    const Drop why = decode(buf, static_cast<std::size_t>(n), d);
    drops_.count(why);
    if (why != Drop::None) continue;
    const auto now = rt::Clock::now();
    const bool same = length == peerLength_ && std::memcmp(&from, &peer_, length) == 0;
    if (peerLength_ > 0 && !same && rt::seconds(now - peerHeard_) < kPeerLock) {
      ++drops_.stranger;
      continue;
    }
    peer_ = from, peerLength_ = length, peerHeard_ = now;
    if (got && same && d.seq <= latest.seq) continue;
    latest = d, got = true;
  }
}

bool UdpServer::answer(const ForcePacket& f) {
  if (peerLength_ == 0) return false;
  unsigned char buf[kForcePacketSize];
  encode(f, buf);
  return ::sendto(fd_, buf, sizeof buf, 0, reinterpret_cast<const sockaddr*>(&peer_), peerLength_) ==
         static_cast<ssize_t>(sizeof buf);
}

}  // namespace rheo::haptic

#include "server_log.hpp"

#include <cerrno>
#include <cstring>

namespace rheo::haptic {

Result<ServerLog> ServerLog::open(const std::string& path) {
  ServerLog log;
  if (path.empty()) return log;
  log.file_.reset(std::fopen(path.c_str(), "w"));
  if (!log.file_) return Error{path + ": cannot write the log (" + std::strerror(errno) + ")"};
  std::fputs("tick,sim_time_s,ack_seq,advanced,x,y,z,vx,vy,vz,fx,fy,fz,gain,flags\n", log.file_.get());
  return log;
}

void ServerLog::row(std::int64_t tick, double simTime, const ForcePacket& f, const DeviceSample& p,
                    std::int64_t advanced, double gain) {
  if (!file_) return;
  std::fprintf(file_.get(), "%lld,%.9g,%llu,%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%u\n",
               static_cast<long long>(tick), simTime, static_cast<unsigned long long>(f.ack_seq),
               static_cast<long long>(advanced), p.position.x, p.position.y, p.position.z, p.velocity.x, p.velocity.y,
               p.velocity.z, f.force[0], f.force[1], f.force[2], gain, static_cast<unsigned>(f.flags));
}

}  // namespace rheo::haptic

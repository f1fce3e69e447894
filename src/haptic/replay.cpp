// The offline replay: the emulator's device logic against an in-process
// servo, tick by tick, with no network and no wall clock. The answer to
// tick k reaches the device before tick k + 1, as on a loop that keeps up.
#include "device.hpp"
#include "rheo/haptic.hpp"
#include "rheo/runner.hpp"
#include "server_log.hpp"

namespace rheo::haptic {

Result<EmulatorSummary> replay(const Scenario& scenario, Engine& engine, const Script& script,
                               const ServerOptions& server, const EmulatorOptions& options) {
  const double period = 1.0 / server.rate;
  auto servo = Servo::create(scenario.model, engine, server.coupling, period);
  if (!servo) return servo.error();
  auto device = DeviceLogic::create(script, options);
  if (!device) return device.error();
  auto log = ServerLog::open(server.logPath);
  if (!log) return log.error();
  Watchdog rheoSide = rheoWatchdog(period), deviceSide;
  ForcePacket latest;
  DeviceSample proxy;
  std::int64_t ticks = 0;
  for (;; ++ticks) {
    const double t = static_cast<double>(ticks) * period;
    if (!device->sample(t, proxy)) break;
    const double seen = deviceSide.gain(t);
    device->rendered(t, renderForce(latest, toArray(proxy.position), seen), latest, seen, NAN);
    rheoSide.heard(t);
    const double gain = rheoSide.gain(t);
    latest = servo->tick(proxy, 1, gain);
    if (servo->blowUp()) return Error{"the object blew up at " + describe(*servo->blowUp(), scenario.model)};
    latest.seq = latest.ack_seq = static_cast<std::uint64_t>(ticks + 1);
    log->row(ticks + 1, scenario.model.timeAt(engine.stepIndex()), latest, proxy, 1, gain);
    deviceSide.heard(t);
  }
  return device->summary(ticks, 0, latest);
}

}  // namespace rheo::haptic

// `glasssim live --scenario BASE.yaml [--device usb|simulated] [--record LOG]`: a Novint Falcon
// drives the tools while the simulation runs at its own pace.
#include <cstdio>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/driven_command.h"
#include "app/run_loop.h"
#include "core/error.h"
#include "io/falcon/falcon_clock.h"
#include "io/falcon/falcon_device.h"
#include "io/falcon/falcon_driver.h"
#include "io/falcon/falcon_firmware.h"
#include "io/falcon/falcon_live.h"

namespace gs::app {

// [s] The longest a step waits for the device's sample of its end (the I/O loop samples at
// 1 kHz); past it (a USB stall) the step takes the newest sample.
constexpr double kSampleWait = 0.1;

struct LiveArgs {
  std::string device = "usb";  // usb | simulated
  int index = 0;               // which Falcon on the bus
  std::string firmware;        // Novint firmware file to upload; "" when already loaded
  std::string record;          // log to write; "" for none
  bool force_feedback = false;
};

// Brings the device up (firmware, homing) and returns the driver; the session ends with the
// driver (its closures own it); the scenario's heat passes burn as bench torches. The glass at
// time t takes the device's sample at the device time t stands for at time_scale
// (falcon::GlassClock), session time restarting at the first step. The run stops early when the
// device goes away.
ToolDriver live_driver(const Scenario& scenario, const LiveArgs& args, double time_scale) {
  falcon::LiveOptions options;
  options.spec = scenario.falcon;
  options.record_path = args.record;
  options.force_feedback = args.force_feedback;
  if (!args.firmware.empty()) options.firmware = falcon::read_firmware_file(args.firmware);
  const falcon::FalconDevice device =
      falcon::choose_falcon_device(args.device, args.index, !options.firmware.empty());
  if (device.simulated)
    std::fprintf(stderr, "live: using the SIMULATED Falcon (a scripted hand heats, then pulls)\n");
  auto session = std::make_shared<falcon::LiveSession>(device.open, std::move(options));
  session->start();
  std::fprintf(stderr, "live: %s homed, I/O loop running%s\n", session->device_name().c_str(),
               args.record.empty() ? "" : (", recording to " + args.record).c_str());
  ToolDriver driver;
  driver.time_scale = time_scale;
  auto clock = std::make_shared<falcon::GlassClock>(time_scale);
  // Session time 0 is the first step's start, and the log's: in real time a replay of the log
  // gives the glass the commands this run gives it.
  driver.start = [session, clock](double t) {
    clock->start(t);
    session->restart_clock();
  };
  driver.commands = [session, clock, &scenario](double t) {
    // The hand where it was at the step's end, interpolated between samples as a replay does:
    // the newest sample instead would move the gripped glass by however far the step ran ahead
    // of the device.
    const double device = clock->pace(t);
    session->wait_for_sample(device, kSampleWait);
    return falcon::with_bench_torches(session->at(device), scenario.heat_passes, t);
  };
  if (args.force_feedback)
    driver.after_step = [session](const Simulation& sim) {
      // The Falcon's tweezers are the first of its commands (falcon::commands_for).
      const std::vector<Vec3d> reaction = sim.grip_reactions();
      session->set_grip_reaction(reaction.empty() ? Vec3d{} : reaction.front());
    };
  driver.keep_going = [session, record = args.record] {
    const falcon::LiveStatus s = session->status();
    if (s.running) return true;
    if (s.unplugged)
      std::fprintf(stderr, "live: the Falcon went away after %.3f s; %s\n", s.elapsed,
                   record.empty() ? "nothing was recorded"
                                  : ("the log " + record + " keeps every sample").c_str());
    session->stop();
    return false;
  };
  return driver;
}

void add_live_command(CLI::App& cli, Command& chosen, const std::string& command_line) {
  auto args = std::make_shared<DrivenRunArgs>();
  auto live_args = std::make_shared<LiveArgs>();
  LiveArgs& live_options = *live_args;
  CLI::App* live = cli.add_subcommand("live", "Drive the tools with a Novint Falcon");
  add_driven_run_options(live, *args);
  live->add_option("--device", live_options.device,
                   "usb: a Falcon on USB; simulated: a simulated Falcon with a scripted hand")
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(falcon::kFalconDeviceNames),
                                                     std::end(falcon::kFalconDeviceNames))))
      ->capture_default_str();
  live->add_option("--index", live_options.index, "Which Falcon on the bus (0 = first)")
      ->check(whole_number(255))
      ->capture_default_str();
  live->add_option("--firmware", live_options.firmware,
                   "Novint firmware file to upload (not shipped with glasssim)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  live->add_option("--record", live_options.record, "Write the session to this Falcon log (CSV)")
      ->type_name("LOG.csv");
  live->add_flag("--force-feedback", live_options.force_feedback,
                 "Send the pull of the gripped glass to the motors");
  live->callback([args, live_args, &chosen, command_line] {
    choose_driven_run(chosen, args, command_line, "live",
                      [live_args](const Scenario& scenario, double time_scale) {
                        return live_driver(scenario, *live_args, time_scale);
                      });
  });
}

}  // namespace gs::app

// vsv-sil: run one SIL simulation, or the paper's comparison. See docs/sil.md.
#include "vsv/sil/cli.hpp"
#include "cli_internal.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <string>

#include "vsv/sil/compare.hpp"
#include "vsv/sil/run.hpp"

namespace vsv::sil {
namespace {

LinkPath parse_path(const std::string& s) { return s == "direct" ? LinkPath::direct : LinkPath::frames; }

}  // namespace

void add_run_options(CLI::App* cmd_run, RunCli& rc, bool plant_node) {
  RunSpec& run = rc.run;
  cmd_run->add_option("--controller", run.controller, "Control law")
      ->required()
      ->check(CLI::IsMember({"rc", "rc-literal", "smc", "hti"}));
  cmd_run->add_option("--scenario", run.scenario, "Scenario: nominal|scenario1|scenario2|FILE")
      ->required();
  cmd_run->add_option("--tick-us", run.tick_us, "Control tick [us], 100..10000 (the firmware's 0.1..10 ms)")
      ->check(CLI::Range(static_cast<std::int64_t>(100), static_cast<std::int64_t>(10000)))
      ->capture_default_str();
  cmd_run->add_option("--plant", run.plant, "Plant: identified|paper-literal|FILE")
      ->capture_default_str();
  cmd_run->add_option("--controller-params", run.controller_params,
                      "Controller parameter set: default|tick10ms|FILE")
      ->capture_default_str();
  rc.dur = cmd_run->add_option("--duration", rc.duration, "Run length [s] (default sil.duration_s)")
               ->check(CLI::Range(1e-3, 600.0));
  cmd_run->add_option("--set", run.sets,
                      "Override key=value: plant.K, scenario.K, controller.K, sil.K or a bare K "
                      "found in exactly one namespace");
  cmd_run->add_option("--demand", run.demand,
                      "FADEC set-points T:OFFSET[,T:OFFSET...] (s : m from the initial position); "
                      "default one step sil.demand_step_m at sil.demand_step_t_s");
  cmd_run->add_option("--path", rc.path, "Data path: frames (CAN codec + node + bus) or direct")
      ->check(CLI::IsMember({"frames", "direct"}))
      ->capture_default_str();
  cmd_run->add_option("--out", run.out_dir, "Output directory (created)")->required();
  // Two-process runs over SocketCAN (docs/two-node.md).
  auto* bus = cmd_run->add_option("--bus", run.bus.interface,
                                  plant_node ? "SocketCAN interface (vcan0, can0)"
                                             : "Run over SocketCAN: start vsv-ctrl-node and vsv-plant-node on "
                                               "this interface (vcan0, can0); same outputs");
  if (plant_node) bus->required();
  cmd_run->add_option("--mode", rc.mode, "Bus runs: lockstep (time from the frames) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  cmd_run->add_flag("--no-fadec", rc.no_fadec,
                    "Bus runs: no FADEC in the plant node (demands come from outside, e.g. cansend)");
  cmd_run->add_option("--bitrate", run.bus.bitrate_bps, "Bus runs: nominal bit rate [bit/s] for the bus load")
      ->check(CLI::Range(10000u, 1000000u))
      ->capture_default_str();
  cmd_run->add_option("--bus-load-limit", run.bus.load_limit,
                      "Bus runs: warn when the worst-case load exceeds this fraction of the bit rate")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cmd_run->add_option("--cmd-timeout-ms", run.bus.cmd_timeout_ms,
                      "Lockstep bus runs: how long the plant waits for a tick's VSV_CMD")
      ->check(CLI::Range(static_cast<std::int64_t>(1), static_cast<std::int64_t>(600000)))
      ->capture_default_str();
  cmd_run->add_option("--drive-hold-ticks", run.bus.drive_hold_ticks,
                      "Realtime: ticks the drive holds the last command without a new one, then 0 V")
      ->check(CLI::Range(0u, 1000u))
      ->capture_default_str();
  cmd_run->add_option("--sensor-timeout-ticks", run.bus.sensor_timeout_ticks,
                      "Bus runs: the controller node's N (held ticks before FAILSAFE)")
      ->check(CLI::Range(0u, 1000u))
      ->capture_default_str();
  cmd_run->add_option("--fadec-timeout-ticks", run.bus.fadec_timeout_ticks,
                      "Bus runs: the controller node's M (0 = off; default 5 FADEC periods)")
      ->check(CLI::Range(static_cast<std::int64_t>(0), static_cast<std::int64_t>(60000)));
  cmd_run->add_option("--phase-us", run.bus.phase_us,
                      plant_node ? "Realtime: the plant's deadline offset on CLOCK_MONOTONIC [us]"
                                 : "Realtime: the plant node's deadline offset [us] (the controller "
                                   "node's is half a tick later)")
      ->check(CLI::Range(static_cast<std::int64_t>(0), static_cast<std::int64_t>(9999)))
      ->capture_default_str();
}

void finish_run_options(RunCli& rc) {
  rc.run.path = parse_path(rc.path);
  if (*rc.dur) rc.run.duration_s = rc.duration;
  rc.run.bus.realtime = rc.mode == "realtime";
  rc.run.bus.fadec = !rc.no_fadec;
  if (!rc.run.bus.interface.empty() && rc.run.path == LinkPath::direct) {
    throw SilError("--bus: a bus run has no direct path (--path direct is in-process only)");
  }
  if (rc.run.bus.interface.empty() && (rc.mode != "lockstep" || rc.no_fadec)) {
    throw SilError(std::string(rc.no_fadec ? "--no-fadec" : "--mode") + ": only with --bus");
  }
  if (rc.run.bus.phase_us >= rc.run.tick_us) {
    throw SilError("--phase-us: " + std::to_string(rc.run.bus.phase_us) + " must be below --tick-us " +
                   std::to_string(rc.run.tick_us));
  }
}

int sil_main(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"vsv-sil: software-in-the-loop runs of the VSV-EHA controller against the plant"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");

  RunCli rc;
  CLI::App* cmd_run = app.add_subcommand("run", "One run: trace.csv, metrics.json, bus.log in --out");
  add_run_options(cmd_run, rc, false);
  RunSpec& run = rc.run;

  CompareSpec cmp;
  std::string cmp_path = "frames";
  double cmp_duration = 0.0;
  CLI::App* cmd_cmp = app.add_subcommand(
      "compare", "The paper's comparison: {rc,smc,hti} x {scenario1,scenario2} -> compare.json");
  cmd_cmp->add_option("--tick-us", cmp.tick_us, "Control tick [us], 100..10000 (the firmware's 0.1..10 ms)")
      ->check(CLI::Range(static_cast<std::int64_t>(100), static_cast<std::int64_t>(10000)))
      ->capture_default_str();
  cmd_cmp->add_option("--plant", cmp.plant, "Plant: identified|paper-literal|FILE")
      ->capture_default_str();
  cmd_cmp->add_option("--controller-params", cmp.controller_params,
                      "Controller parameter set: default|tick10ms|FILE")
      ->capture_default_str();
  auto* cdur = cmd_cmp->add_option("--duration", cmp_duration, "Run length [s]")
                   ->check(CLI::Range(1e-3, 600.0));
  cmd_cmp->add_option("--set", cmp.sets, "Override key=value (as for run), applied to every run");
  cmd_cmp->add_option("--demand", cmp.demand, "FADEC set-points (as for run)");
  cmd_cmp->add_option("--path", cmp_path, "frames or direct")
      ->check(CLI::IsMember({"frames", "direct"}))
      ->capture_default_str();
  cmd_cmp->add_option("--out", cmp.out_dir, "Output directory (created)")->required();

  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "run" &&
      std::string(argv[1]) != "compare") {
    err << "vsv-sil: unknown subcommand '" << argv[1] << "' (run or compare)\n";
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp& e) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "vsv-sil: " << e.what() << "\n";
    err << "run 'vsv-sil --help-all' for the options\n";
    return 1;
  }

  try {
    if (cmd_run->parsed()) {
      finish_run_options(rc);
      if (!run.bus.interface.empty()) return run_two_nodes(rc, argc, argv, out, err);
      const RunResult r = run_sil(run);
      out << "vsv-sil run: " << r.controller << " / " << r.scenario_name << " / " << r.plant_name
          << " at " << r.tick_s * 1e3 << " ms: " << to_string(r.verdict) << ", " << r.ticks
          << " ticks, outputs in " << run.out_dir << "\n";
      if (r.verdict != Verdict::ok) {
        err << "vsv-sil: run stopped at t = " << r.t_stop_s << " s: " << to_string(r.verdict)
            << ": " << r.reason << "\n";
        return 2;
      }
      return 0;
    }
    cmp.path = parse_path(cmp_path);
    if (*cdur) cmp.duration_s = cmp_duration;
    const auto entries = run_compare(cmp, out);
    for (const auto& e : entries) {
      if (e.result.verdict != Verdict::ok) {
        err << "vsv-sil: " << e.controller << " / " << e.scenario << " stopped at t = "
            << e.result.t_stop_s << " s: " << to_string(e.result.verdict) << ": "
            << e.result.reason << "\n";
      }
    }
    return 0;
  } catch (const SilError& e) {
    err << "vsv-sil: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "vsv-sil: error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace vsv::sil

// vsv-sil: run one SIL simulation, or the paper's comparison. See docs/sil.md.
#include "vsv/sil/cli.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <string>

#include "vsv/sil/compare.hpp"
#include "vsv/sil/run.hpp"

namespace vsv::sil {
namespace {

LinkPath parse_path(const std::string& s) { return s == "direct" ? LinkPath::direct : LinkPath::frames; }

}  // namespace

int sil_main(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"vsv-sil: software-in-the-loop runs of the VSV-EHA controller against the plant"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");

  RunSpec run;
  std::string run_path = "frames";
  double run_duration = 0.0;
  CLI::App* cmd_run = app.add_subcommand("run", "One run: trace.csv, metrics.json, bus.log in --out");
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
  auto* dur = cmd_run->add_option("--duration", run_duration, "Run length [s] (default sil.duration_s)")
                  ->check(CLI::Range(1e-3, 600.0));
  cmd_run->add_option("--set", run.sets,
                      "Override key=value: plant.K, scenario.K, controller.K, sil.K or a bare K "
                      "found in exactly one namespace");
  cmd_run->add_option("--demand", run.demand,
                      "FADEC set-points T:OFFSET[,T:OFFSET...] (s : m from the initial position); "
                      "default one step sil.demand_step_m at sil.demand_step_t_s");
  cmd_run->add_option("--path", run_path, "Data path: frames (CAN codec + node + bus) or direct")
      ->check(CLI::IsMember({"frames", "direct"}))
      ->capture_default_str();
  cmd_run->add_option("--out", run.out_dir, "Output directory (created)")->required();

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
      run.path = parse_path(run_path);
      if (*dur) run.duration_s = run_duration;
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

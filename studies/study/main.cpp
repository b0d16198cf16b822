// cfddem-study: campaigns of runs (grid-ratio, velocity and method sweeps) into a results
// folder that survives interruption (README "cfddem-study").
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/core/program.hpp"
#include "studies/campaign/campaign_runner.hpp"
#include "studies/campaign/local_executor.hpp"
#include "studies/campaign/run_plan.hpp"

namespace campaign = cfddem::campaign;
namespace fs = std::filesystem;

namespace {

// The `cfddem` beside this program, so a build tree or an install works without PATH.
std::string default_solver() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "cfddem" : (self.parent_path() / "cfddem").string();
}

struct RunArgs {
  std::string campaign, out, profile = "quick", solver = default_solver();
  int jobs = 1;
  bool json = false;
};

int run(const RunArgs& a) {
  const auto spec = campaign::read_campaign_file(a.campaign);
  if (a.jobs < 1) throw cfddem::core::InputError("--jobs", std::to_string(a.jobs), "must be at least 1");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  campaign::LocalExecutor executor(a.solver, a.jobs, std::max(1, cores / a.jobs));
  const auto t = campaign::run_campaign(spec, a.out, a.profile, executor, std::cerr);
  if (a.json) {
    std::cout << nlohmann::json{{"planned", t.planned}, {"skipped", t.skipped}, {"done", t.done}, {"failed", t.failed}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("{}: {} runs planned, {} already done, {} finished now, {} failed\n", spec.name,
                             t.planned, t.skipped, t.done, t.failed);
  }
  if (t.failed > 0) throw std::runtime_error(fmt::format("{} run(s) failed; see cfddem-study status {}", t.failed, a.out));
  return 0;
}

void status(const std::string& out, bool json) {
  const auto s = campaign::campaign_status(out);
  if (json) {
    std::cout << s.dump(2) << "\n";
    return;
  }
  std::cout << "campaign " << s.at("campaign").get<std::string>() << "\n";
  for (const auto& [profile, p] : s.at("profiles").items()) {
    const auto& c = p.at("counts");
    std::cout << fmt::format("  {}: {} done, {} failed, {} pending\n", profile, c.at("done").get<int>(),
                             c.at("failed").get<int>(), c.at("pending").get<int>());
    for (const auto& r : p.at("runs")) {
      std::cout << fmt::format("    {:<8} {}{}\n", r.at("state").get<std::string>(), r.at("id").get<std::string>(),
                               r.contains("diagnosis") ? "  (" + r.at("diagnosis").get<std::string>() + ")" : "");
    }
  }
}

void plan(const std::string& file, const std::string& profile, bool json) {
  const auto runs = campaign::plan_runs(campaign::read_campaign_file(file), profile);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : runs) out.push_back({{"id", r.id}, {"parameters", r.parameters}});
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& r : runs) std::cout << r.id << "  " << r.parameters.dump() << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cfddem-study: run grid-ratio, velocity and method sweeps of cfddem and track them"};
  app.require_subcommand(1, 1);
  RunArgs r;
  auto* run_cmd = app.add_subcommand("run", "run the pending runs of a campaign (finished ones are skipped)");
  run_cmd->add_option("CAMPAIGN", r.campaign, "campaign JSON file")->required();
  run_cmd->add_option("--out", r.out, "results folder")->required();
  run_cmd->add_option("--profile", r.profile, "profile of the campaign (quick, full)");
  run_cmd->add_option("--jobs", r.jobs, "runs at a time; each gets cores/jobs threads");
  run_cmd->add_option("--solver", r.solver, "the cfddem program to run (default: the one beside cfddem-study)");
  run_cmd->add_flag("--json", r.json, "print the tally as JSON");

  std::string dir;
  bool status_json = false;
  auto* status_cmd = app.add_subcommand("status", "where a campaign stands, per run");
  status_cmd->add_option("DIR", dir, "results folder")->required();
  status_cmd->add_flag("--json", status_json, "print JSON");

  std::string file, profile = "quick";
  bool plan_json = false;
  auto* plan_cmd = app.add_subcommand("plan", "list the runs a campaign expands into, without running them");
  plan_cmd->add_option("CAMPAIGN", file, "campaign JSON file")->required();
  plan_cmd->add_option("--profile", profile, "profile (quick, full)");
  plan_cmd->add_flag("--json", plan_json, "print JSON");

  int code = 0;
  const int parsed = cfddem::core::run_program("cfddem-study", app, argc, argv, [&] {
    if (*run_cmd) code = run(r);
    if (*status_cmd) status(dir, status_json);
    if (*plan_cmd) plan(file, profile, plan_json);
  });
  return parsed != 0 ? parsed : code;
}

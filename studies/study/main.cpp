// cfddem-study: campaigns of runs (grid-ratio, velocity and method sweeps) into a results
// folder that survives interruption (README "cfddem-study").
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/program.hpp"
#include "studies/analysis/precision_targets.hpp"
#include "studies/campaign/batch_runner.hpp"
#include "studies/campaign/campaign_runner.hpp"
#include "studies/campaign/local_executor.hpp"
#include "studies/campaign/run_plan.hpp"
#include "studies/study/apriori_check.hpp"
#include "studies/campaign/slurm_executor.hpp"
#include "studies/campaign/solver_precheck.hpp"
#include "studies/study/analyze_command.hpp"
#include "studies/study/run_task_command.hpp"
#include "studies/study/sweep_judge.hpp"

namespace campaign = cfddem::campaign;
namespace study = cfddem::study;
namespace core = cfddem::core;
namespace fs = std::filesystem;

namespace {

// This program's own file, or its name when /proc does not say.
fs::path self_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("cfddem-study") : self;
}

// The `cfddem` beside this program, so a build tree or an install works without PATH.
std::string default_solver() {
  const fs::path self = self_path();
  return self.has_parent_path() ? (self.parent_path() / "cfddem").string() : "cfddem";
}

struct RunArgs {
  std::string campaign, out, profile = "quick", solver = default_solver(), executor = "local";
  int jobs = 1;
  bool json = false, dry_run = false;
  campaign::RunSelection selection;
  std::vector<std::string> reuse_from;
  campaign::SlurmOptions slurm;
  const CLI::App* cmd = nullptr;
};

using nlohmann::json;
using cfddem::core::InputError;

// Options of one executor given to the other are refused, not ignored.
void check_executor_options(const RunArgs& a) {
  const bool slurm = a.executor == "slurm";
  if (slurm && a.cmd->count("--only") > 0) throw InputError("--only", "given", "is for --executor local");
  if (slurm && a.cmd->count("--reuse-from") > 0) throw InputError("--reuse-from", "given", "is for --executor local");
  for (const char* o : {"--partition", "--time", "--cpus-per-run", "--sbatch-arg", "--dry-run"}) {
    if (!slurm && a.cmd->count(o) > 0) throw InputError(o, "given", "needs --executor slurm");
  }
  if (slurm && a.cmd->count("--jobs") > 0) throw InputError("--jobs", std::to_string(a.jobs), "is for --executor local");
}

int run_locally(const RunArgs& a, const campaign::CampaignSpec& spec) {
  if (a.jobs < 1) throw InputError("--jobs", std::to_string(a.jobs), "must be at least 1");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  campaign::LocalExecutor executor(a.solver, a.jobs, std::max(1, cores / a.jobs));
  const auto check = [&](const std::vector<campaign::PlannedRun>& plan) { campaign::check_runs_with_solver(plan, a.solver); };
  std::vector<fs::path> reuse_from;
  for (const auto& dir : a.reuse_from) {
    if (!fs::is_directory(dir)) throw InputError("--reuse-from", dir, "is not a folder");
    if (!fs::exists(fs::path(dir) / "campaign.json"))
      throw InputError("--reuse-from", dir, "holds no campaign results (no campaign.json)");
    reuse_from.emplace_back(dir);
  }
  const auto t = campaign::run_campaign(spec, a.out, a.profile, executor, std::cerr, check,
                                        study::sweep_judge(a.out, a.profile, spec.study), a.selection, reuse_from);
  if (a.json) {
    std::cout << json{{"planned", t.planned}, {"skipped", t.skipped}, {"done", t.done}, {"failed", t.failed},
                      {"reused", t.reused}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("{}: {} runs planned, {} already done, {} reused from other folders, {} finished now, "
                             "{} failed\n",
                             spec.name, t.planned, t.skipped, t.reused, t.done, t.failed);
  }
  if (t.failed > 0) throw std::runtime_error(fmt::format("{} run(s) failed; see cfddem-study status {}", t.failed, a.out));
  return 0;
}

int run_on_slurm(const RunArgs& a, const campaign::CampaignSpec& spec) {
  if (const auto p = spec.profiles.find(a.profile); p != spec.profiles.end() && p->second.refine)
    throw InputError("--executor", "slurm",
                     fmt::format("cannot run the profile '{}', which refines its sweep after each pass: use --executor local",
                                 a.profile));
  // The nodes run the solver by this path: absolute unless it is a bare name for their PATH.
  const std::string solver = a.solver.find('/') == std::string::npos ? a.solver : fs::absolute(a.solver).string();
  // An adaptive profile's tasks run this program on the nodes (run-task), by the path it has here.
  campaign::SlurmArrayJob job{spec.name, solver, false, fs::absolute(self_path()).string(), {}, a.slurm};
  campaign::SlurmExecutor executor(campaign::slurm_folder(fs::path(a.out) / a.profile), job, a.dry_run);
  // The nodes' solver may not exist here: the scenes are then checked by the cfddem beside this program.
  const std::string checker = ::access(solver.c_str(), X_OK) == 0 || solver.find('/') == std::string::npos ? solver : default_solver();
  const auto check = [&](const std::vector<campaign::PlannedRun>& plan) { campaign::check_runs_with_solver(plan, checker); };
  const auto t = campaign::submit_campaign(spec, a.out, a.profile, executor, std::cerr, check);
  if (a.json) {
    std::cout << json{{"planned", t.planned}, {"skipped", t.skipped}, {"landed_done", t.collected.done},
                      {"landed_failed", t.collected.failed}, {"in_queue", t.collected.active},
                      {"submitted", t.submitted}, {"job_id", t.job_id}, {"script", t.script.string()}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::cout << fmt::format("{}: {} runs planned, {} already done, {} landed now ({} failed), {} still in the queue\n",
                           spec.name, t.planned, t.skipped, t.collected.done + t.collected.failed, t.collected.failed,
                           t.collected.active);
  if (t.submitted == 0) std::cout << "nothing to submit\n";
  if (t.submitted > 0 && t.job_id.empty()) std::cout << fmt::format("{} runs staged; job script (not submitted): {}\n", t.submitted, t.script.string());
  if (!t.job_id.empty()) std::cout << fmt::format("{} runs submitted as SLURM job {} ({})\n", t.submitted, t.job_id, t.script.string());
  return 0;
}

// A pcm_critical campaign's a-priori estimate, told before its runs start and kept beside its plan.
std::optional<json> announce_apriori_check(const campaign::CampaignSpec& spec, const std::string& profile) {
  const auto check = study::apriori_pcm_check(spec, campaign::plan_runs(spec, profile));
  if (!check) return check;
  if (check->contains("critical_cell_to_particle")) {
    const auto& c = check->at("critical_cell_to_particle");
    std::cerr << fmt::format("a-priori PCM check of the packed bed on {} grids: PCM harmless from S_c/d_p {:.3g} +- {:.2g}; "
                             "the runs measure it dynamically\n",
                             check->at("grids").size(), c.at("value").get<double>(), c.at("uncertainty").get<double>());
  } else {
    std::cerr << "a-priori PCM check of the packed bed: " << check->value("note", std::string()) << "\n";
  }
  return check;
}

void keep_apriori_check(const std::optional<json>& check, const RunArgs& a) {
  const fs::path folder = fs::path(a.out) / a.profile;
  if (check && fs::is_directory(folder))
    core::write_file_atomically(folder / study::kAprioriFile, check->dump(2) + "\n");
}

int run(const RunArgs& a) {
  check_executor_options(a);
  const auto spec = campaign::read_campaign_file(a.campaign);
  const auto apriori = announce_apriori_check(spec, a.profile);
  try {
    const int rc = a.executor == "slurm" ? run_on_slurm(a, spec) : run_locally(a, spec);
    keep_apriori_check(apriori, a);
    return rc;
  } catch (const std::runtime_error&) {  // failed runs: the check is still worth keeping
    keep_apriori_check(apriori, a);
    throw;
  }
}

int collect(const std::string& out, bool as_json) {
  const auto t = campaign::collect_campaign(out, campaign::slurm_executor_for, std::cerr);
  if (as_json) {
    std::cout << json{{"done", t.done}, {"failed", t.failed}, {"in_queue", t.active}, {"not_submitted", t.written}}.dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("landed {} done, {} failed; {} still in the queue{}\n", t.done, t.failed, t.active,
                             t.written ? fmt::format(", {} staged but not submitted", t.written) : "");
  }
  if (t.failed > 0) throw std::runtime_error(fmt::format("{} run(s) failed; see cfddem-study status {}", t.failed, out));
  return 0;
}

// "at t = 6.31 of 7 s, 1049 wall s per simulated s; read over 1-6 s: ...; projected end ..." of a
// run in progress (campaign/run_progress.hpp).
std::string progress_text(const nlohmann::json& p) {
  std::vector<std::string> parts;
  if (p.contains("simulated"))
    parts.push_back(fmt::format("at t = {:.4g} of {:.4g} s, {:.0f} wall s per simulated s", p.at("simulated").get<double>(),
                                p.at("segment_end").get<double>(), p.at("wall_per_simulated").get<double>()));
  if (p.contains("adaptive")) {
    const auto& a = p.at("adaptive");
    std::vector<std::string> targets;
    for (const auto& t : a.at("targets")) {
      if (t.at("value").is_null()) {
        targets.push_back(t.at("target").get<std::string>() + " not estimated");
        continue;
      }
      const double relative = t.at("relative_half_width").get<double>(), accepted = t.at("accepted_relative_half_width").get<double>();
      // Precise enough but unmet: a frequency from fewer segments than a stop needs.
      const std::string few = !t.at("met").get<bool>() && relative <= accepted
                                  ? fmt::format(" from {:g} of the {:g} segments a stop needs", t.value("effective_samples", 0.0),
                                                cfddem::analysis::kFewestSegmentsToStop)
                                  : "";
      targets.push_back(fmt::format(
          "{} {:.4g} +- {:.3g} ({:.1f} % {} {:.3g} %{}{})", t.at("target").get<std::string>(), t.at("value").get<double>(),
          t.at("half_width").get<double>(), 100 * relative, relative <= accepted ? "<=" : ">", 100 * accepted, few,
          t.at("met") || t.at("needs_duration").is_null()
              ? ""
              : fmt::format(", needs about {:.3g} s", t.at("needs_duration").get<double>())));
    }
    parts.push_back(fmt::format("read over {:g}-{:g} s: {}", a.at("window")[0].get<double>(), a.at("window")[1].get<double>(),
                                fmt::join(targets, "; ")));
    parts.push_back(fmt::format("projected end {:.3g} s{}{}", a.at("projected_duration").get<double>(),
                                a.at("projection_capped") ? " (the maximum)" : "",
                                p.contains("remaining_wall_hours")
                                    ? fmt::format(", about {:.2g} h of wall time to go", p.at("remaining_wall_hours").get<double>())
                                    : ""));
  }
  return fmt::format("{}", fmt::join(parts, "; "));
}

void status(const std::string& out, bool as_json) {
  auto s = campaign::campaign_status(out);
  campaign::add_batch_states(s, out, campaign::slurm_executor_for);
  if (as_json) {
    std::cout << s.dump(2) << "\n";
    return;
  }
  std::cout << "campaign " << s.at("campaign").get<std::string>() << "\n";
  for (const auto& [profile, p] : s.at("profiles").items()) {
    const auto& c = p.at("counts");
    std::string more;
    for (const char* k : {"running", "finished", "unknown"}) {
      if (c.value(k, 0) > 0) more += fmt::format(", {} {}", c.at(k).get<int>(), k);
    }
    const auto& h = p.at("run_hours");
    std::cout << fmt::format("  {}: {} done, {} failed, {} pending{}; {:.3g} run-hours spent{}\n", profile,
                             c.at("done").get<int>(), c.at("failed").get<int>(), c.at("pending").get<int>(), more,
                             h.at("spent").get<double>(),
                             h.at("projected_remaining").is_number()
                                 ? fmt::format(", about {:.3g} to come", h.at("projected_remaining").get<double>())
                                 : "");
    if (p.contains("refinement")) {
      const auto& f = p.at("refinement");
      std::cout << fmt::format("    refined: {} round(s), grid targets added {}; {}\n", f.at("rounds").get<int>(),
                               f.at("added").dump(), f.at("stopped").get<std::string>().empty() ? "going on"
                                                                                               : f.at("stopped").get<std::string>());
    }
    for (const auto& r : p.at("runs")) {
      std::cout << fmt::format("    {:<8} {}{}{}{}\n", r.at("state").get<std::string>(), r.at("id").get<std::string>(),
                               r.contains("batch") ? "  [" + r.at("batch").get<std::string>() + "]" : "",
                               r.contains("diagnosis") ? "  (" + r.at("diagnosis").get<std::string>() + ")" : "",
                               r.contains("reused_from")
                                   ? "  (reused from " + r.at("reused_from").at("folder").get<std::string>() + ")"
                                   : "");
      if (r.contains("progress")) std::cout << "             " << progress_text(r.at("progress")) << "\n";
    }
  }
}

void plan(const std::string& file, const std::string& profile, bool as_json) {
  const auto runs = campaign::plan_runs(campaign::read_campaign_file(file), profile);
  json out = json::array();
  for (const auto& r : runs) out.push_back({{"id", r.id}, {"parameters", r.parameters}});
  if (as_json) {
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
  auto* run_cmd = app.add_subcommand("run",
                                     "run the pending runs of a campaign (finished ones are skipped, or continued "
                                     "where today's stop rule would not have stopped them)");
  run_cmd->add_option("CAMPAIGN", r.campaign, "campaign JSON file")->required();
  run_cmd->add_option("--out", r.out, "results folder")->required();
  run_cmd->add_option("--profile", r.profile, "profile of the campaign (quick, full)");
  run_cmd->add_option("--jobs", r.jobs, "runs at a time; each gets cores/jobs threads");
  run_cmd->add_option("--only", r.selection.only,
                      "run only the runs whose id contains this text (repeat for several; see `plan`); "
                      "the sweep is not refined")
      ->allow_extra_args(false);
  run_cmd->add_option("--reuse-from", r.reuse_from,
                      "another campaign's results folder: a pending run that one of its finished runs repeats "
                      "exactly (the same scene and adaptive rules) is copied from there, not run; one that ran to a "
                      "lower maximum with its targets unmet and kept its state is continued from its end (repeatable)")
      ->allow_extra_args(false);
  run_cmd->add_option("--solver", r.solver, "the cfddem program to run (default: the one beside cfddem-study)");
  run_cmd->add_flag("--json", r.json, "print the tally as JSON");
  run_cmd->add_option("--executor", r.executor, "local (this machine) or slurm (a job array)")
      ->check(CLI::IsMember({"local", "slurm"}));
  run_cmd->add_option("--partition", r.slurm.partition, "slurm: partition");
  run_cmd->add_option("--time", r.slurm.time_limit, "slurm: time limit per run, HH:MM:SS");
  run_cmd->add_option("--cpus-per-run", r.slurm.cpus_per_run, "slurm: CPUs (and solver threads) per run");
  run_cmd->add_option("--sbatch-arg", r.slurm.sbatch_args, "slurm: an extra #SBATCH option, as --sbatch-arg=--account=X");
  run_cmd->add_flag("--dry-run", r.dry_run, "slurm: write the job script without submitting it");
  r.cmd = run_cmd;

  std::string dir;
  bool status_json = false;
  auto* status_cmd = app.add_subcommand("status", "where a campaign stands, per run");
  status_cmd->add_option("DIR", dir, "results folder")->required();
  status_cmd->add_flag("--json", status_json, "print JSON");

  std::string collect_dir;
  bool collect_json = false;
  auto* collect_cmd = app.add_subcommand("collect", "land the runs a cluster has finished in runs/ or failed/");
  collect_cmd->add_option("DIR", collect_dir, "results folder")->required();
  collect_cmd->add_flag("--json", collect_json, "print JSON");

  std::string file, profile = "quick";
  bool plan_json = false;
  auto* plan_cmd = app.add_subcommand("plan", "list the runs a campaign expands into, without running them");
  plan_cmd->add_option("CAMPAIGN", file, "campaign JSON file")->required();
  plan_cmd->add_option("--profile", profile, "profile (quick, full)");
  plan_cmd->add_flag("--json", plan_json, "print JSON");

  const auto analyze = cfddem::study::add_analyze_command(app);
  const auto run_task = cfddem::study::add_run_task_command(app);

  int code = 0;
  const int parsed = cfddem::core::run_program("cfddem-study", app, argc, argv, [&] {
    if (*run_cmd) code = run(r);
    if (*status_cmd) status(dir, status_json);
    if (*collect_cmd) code = collect(collect_dir, collect_json);
    if (*plan_cmd) plan(file, profile, plan_json);
    analyze();
    if (const int task_code = run_task()) code = task_code;
  });
  return parsed != 0 ? parsed : code;
}

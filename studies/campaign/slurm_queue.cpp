#include "studies/campaign/slurm_queue.hpp"

#include <set>
#include <sstream>

#include "studies/campaign/external_command.hpp"

namespace cfddem::campaign {

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, sep);) fields.push_back(f);
  return fields;
}

// Array tasks only: "<digits>_<digits>" (a pending range like 12_[3-5] is not expanded).
bool is_task_id(const std::string& id) {
  const auto u = id.find('_');
  if (u == std::string::npos || u == 0 || u + 1 == id.size()) return false;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (i != u && (id[i] < '0' || id[i] > '9')) return false;
  }
  return true;
}

QueueTasks parse_lines(const std::string& text) {
  QueueTasks tasks;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) {
    const auto f = split(line, '|');
    if (f.size() >= 3 && is_task_id(f[0])) tasks[f[0]] = {f[1], f[2]};
  }
  return tasks;
}

}  // namespace

QueueTasks parse_squeue(const std::string& text) { return parse_lines(text); }

QueueTasks parse_sacct(const std::string& text) {
  QueueTasks tasks = parse_lines(text);
  for (auto& [id, t] : tasks) t.reason = "exit " + t.reason;
  return tasks;
}

bool is_active(const std::string& state) {
  static const std::set<std::string> active{"PENDING",   "RUNNING",  "CONFIGURING", "COMPLETING", "SUSPENDED",
                                            "REQUEUED",  "REQUEUE_HOLD", "REQUEUE_FED", "RESIZING", "SIGNALING",
                                            "STAGE_OUT", "STOPPED",  "RESV_DEL_HOLD"};
  return active.count(state) > 0;
}

std::vector<std::string> squeue_command() { return {"squeue", "-h", "-r", "-t", "all", "--me", "-o", "%i|%T|%r"}; }

std::vector<std::string> sacct_command(const std::vector<std::string>& job_ids) {
  std::string list;
  for (const auto& j : job_ids) list += (list.empty() ? "" : ",") + j;
  return {"sacct", "-n", "-P", "-X", "-j", list, "-o", "JobID,State,ExitCode"};
}

QueueView query_squeue() {
  const auto r = run_external(squeue_command());
  if (!r.started || r.exit_code != 0) {
    return {false, r.started ? "squeue: " + (r.err.empty() ? "exit " + std::to_string(r.exit_code) : r.err)
                             : "squeue not found",
            {}};
  }
  return {true, "", parse_squeue(r.out)};
}

QueueTasks query_sacct(const std::vector<std::string>& job_ids) {
  if (job_ids.empty()) return {};
  const auto r = run_external(sacct_command(job_ids));
  return r.started && r.exit_code == 0 ? parse_sacct(r.out) : QueueTasks{};
}

}  // namespace cfddem::campaign

#include "studies/campaign/slurm_script.hpp"

#include <algorithm>
#include <cctype>
#include <regex>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::campaign {

using core::InputError;

namespace {

bool all_of_set(std::string_view s, std::string_view extra) {
  return std::all_of(s.begin(), s.end(), [&](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || extra.find(c) != std::string_view::npos;
  });
}

// One #SBATCH line: sbatch splits it at blanks and knows no shell quoting, so no blanks,
// quotes, backslashes, '#' or control characters; and it must be an option.
void validate_sbatch_arg(const std::string& arg) {
  const bool plain = std::all_of(arg.begin(), arg.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u > 0x20 && u < 0x7f && c != '\'' && c != '"' && c != '\\' && c != '#' && c != '`';
  });
  if (arg.size() < 2 || arg[0] != '-' || !plain) {
    throw InputError("--sbatch-arg", arg,
                     "must be one sbatch option like --account=bed (no blanks, quotes, backslashes or '#')");
  }
  for (const char* own : {"--array", "-a", "--output", "-o", "--error", "-e", "--cpus-per-task", "-c"}) {
    const std::string o(own);
    if (arg == o || arg.rfind(o + "=", 0) == 0 || (o.size() == 2 && arg.rfind(o, 0) == 0)) {
      throw InputError("--sbatch-arg", arg, fmt::format("sets {}, which cfddem-study writes itself", o));
    }
  }
}

std::string job_name(const std::string& name) {
  std::string out = "cfddem-";
  for (const char c : name) out += all_of_set(std::string_view(&c, 1), "_.-") ? c : '_';
  return out.substr(0, 64);
}

std::string header(const SlurmArrayJob& job) {
  const SlurmOptions& o = job.options;
  std::string h = fmt::format(
      "#!/bin/bash\n"
      "# One SLURM job array of a cfddem-study campaign: array task i runs one run in its staging\n"
      "# folder and leaves {} there. Written by `cfddem-study run --executor slurm`, which submits\n"
      "# it (sbatch --parsable --chdir=THIS_FOLDER) unless --dry-run; to submit by hand, cd to this\n"
      "# folder and run `sbatch job.sh`. `cfddem-study collect DIR` lands the finished runs.\n"
      "#SBATCH --job-name={}\n#SBATCH --array=0-{}\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task={}\n"
      "#SBATCH --output=slurm-%A_%a.out\n",
      kExitFile, job_name(job.name), job.staging.size() - 1, o.cpus_per_run);
  if (!o.partition.empty()) h += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time_limit.empty()) h += "#SBATCH --time=" + o.time_limit + "\n";
  for (const auto& a : o.sbatch_args) h += "#SBATCH " + a + "\n";
  return h;
}

std::string body(const SlurmArrayJob& job) {
  std::string b = "set -u\ncase \"${SLURM_ARRAY_TASK_ID:-}\" in\n";
  for (std::size_t i = 0; i < job.staging.size(); ++i) {
    b += fmt::format("  {}) stage={} ;;\n", i, shell_quote(job.staging[i].string()));
  }
  b += "  *) echo \"cfddem-study: no run for array task '${SLURM_ARRAY_TASK_ID:-}'\" >&2; exit 2 ;;\n"
       "esac\n"
       "cd \"$stage\" || exit 1\n"
       "start=$(date +%s%N)\n";
  if (job.adaptive) {
    // The run and its extensions as the local executor does them, restarts included; the solver's
    // output goes to log.txt as there, cfddem-study's own lines to task.log.
    b += fmt::format("{} run-task \"$stage\" --solver {} --threads {} >>\"$stage/task.log\" 2>&1 </dev/null\n",
                     shell_quote(job.study), shell_quote(job.solver), job.options.cpus_per_run);
  } else {
    // A killed attempt left a checkpoint there: `cfddem run --restart` continues it (and its log).
    b += "restart=\n[ -f \"$stage/checkpoint.bin\" ] && restart=--restart\n";
    b += fmt::format("{} run \"$stage/scene.json\" --out \"$stage\" --threads {} ${{restart:+--restart}} >>\"$stage/log.txt\" 2>&1 </dev/null\n",
                     shell_quote(job.solver), job.options.cpus_per_run);
  }
  b += fmt::format(
      "code=$?\n"
      "printf '%s %s\\n' \"$code\" \"$(( ($(date +%s%N) - start) / 1000000 ))\" >\"$stage/exit.tmp\" &&\n"
      "  mv -f \"$stage/exit.tmp\" \"$stage/{0}\" || {{ echo \"cfddem-study: cannot write $stage/{0}\" >&2; exit 3; }}\n"
      "exit \"$code\"\n",
      kExitFile);
  return b;
}

}  // namespace

void validate(const SlurmOptions& o) {
  if (!o.partition.empty() && !all_of_set(o.partition, "_.,-")) {
    throw InputError("--partition", o.partition, "must be partition names of letters, digits, '_', '.', '-' (',' between)");
  }
  static const std::regex time_form(R"((\d+-)?\d{1,3}:[0-5]\d:[0-5]\d)");
  if (!o.time_limit.empty() && !std::regex_match(o.time_limit, time_form)) {
    throw InputError("--time", o.time_limit, "must be HH:MM:SS or D-HH:MM:SS");
  }
  if (o.cpus_per_run < 1 || o.cpus_per_run > 4096) {
    throw InputError("--cpus-per-run", std::to_string(o.cpus_per_run), "must be from 1 to 4096");
  }
  for (const auto& a : o.sbatch_args) validate_sbatch_arg(a);
}

void validate_run_id(const std::string& id) {
  if (id.empty() || id.size() > 200 || id[0] == '.' || id[0] == '-' || !all_of_set(id, "_.-")) {
    throw InputError("run id", id,
                     "must be letters, digits, '_', '.' and '-' for a SLURM job (rename the axis or its values)");
  }
}

std::string shell_quote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurm_array_script(const SlurmArrayJob& job) {
  validate(job.options);
  if (job.staging.empty()) throw InputError("runs", "0", "a SLURM job array needs at least one run");
  if (job.adaptive && job.study.empty()) throw InputError("study", "", "an adaptive profile's job needs the cfddem-study program");
  for (const auto& s : job.staging) {
    if (!s.is_absolute()) throw InputError("staging", s.string(), "must be an absolute path (the nodes see it)");
    validate_run_id(s.filename().string());
  }
  return header(job) + body(job);
}

}  // namespace cfddem::campaign

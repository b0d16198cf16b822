// The SLURM job-array script: its #SBATCH lines, the quoting of every path in its shell body
// (checked by running it with bash, with paths full of quotes, blanks and $(...)), and the
// options and run ids it refuses.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/core/input_error.hpp"
#include "studies/campaign/slurm_script.hpp"
#include "tests/scratch_folder.hpp"

using namespace cfddem::campaign;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A folder whose name would run `touch pwned` if any path were unquoted.
const std::string kNasty = "it's a \"dir\" $(touch pwned) `touch pwned` \\ ;x";

fs::path scratch(const std::string& name) {
  static const fs::path root = cfddem::test::scratch_folder("slurm-script");
  const fs::path p = root / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SlurmArrayJob job_in(const fs::path& root, std::vector<std::string> ids, const std::string& solver = "cfddem") {
  SlurmArrayJob job{"pcm vs exact!", solver, false, "", {}, {}};
  for (const auto& id : ids) job.staging.push_back(root / id);
  return job;
}

// Runs `script` with bash as array task `index` would, in `cwd`; returns bash's exit code.
int run_task(const std::string& script, int index, const fs::path& cwd) {
  std::ofstream(cwd / "job.sh") << script;
  const fs::path back = fs::current_path();
  fs::current_path(cwd);
  const int status = std::system(("SLURM_ARRAY_TASK_ID=" + std::to_string(index) + " bash job.sh 2>task.err").c_str());
  fs::current_path(back);
  return WEXITSTATUS(status);
}

}  // namespace

TEST_CASE("the job array has one task per run and the resources asked for", "[campaign][slurm]") {
  SlurmArrayJob job = job_in("/shared/c", {"a-1", "b-2", "c-3"});
  job.options = {"batch,debug", "1-02:00:00", 4, {"--account=bed", "--mail-type=END"}};
  const std::string s = slurm_array_script(job);
  CHECK_THAT(s, Contains("#SBATCH --array=0-2\n"));
  CHECK_THAT(s, Contains("#SBATCH --cpus-per-task=4\n"));
  CHECK_THAT(s, Contains("#SBATCH --partition=batch,debug\n"));
  CHECK_THAT(s, Contains("#SBATCH --time=1-02:00:00\n"));
  CHECK_THAT(s, Contains("#SBATCH --account=bed\n#SBATCH --mail-type=END\n"));
  CHECK_THAT(s, Contains("#SBATCH --job-name=cfddem-pcm_vs_exact_\n"));
  CHECK_THAT(s, Contains("  2) stage='/shared/c/c-3' ;;\n"));
  CHECK_THAT(s, Contains("--threads 4 "));
  CHECK(s.rfind("#!/bin/bash\n", 0) == 0);
  const std::string plain = slurm_array_script(job_in("/shared/c", {"only"}));
  CHECK_THAT(plain, Contains("#SBATCH --array=0-0\n"));
  CHECK_THAT(plain, !Contains("--partition") && !Contains("--time"));
}

TEST_CASE("shell_quote gives one word that bash reads back unchanged", "[campaign][slurm]") {
  CHECK(shell_quote("it's") == "'it'\\''s'");
  CHECK(shell_quote("") == "''");
  const fs::path dir = scratch("quote");
  for (const std::string& text : {kNasty, std::string("line\nbreak"), std::string("'''"), std::string("$HOME *")}) {
    const fs::path out = dir / "echoed";
    std::ofstream(dir / "q.sh") << "printf '%s' " << shell_quote(text) << " >echoed\n";
    const fs::path back = fs::current_path();
    fs::current_path(dir);
    CHECK(std::system("bash q.sh") == 0);
    fs::current_path(back);
    CHECK(slurp(out) == text);
  }
  CHECK_FALSE(fs::exists(dir / "pwned"));
}

TEST_CASE("each array task runs the solver on its own staging folder, whatever its path", "[campaign][slurm]") {
  const fs::path root = scratch("run") / kNasty;
  const fs::path bin = root / "bin 'solver'";
  fs::create_directories(bin);
  std::ofstream(bin / "cfddem $(x)") << "#!/bin/sh\nprintf '%s\\n' \"$@\" >\"$4/argv.txt\"\n"
                                        "echo '{}' >\"$4/summary.json\"\necho 'fake: step 1'\n";
  fs::permissions(bin / "cfddem $(x)", fs::perms::owner_all);
  const auto job = job_in(root / "staging", {"ratio-2.38_method-pcm-3f2a9c1e", "ratio-3.82-00ff"},
                          (bin / "cfddem $(x)").string());
  for (const auto& s : job.staging) fs::create_directories(s);
  const std::string script = slurm_array_script(job);

  CHECK(run_task(script, 1, root) == 0);
  const fs::path stage = job.staging[1];
  CHECK(slurp(stage / "argv.txt") == "run\n" + (stage / "scene.json").string() + "\n--out\n" + stage.string() +
                                         "\n--threads\n1\n");
  CHECK(slurp(stage / "log.txt") == "fake: step 1\n");
  std::istringstream exit_line(slurp(stage / kExitFile));
  int code = -1;
  long ms = -1;
  exit_line >> code >> ms;
  CHECK(code == 0);
  CHECK(ms >= 0);
  CHECK_FALSE(fs::exists(stage / "exit.tmp"));
  CHECK_FALSE(fs::exists(job.staging[0] / kExitFile));  // only task 1 ran
  CHECK(run_task(script, 7, root) == 2);                // no such task
  for (const auto& p : fs::recursive_directory_iterator(root.parent_path())) CHECK(p.path().filename() != "pwned");
}

TEST_CASE("a failing solver leaves its exit code in exit.txt and as the task's status", "[campaign][slurm]") {
  const fs::path root = scratch("fail");
  std::ofstream(root / "solver") << "#!/bin/sh\necho 'NaN in cell (2, 0, 9)' >&2\nexit 1\n";
  fs::permissions(root / "solver", fs::perms::owner_all);
  const auto job = job_in(root, {"bad"}, (root / "solver").string());
  fs::create_directories(job.staging[0]);
  CHECK(run_task(slurm_array_script(job), 0, root) == 1);
  CHECK(slurp(job.staging[0] / kExitFile).rfind("1 ", 0) == 0);
  CHECK_THAT(slurp(job.staging[0] / "log.txt"), Contains("NaN in cell"));
}

TEST_CASE("run ids that are not plain names are refused", "[campaign][slurm][bad-input]") {
  for (const std::string id : {"a b", "$(touch x)", "it's", "../up", "-x", ".hidden", "a/b", "", "tab\there", "new\nline"}) {
    CHECK_THROWS_AS(validate_run_id(id), cfddem::core::InputError);
    if (id.find('/') == std::string::npos) {  // a staging folder's own name is checked again
      CHECK_THROWS_AS(slurm_array_script(job_in("/shared", {id})), cfddem::core::InputError);
    }
  }
  CHECK_NOTHROW(validate_run_id("ratio-2.38_method-pcm-3f2a9c1e"));
  CHECK_THROWS_WITH(validate_run_id("a b"), Contains("run id: 'a b'"));
  CHECK_THROWS_AS(slurm_array_script(job_in("relative/path", {"a"})), cfddem::core::InputError);
  CHECK_THROWS_AS(slurm_array_script(job_in("/shared", {})), cfddem::core::InputError);
}

TEST_CASE("options that would break or bend the #SBATCH lines are refused", "[campaign][slurm][bad-input]") {
  const auto refused = [](SlurmOptions o, const std::string& field) {
    try {
      validate(o);
    } catch (const cfddem::core::InputError& e) {
      return e.field() == field;
    }
    return false;
  };
  CHECK(refused({"a b", "", 1, {}}, "--partition"));
  CHECK(refused({"$(x)", "", 1, {}}, "--partition"));
  CHECK(refused({"", "1h", 1, {}}, "--time"));
  CHECK(refused({"", "10:61:00", 1, {}}, "--time"));
  CHECK(refused({"", "", 0, {}}, "--cpus-per-run"));
  for (const std::string a : {"--comment=two words", "--comment='q'", "--comment=\"q\"", "account=x", "--x=#y",
                              "--x=a\nb", "--array=0-3", "-a", "--output=x", "-ox", "--cpus-per-task=2", "-c2",
                              "--x=`id`", "--x=\\"}) {
    CHECK(refused({"", "", 1, {a}}, "--sbatch-arg"));
  }
  CHECK_NOTHROW(validate({"gpu", "00:30:00", 2, {"--account=bed", "--constraint=a&b", "--qos=long", "-Abed"}}));
}

TEST_CASE("an adaptive profile's tasks run cfddem-study run-task, quoted", "[campaign][slurm][adaptive]") {
  SlurmArrayJob job = job_in("/shared/c", {"a-1", "b-2"}, "/opt/it's/cfddem");
  job.adaptive = true;
  job.study = "/opt/it's/cfddem-study";
  job.options.cpus_per_run = 2;
  const std::string s = slurm_array_script(job);
  CHECK_THAT(s, Contains("'/opt/it'\\''s/cfddem-study' run-task \"$stage\" --solver '/opt/it'\\''s/cfddem' --threads 2 "
                         ">>\"$stage/task.log\" 2>&1 </dev/null\n"));
  CHECK_THAT(s, !Contains(" run \"$stage/scene.json\""));
  CHECK_THAT(s, Contains("mv -f \"$stage/exit.tmp\" \"$stage/exit.txt\""));
  job.study.clear();
  CHECK_THROWS_WITH(slurm_array_script(job), Contains("cfddem-study program"));
}

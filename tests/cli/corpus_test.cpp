// Every program over the bad-input corpus (tests/corpus/README.md): each case must end with exit
// code 2 (no crash, no signal), exactly one line on stderr holding the field and the value it
// names, nothing on stdout and nothing written to the output folder.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using cfddem::test::run_command;
using cfddem::test::scratch_folder;
using cfddem::test::slurp;
using nlohmann::json;

namespace {

const fs::path kCorpus = CFDDEM_CORPUS_DIR;

std::string program_path(const std::string& name) {
  static const std::map<std::string, std::string> programs{{"cfddem", CFDDEM_BIN},
                                                           {"cfddem-advise", CFDDEM_ADVISE_BIN},
                                                           {"cfddem-study", CFDDEM_STUDY_BIN},
                                                           {"cfddem-report", CFDDEM_REPORT_BIN},
                                                           {"cfddem-bench", CFDDEM_BENCH_BIN}};
  return programs.at(name);
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// {corpus}, {source}: the corpus and the repository; {out}: the case's output folder, which
// must stay empty or absent; {file}: a plain file of the case (for "a folder that is a file");
// {cfddem}: the solver binary (a campaign's --solver).
std::string expand(std::string arg, const std::map<std::string, std::string>& places) {
  for (const auto& [key, value] : places) {
    for (auto at = arg.find(key); at != std::string::npos; at = arg.find(key, at + value.size())) {
      arg.replace(at, key.size(), value);
    }
  }
  return arg;
}

bool one_line(const std::string& text) {
  return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1 && text.size() > 1;
}

json manifest_of(const fs::path& file) { return json::parse(slurp(file)); }

// Runs every case of one manifest, each in its own folder under this test's scratch folder.
int run_manifest(const fs::path& file) {
  const json m = manifest_of(file);
  const std::string program = program_path(m.at("program").get<std::string>());
  const bool make_out = m.value("make_out", false);
  const fs::path scratch = scratch_folder("corpus-" + file.parent_path().filename().string() + "-" + file.stem().string());
  int cases = 0;
  for (const auto& c : m.at("cases")) {
    const auto name = c.at("case").get<std::string>();
    const fs::path dir = scratch / name;
    const fs::path out = dir / "out";
    fs::create_directories(dir);
    if (make_out) fs::create_directories(out);
    std::ofstream(dir / "a_file.txt") << "a file, not a folder\n";
    const std::map<std::string, std::string> places{{"{corpus}", kCorpus.string()},
                                                    {"{cfddem}", CFDDEM_BIN},
                                                    {"{source}", CFDDEM_SOURCE_DIR},
                                                    {"{out}", out.string()},
                                                    {"{file}", (dir / "a_file.txt").string()}};
    std::string command = "env OMP_WAIT_POLICY=passive timeout -s KILL 120 " + quoted(program);
    for (const auto& a : c.at("args")) command += " " + quoted(expand(a.get<std::string>(), places));
    const auto r = run_command(command, dir);
    INFO("case " << file.parent_path().filename().string() << "/" << file.stem().string() << ": " << name << " ("
                 << c.value("note", "") << ")\n$ " << command << "\nexit " << r.exit_code << ", stderr:\n"
                 << r.err << "stdout:\n" << r.out);
    CHECK(r.exit_code == 2);
    CHECK(one_line(r.err));
    for (const auto& e : c.at("expect")) CHECK_THAT(r.err, Contains(e.get<std::string>()));
    CHECK(r.out.empty());
    CHECK((!fs::exists(out) || fs::is_empty(out)));
    ++cases;
  }
  fs::remove_all(scratch);
  return cases;
}

std::vector<fs::path> manifests() {
  return {kCorpus / "scenes" / "cases.json",          kCorpus / "campaigns" / "cases.json",
          kCorpus / "literature" / "cases.json",      kCorpus / "cli" / "cfddem.json",
          kCorpus / "cli" / "cfddem-advise.json",     kCorpus / "cli" / "cfddem-study.json",
          kCorpus / "cli" / "cfddem-report.json",     kCorpus / "cli" / "cfddem-bench.json"};
}

}  // namespace

TEST_CASE("corpus: bad scenes make cfddem run exit 2 with one line and no results", "[corpus]") {
  CHECK(run_manifest(kCorpus / "scenes" / "cases.json") >= 40);
}

TEST_CASE("corpus: bad campaigns make cfddem-study run exit 2 with one line and no results", "[corpus]") {
  CHECK(run_manifest(kCorpus / "campaigns" / "cases.json") >= 20);
}

TEST_CASE("corpus: bad literature rows make cfddem-advise literature exit 2 with one line", "[corpus]") {
  CHECK(run_manifest(kCorpus / "literature" / "cases.json") >= 15);
}

TEST_CASE("corpus: bad command lines of cfddem", "[corpus]") { CHECK(run_manifest(kCorpus / "cli" / "cfddem.json") >= 8); }

TEST_CASE("corpus: bad command lines of cfddem-advise", "[corpus]") {
  CHECK(run_manifest(kCorpus / "cli" / "cfddem-advise.json") >= 15);
}

TEST_CASE("corpus: bad command lines of cfddem-study", "[corpus]") {
  CHECK(run_manifest(kCorpus / "cli" / "cfddem-study.json") >= 5);
}

TEST_CASE("corpus: bad command lines of cfddem-report", "[corpus]") {
  CHECK(run_manifest(kCorpus / "cli" / "cfddem-report.json") >= 3);
}

TEST_CASE("corpus: bad command lines of cfddem-bench", "[corpus]") {
  CHECK(run_manifest(kCorpus / "cli" / "cfddem-bench.json") >= 3);
}

// Every case has a unique name, a program, arguments and expectations, and every input file of
// the corpus belongs to a case (a file no case runs is a case that silently stopped running).
TEST_CASE("corpus: the manifests are well formed and every input file is used", "[corpus]") {
  std::set<std::string> names;
  std::string all_args;
  int total = 0;
  for (const auto& file : manifests()) {
    const json m = manifest_of(file);
    CHECK_NOTHROW(program_path(m.at("program").get<std::string>()));
    for (const auto& c : m.at("cases")) {
      const auto name = file.parent_path().filename().string() + "/" + file.stem().string() + "/" + c.at("case").get<std::string>();
      INFO(name);
      CHECK(names.insert(name).second);
      CHECK(c.at("expect").size() >= 1);
      for (const auto& a : c.at("args")) all_args += a.get<std::string>() + "\n";
      ++total;
    }
  }
  CHECK(total >= 60);
  for (const char* group : {"scenes", "campaigns", "literature"}) {
    for (const auto& entry : fs::directory_iterator(kCorpus / group)) {
      const auto file = entry.path().filename().string();
      if (!entry.is_regular_file() || file == "cases.json" || file == "base_scene.json" || file == "valid.json") continue;
      if (file.rfind("base_scene_", 0) == 0) continue;  // base scenes of campaign cases
      INFO(group << "/" << file);
      CHECK_THAT(all_args, Contains("{corpus}/" + std::string(group) + "/" + file));
    }
  }
}

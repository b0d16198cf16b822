// A stand-in for `cfddem run` and `cfddem check` in the study runner's tests: reads the scene the
// runner wrote, optionally sleeps, holds or fails like a diverged run, and writes a summary.json.
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

int main(int argc, char** argv) {
  // `check SCENE`: what cfddem-study asks of every run before it starts; "fake": {"refuse": "why"}
  // refuses it as cfddem would refuse a bad scene.
  if (argc == 3 && std::string(argv[1]) == "check") {
    const auto scene = nlohmann::json::parse(std::ifstream(argv[2]));
    const std::string refuse = scene.value("fake", nlohmann::json::object()).value("refuse", "");
    if (refuse.empty()) return 0;
    std::cerr << "cfddem: " << refuse << "\n";
    return 2;
  }
  if (argc < 5 || std::string(argv[1]) != "run" || std::string(argv[3]) != "--out") {
    std::cerr << "usage: fake_solver run SCENE --out DIR [--threads N]\n";
    return 2;
  }
  const auto scene = nlohmann::json::parse(std::ifstream(argv[2]));
  const std::string out = argv[4];
  const auto fake = scene.value("fake", nlohmann::json::object());
  std::this_thread::sleep_for(std::chrono::duration<double>(fake.value("sleep", 0.0)));
  // "hold": a file; the run waits while it exists (up to a minute), to be cancelled meanwhile.
  const std::string hold = fake.value("hold", "");
  for (int i = 0; !hold.empty() && std::ifstream(hold) && i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (fake.value("fail", false)) {
    std::cerr << "cfddem: step 17, t = 0.0017 s: void_fraction is NaN in cell (2, 0, 9)\n";
    return 1;
  }
  std::ofstream(out + "/series.csv") << "t,p\n0,500\n1,510\n";
  std::ofstream(out + "/summary.json") << nlohmann::json{{"cells", scene.at("grid").at("cells")},
                                                         {"method", scene.at("void_fraction").at("method")}}
                                              .dump();
  return 0;
}

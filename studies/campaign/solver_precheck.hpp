#pragma once
// Every planned run checked by the solver itself before a campaign writes anything: each run's scene
// goes to a private temporary folder and `SOLVER check SCENE` makes every check `cfddem run` makes
// before its first step. So an axis value of "fast" or -1, an unknown key in the base scene, or a
// --solver that is missing, a folder or no cfddem at all ends in exit 2 with --out untouched,
// instead of a campaign folder with every run in failed/. The study runner never parses a scene
// itself: the solver's own rules are the only ones.
#include <string>
#include <vector>

#include "studies/campaign/run_plan.hpp"

namespace cfddem::campaign {

// core::InputError naming the run and quoting the solver's message, or naming --solver.
void check_runs_with_solver(const std::vector<PlannedRun>& runs, const std::string& solver);

}  // namespace cfddem::campaign

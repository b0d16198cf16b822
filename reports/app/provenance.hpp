#pragma once
// What a report says about where it came from: the commit of the source tree and the
// machine it was built on.
#include <string>

namespace cfddem::report_app {

// "3f2a9c1 (clean)" / "3f2a9c1 (uncommitted changes)", or "unknown" outside a git checkout.
std::string source_commit();

// "vm: Intel(R) Xeon(R) ..., 2 cores, 24 GiB".
std::string machine_description();

}  // namespace cfddem::report_app

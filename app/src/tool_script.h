// The Python tools (tools/*.py) that `seiche plot`, `export` and `modes` run:
// installed (bin/../share/seiche/tools), beside the build
// (build/bin/../../tools), or in the source tree.
#pragma once

#include <filesystem>
#include <string>

#include "seiche/core/errors.h"

namespace seiche::app {

inline std::string tool_script(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path exe = fs::canonical("/proc/self/exe");
  for (const auto& c : {exe.parent_path() / "../share/seiche/tools" / name, exe.parent_path() / "../../tools" / name,
                        fs::path(SEICHE_SOURCE_DIR) / "tools" / name})
    if (fs::exists(c)) return fs::canonical(c).string();
  throw RunError("cannot find tools/" + name + " next to the seiche build");
}

}  // namespace seiche::app

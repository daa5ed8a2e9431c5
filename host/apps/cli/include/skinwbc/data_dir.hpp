// Where a tool finds the project's data (robots, scenarios, hil scripts), so that an installed tool
// needs no source tree. The data keep the source tree's layout under one root, so the relative paths
// inside them (a scenario's controller config, a config's URDF) hold wherever the root is:
//   $SKINWBC_DATA_DIR; else <prefix>/share/skinwbc beside an installed binary (<prefix>/bin/tool);
//   else, for a binary in the build tree, the source tree it was built from.
#pragma once
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace skinwbc::cli {

inline std::string data_root() {
  namespace fs = std::filesystem;
  if (const char* d = std::getenv("SKINWBC_DATA_DIR"); d && *d) return d;
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    const fs::path share = fs::path(exe).parent_path().parent_path() / "share" / "skinwbc";
    std::error_code ec;
    if (fs::is_directory(share / "host", ec)) return share.string();
  }
#ifdef SKINWBC_SOURCE_DIR
  return SKINWBC_SOURCE_DIR;
#else
  return "share/skinwbc";
#endif
}

// `what` is robots, scenarios or hil.
inline std::string data_dir(const std::string& what) {
  const char* sub = what == "robots" ? "host/model/robots" : what == "scenarios" ? "host/sim/scenarios" : "tests/hil";
  return data_root() + "/" + sub;
}

}  // namespace skinwbc::cli

// What every skinwbc tool's command line shares (CLI11).
#pragma once
#include <CLI/CLI.hpp>

#include <cmath>
#include <csignal>
#include <optional>
#include <cstdlib>
#include <string>

namespace skinwbc::cli {

// A number option's value must be finite: CLI11's Range, PositiveNumber and NonNegativeNumber let
// NaN through (its comparisons are false).
inline const CLI::Validator finite(
    [](std::string& s) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (end != s.c_str() && !std::isfinite(v)) return "'" + s + "' is not a finite number";
      return {};
    },
    "");

// Every floating-point option (CLI11's type name FLOAT) of the app and its subcommands gets
// `finite`. Call it after the options are added, before CLI11_PARSE.
inline void require_finite(CLI::App& app) {
  for (CLI::Option* o : app.get_options())
    if (o->get_type_name().rfind("FLOAT", 0) == 0) o->check(finite);  // "FLOAT", or "FLOAT:" and its validators
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_finite(*sub);
}

// CLI11's PositiveNumber and NonNegativeNumber, with a message a user can read (theirs prints the
// largest double as the range's end).
inline CLI::Validator sign_check(bool zero_allowed, const char* name) {
  return CLI::Validator(
      [zero_allowed](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end == s.c_str() || *end) return "'" + s + "' is not a number";
        if (!std::isfinite(v)) return "'" + s + "' is not a finite number";
        if (zero_allowed ? v >= 0 : v > 0) return {};
        return "'" + s + (zero_allowed ? "' must not be negative" : "' must be positive");
      },
      name);
}
inline const CLI::Validator positive = sign_check(false, "POSITIVE");
inline const CLI::Validator non_negative = sign_check(true, "NONNEGATIVE");

// Parses the command line, every floating-point option finite (require_finite). Returns the exit
// status when the tool stops here (--help: 0; a bad option: CLI11's, with its message), else none.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  require_finite(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return std::nullopt;
}

// A tool's command line into its `o`: a CLI::App described by `about`, with the options of the
// tool's own add_options(app, o) (found by argument-dependent lookup), parsed as parse() does.
template <class Options>
std::optional<int> parse_into(Options& o, const char* about, int argc, char** argv) {
  CLI::App app{about};
  add_options(app, o);
  return parse(app, argc, argv);
}

// SIGINT and SIGTERM set `flag`, which the tool's loop polls.
inline volatile std::sig_atomic_t* g_stop_flag = nullptr;
inline void stop_on_signals(volatile std::sig_atomic_t& flag) {
  g_stop_flag = &flag;
  std::signal(SIGINT, [](int) { *g_stop_flag = 1; });
  std::signal(SIGTERM, [](int) { *g_stop_flag = 1; });
}

}  // namespace skinwbc::cli

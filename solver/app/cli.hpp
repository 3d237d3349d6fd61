#pragma once
// What the sphst program's subcommands share: the --threads check, the exit codes and the parse
// that maps CLI11's usage errors onto them.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace sphst::cli {

// The exit codes of every subcommand (listed in --help).
constexpr int exit_ok = 0, exit_error = 1, exit_usage = 2, exit_blow_up = 3;
constexpr const char* exit_codes =
    "Exit codes: 0 done; 1 an I/O or internal error; 2 a usage, scene or checkpoint error (nothing "
    "written); 3 the run blew up (its output up to then is intact); 130 and 143 stopped by SIGINT or "
    "SIGTERM (a checkpoint is written: continue with --restart).";

// A whole number of `what`, at least `least` (e.g. --threads, --jobs, a resolution); CLI11's own
// range check would print the whole range of a double.
inline CLI::Validator whole_number_at_least(int least, std::string what) {
  return CLI::Validator(
      [least, what](std::string& value) -> std::string {
        int n = 0;
        const char* end = value.data() + value.size();
        const auto [stop, error] = std::from_chars(value.data(), end, n);
        if (error != std::errc() || stop != end || n < least)
          return "must be a whole number of " + what + ", at least " + std::to_string(least) + " (got " + value + ")";
        return {};
      },
      "N");
}

// --threads: a whole number of OpenMP threads, at least 1.
inline CLI::Validator thread_count() { return whole_number_at_least(1, "threads"); }

// A finite number above `least` (or, when `or_equal`, at least it).
inline CLI::Validator number_above(double least, bool or_equal = false) {
  return CLI::Validator(
      [least, or_equal](std::string& value) -> std::string {
        double x = 0;
        const char* end = value.data() + value.size();
        const auto [stop, error] = std::from_chars(value.data(), end, x);
        if (error != std::errc() || stop != end || !std::isfinite(x) || x < least || (!or_equal && x == least))
        {
          char bound[32];
          std::snprintf(bound, sizeof bound, "%g", least);
          return std::string("must be a number ") + (or_equal ? "at least " : "above ") + bound + " (got " + value + ")";
        }
        return {};
      },
      "X");
}

// Parses the command line: 0 after --help or --version, a subcommand's own code when it ran
// while parsing (CLI::RuntimeError, e.g. `sphst geometry`), exit_usage for a usage error (CLI11
// prints its message), -1 when the program should go on.
inline int parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_usage;
  }
}

}  // namespace sphst::cli

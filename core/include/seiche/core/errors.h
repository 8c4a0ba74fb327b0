// Typed, always-on errors. Library code throws; `main` is the one place that
// catches (exit code 2 for InputError, 1 for RunError).
#pragma once

#include <stdexcept>
#include <string>

namespace seiche {

/// A bad scene or command line: names the YAML path, line, value and what is
/// allowed. Thrown before anything is written.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A run that went wrong (NaN, inverted element, Newton failure, particle
/// leaving the tank): what, where and when. Output written so far stays.
class RunError : public std::runtime_error {
 public:
  RunError(const std::string& what, const std::string& where, double time)
      : std::runtime_error(what + " (" + where + ", t = " + std::to_string(time) + " s)"),
        time_(time) {}
  explicit RunError(const std::string& message)
      : std::runtime_error(message), time_(-1.0) {}
  double time() const { return time_; }

 private:
  double time_;
};

/// Always-on check (deal.II's Assert vanishes in release builds).
#define SEICHE_CHECK(cond, msg)                                                  \
  do {                                                                           \
    if (!(cond)) throw ::seiche::RunError(std::string("internal check failed: ") \
                                          + #cond + ": " + (msg));               \
  } while (0)

}  // namespace seiche

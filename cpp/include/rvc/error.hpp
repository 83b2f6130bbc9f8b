// Error types of rvc. Every message names the offending quantity and the limit it broke.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace rvc {

/// Base of every error rvc throws (Python: rvc.Error).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Malformed input: NaN, inf, wrong sizes, bad keyword combinations (rvc.InvalidInputError).
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// Well-formed input that no trajectory of the requested kind can satisfy
/// (rvc.InfeasibleTrajectoryError).
class Infeasible : public Error {
 public:
  using Error::Error;
};

/// A pose outside the robot's reach (rvc.UnreachablePoseError).
class Unreachable : public Error {
 public:
  using Error::Error;
};

/// Concatenates its arguments with operator<< (numbers with 6 significant digits).
template <typename... Args>
std::string str(const Args&... args) {
  std::ostringstream os;
  os.precision(6);
  (os << ... << args);
  return os.str();
}

}  // namespace rvc

// A rule's right-hand side could not be computed (integer overflow, a negative delay, a time
// past the largest): fas::Error of kind Run, naming the rule.
#pragma once

#include <string>

#include "fas/error.h"

namespace fas {

class RunError : public Error {
 public:
  RunError(std::string rule, const std::string& message) : Error(ErrorKind::Run, message, std::move(rule)) {}
};

}  // namespace fas

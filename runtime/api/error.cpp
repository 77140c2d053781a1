#include "fas/error.h"

namespace fas {

const char* error_kind_name(ErrorKind k) {
  switch (k) {
    case ErrorKind::Load: return "load";
    case ErrorKind::Compile: return "compile";
    case ErrorKind::Input: return "input";
    case ErrorKind::Run: return "run";
    case ErrorKind::Scenario: return "scenario";
  }
  return "?";
}

}  // namespace fas

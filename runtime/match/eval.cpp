#include "match/eval.h"

namespace fas {

std::string_view eval_error_text(EvalError e) {
  switch (e) {
    case EvalError::None: return "";
    case EvalError::NotANumber: return "arithmetic or ordering on a value that is not a number";
    case EvalError::Overflow: return "integer overflow";
    case EvalError::DivisionByZero: return "division by zero";
    case EvalError::NotAnInteger: return "'%' of a decimal";
    case EvalError::NotFinite: return "a decimal result that is not finite (infinity or NaN)";
  }
  return "";
}

}  // namespace fas

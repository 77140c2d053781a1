// `fasc compile --emit cpp NAME`: a compiled rule set as C++ a host compiles into its program
// (as CLIPS's constructs-to-c), so it needs no file at run time. The code holds the .fasb's
// bytes and loads them with RuleSet::load_memory, so it behaves exactly as the file does.
#pragma once

#include <string>
#include <string_view>

namespace fas {

struct EmittedCpp {
  std::string header, source;
};

// `name` is the function's name (a C++ identifier), `header_name` what the source includes.
EmittedCpp emit_cpp(std::string_view fasb, const std::string& name, const std::string& header_name);

// The identifier made of a path's file name: letters, digits and underscores ("two-robot" ->
// "two_robot"; a leading digit gets an underscore).
std::string cpp_identifier(std::string_view stem);

}  // namespace fas

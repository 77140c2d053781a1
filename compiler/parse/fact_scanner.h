// A fast path of the parse phase for data files: a file that holds only `init { ... }` blocks of
// ground facts (symbols, integers, decimals, strings) and comments is read by a hand-written
// scanner instead of the ANTLR parser, which spends most of its time and memory on its tree
// there (a 100,000-fact file: 3 s and 550 MiB through ANTLR). The scanner gives the same
// syntax tree, locations included, or nothing at all: on anything else (a rule, a variable, a
// nested tuple, a syntax error, a number out of range, a non-ASCII byte whose column ANTLR
// counts in code points) it declines and the full grammar parses the file, with its
// diagnostics. So the fast path never changes what a file means or how its errors read.
#pragma once

#include <optional>

#include "ast/ast.h"
#include "source/source_manager.h"

namespace fas::parse {

std::optional<ast::FasFile> scan_fact_file(const SourceFile& source, SourceId file);

}  // namespace fas::parse

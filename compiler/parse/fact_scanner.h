// A fast path of the parse phase for data files: a file that holds only `init { ... }` blocks of
// ground facts (symbols, integers, decimals, strings) and comments is read by a hand-written
// scanner instead of the ANTLR parser, which spends most of its time and memory on its tree
// there (a 100,000-fact file: 3 s and 550 MiB through ANTLR). The scanner gives the same
// syntax tree, locations included, or nothing at all: on anything else (a rule, a variable, a
// nested tuple, a syntax error, a number out of range, a non-ASCII byte whose column ANTLR
// counts in code points) it declines and the full grammar parses the file, with its
// diagnostics. So the fast path never changes what a file means or how its errors read.
//
// A reader that needs no tree (instance facts for a compiled rule set: a million facts are
// 450 MB of tree) takes the tuples' literals one tuple at a time instead (scan_fact_literals).
#pragma once

#include <optional>
#include <span>

#include "ast/ast.h"
#include "source/source_manager.h"

namespace fas::parse {

std::optional<ast::FasFile> scan_fact_file(const SourceFile& source, SourceId file);

class FactVisitor {
 public:
  virtual ~FactVisitor() = default;
  // At most this many tuples and fields follow (an upper bound, before the first tuple).
  virtual void reserve(std::size_t tuples, std::size_t fields) = 0;
  // One tuple's fields, as the tree would hold them; false stops the scan.
  virtual bool fact(std::span<const ast::Literal> fields) = 0;
};

// Hands each fact of `source` to `visitor`, in order. True when the file is all init blocks of
// ground facts as scan_fact_file takes them (bytes outside ASCII allowed: no column is
// reported) and the visitor took every fact; false otherwise, after whatever facts came before.
bool scan_fact_literals(const SourceFile& source, FactVisitor& visitor);

}  // namespace fas::parse

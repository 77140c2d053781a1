// What a source file must be before a parser reads it (docs/reliability.md): valid UTF-8 (ANTLR's
// input stream aborts on anything else), brackets and runs of prefix
// `-` nested at most kMaxExprDepth deep (the generated parser recurses once a level, and a deep
// enough file would overflow the stack), and every block comment closed. Each failure is a
// diagnostic at its byte's line and column.
#pragma once

#include <cstddef>

#include "diag/diagnostic.h"
#include "detail/limits.h"

namespace fas::parse {

// Rule files go through the full grammar: `fasc check` peaks at about 230 bytes a byte of input
// (docs/reliability.md). Data files of ground facts take the fact scanner's path, about 31 bytes
// a byte, up to the loader's limit (LoadOptions::max_source_bytes, 256 MiB unless --max-input).
inline constexpr std::size_t kMaxGrammarBytes = std::size_t{16} << 20;

// Brackets: an expression's levels plus those of the file's structure around it (a rule's
// block, a section's tuple, a `not { }`).
inline constexpr int kMaxBracketDepth = kMaxExprDepth + 8;

struct Lexicon {
  bool block_comments = true;  // `/* ... */`
  bool strings = true;         // "..." with backslash escapes
};
inline constexpr Lexicon kFasLexicon{true, true};
inline constexpr Lexicon kAogLexicon{false, false};

// True when the file may be parsed; else the reasons are in `diags`.
bool check_source(const SourceManager& sources, SourceId file, Lexicon lex, Diagnostics& diags);

}  // namespace fas::parse

// `fasc fmt`: the one canonical layout of .fas and .aog files, comments kept. It works on the
// tokens as written (parse/lex.h), so it changes whitespace only: the tokens, comments included,
// are the same before and after (tests/unit/format checks it on every shipped file).
//
// The layout:
// - declarations (`rule`, `init`, `graph`, ...) start a line at column 0; a blank line between
//   two lines stays (one, however many there were);
// - a block `{ ... }` written on one line, with no comment in it, stays on one line; any other
//   block puts `{` at the end of its line, its contents indented two spaces a level, `}` alone;
// - in a rule each section (`pre`, `delete`, `add`, ...), in a heuristic each item, and in a
//   graph each statement (`parts`, `node`, `op`) starts a line; a line the writer broke stays
//   broken, its continuation indented two more spaces;
// - one space between tokens, none inside parentheses or before `,` `;`, none around the `:` of
//   a slot's type (`?n:int`), none after a sign (`-?x`);
// - a comment after code on its line stays there, two spaces after it; one on its own line is
//   indented as the code around it.
#pragma once

#include <string>

namespace fas {

enum class SourceKind { Fas, Aog };

// The canonical layout of `text` (a file that parses: check it first). Applying it twice
// gives what applying it once gives.
std::string format_source(const std::string& text, SourceKind kind);

// Whether two texts have the same tokens, comments included (what formatting must keep).
bool same_tokens(const std::string& a, const std::string& b, SourceKind kind);

}  // namespace fas

" Vim syntax file for fasc's rule language (.fas); docs/language.md is its reference.
" Install: copy grammar/editors/vim/{syntax,ftdetect} into ~/.vim (or a package's folder).
if exists("b:current_syntax")
  finish
endif

syn keyword fasKeyword import priorities states init rule pre precondition delete add action
syn keyword fasKeyword delay priority unconditional every NULL goal not plan heuristic held
syn keyword fasKeyword units robots fetch op_time
syn match   fasVariable "?[A-Za-z_][A-Za-z0-9_]*\(:[A-Za-z_][A-Za-z0-9_]*\)\="
syn match   fasCall     "\<[A-Za-z_][A-Za-z0-9_]*("me=e-1
syn match   fasNumber   "\(\<\|-\)[0-9]\+\(\.[0-9]\+\([eE][+-]\=[0-9]\+\)\=\)\=\>"
syn match   fasOperator "<-\|==\|!=\|<=\|>="
syn region  fasString   start=+"+ skip=+\\.+ end=+"+ oneline
syn match   fasComment  "//.*$"
syn region  fasComment  start="/\*" end="\*/"

hi def link fasKeyword  Keyword
hi def link fasVariable Identifier
hi def link fasCall     Function
hi def link fasNumber   Number
hi def link fasOperator Operator
hi def link fasString   String
hi def link fasComment  Comment

let b:current_syntax = "fas"

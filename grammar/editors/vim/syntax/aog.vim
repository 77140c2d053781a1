" Vim syntax file for AND/OR graph files (.aog); docs/aog.md is the format.
if exists("b:current_syntax")
  finish
endif

syn keyword aogKeyword graph parts node op weight time
syn match   aogCall     "\<[A-Za-z_][A-Za-z0-9_]*\s*("me=e-1
syn match   aogNumber   "\<[0-9]\+\(\.[0-9]\+\([eE][+-]\=[0-9]\+\)\=\)\=\>"
syn match   aogOperator "<-"
syn match   aogComment  "//.*$"

hi def link aogKeyword  Keyword
hi def link aogCall     Function
hi def link aogNumber   Number
hi def link aogOperator Operator
hi def link aogComment  Comment

let b:current_syntax = "aog"

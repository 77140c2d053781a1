// The AND/OR graph file (.aog), as ../shared/spec/aog.md fixes it (docs/aog.md).
grammar Aog;

file : graph EOF ;

graph : GRAPH name '{' graphItem* '}' ;
graphItem
  : PARTS '{' name* '}'                               # partsItem
  | NODE name '{' name* '}'                           # nodeItem
  | OP name name name '<-' name* opAttr* ';'          # opItem
  ;
opAttr
  : WEIGHT number       # weightAttr
  | TIME timeSpec       # timeAttr
  ;
timeSpec
  : number                                          # timeConst
  | name '(' (number (',' number)*)? ')'            # timeDist
  ;
number : '-'? (INT | DECIMAL) ;
// The keywords are names too wherever a name may stand (a part may be called `time`).
name : ID | GRAPH | PARTS | NODE | OP | WEIGHT | TIME ;

GRAPH  : 'graph' ;
PARTS  : 'parts' ;
NODE   : 'node' ;
OP     : 'op' ;
WEIGHT : 'weight' ;
TIME   : 'time' ;

ID      : [A-Za-z_] [A-Za-z0-9_]* ;
DECIMAL : [0-9]+ '.' [0-9]+ ([eE] [+-]? [0-9]+)? ;
INT     : [0-9]+ ;

// Kept on the hidden channel for `fasc fmt`; the parser never sees them.
LINE_COMMENT : '//' ~[\r\n]* -> channel(HIDDEN) ;
WS           : [ \t\r\n]+ -> skip ;

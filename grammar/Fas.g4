// The .fas rule language (docs/language.md is its reference).
grammar Fas;

file : item* EOF ;

item
  : importDecl
  | statesBlock
  | initBlock
  | ruleDecl
  | goalDecl
  | prioritiesDecl
  | heuristicDecl
  ;

// The search's estimate: `heuristic zero`, or `heuristic assembly { held (Holds ?_ ?a) ... }`.
heuristicDecl : HEURISTIC ID ('{' heuristicItem* '}')? ;
heuristicItem
  : HELD tuple            # heldItem
  | UNITS tuple           # unitsItem
  | ROBOTS INT            # robotsItem
  | FETCH number          # fetchItem
  | OP_TIME number        # opTimeItem
  ;
number : INT | DECIMAL ;

importDecl     : IMPORT STRING ';'? ;
prioritiesDecl : PRIORITIES signedInt ';'? ;

statesBlock : STATES '{' shape* '}' ;
shape       : '(' shapeField* ')' ;
shapeField
  : VAR (':' ID)?       # shapeSlot
  | literal             # shapeConst
  | keyword             # shapeKeyword
  ;

initBlock : INIT '{' tuple* '}' ;

ruleDecl : RULE ID '{' section* '}' ;
section
  : PRE ':'? condition*                          # preSection
  | DELETE ':'? deleteItem*                      # deleteSection
  | ADD ':'? tuple*                              # addSection
  | ACTION ':'? (KW_NULL | tuple*)                  # actionSection
  | DELAY ':'? delaySpec                         # delaySection
  | PRIORITY ':'? signedInt                      # prioritySection
  | UNCONDITIONAL ':'? (KW_NULL | EVERY delaySpec)  # unconditionalSection
  ;

goalDecl : GOAL ':'? ('{' condition* '}' | condition+) ;

condition
  : (VAR '<-')? tuple                      # patternCond
  | NOT tuple                              # notCond
  | NOT '{' tuple test* '}'                # notBlockCond
  | test                                   # testCond
  ;
// `not { (edge ?b ?p ?_) ?p != ?q }`: no fact matches the pattern with these tests holding.
test : expr op=('=='|'!='|'<'|'<='|'>'|'>=') expr ;

deleteItem
  : tuple    # deleteTuple
  | VAR      # deleteFact
  ;

// A lookup `(Time Robot ?r op1)` names a fact whose missing last field is the duration.
delaySpec
  : lookup                 # delayLookup
  | expr (PLAN expr)?      # delayExpr
  ;
lookup : '(' word field* ')' ;

tuple : '(' field* ')' ;
field
  : keyword   # keywordField
  | expr      # exprField
  ;

expr
  : '-' expr                          # negExpr
  | expr op=('*'|'/'|'%') expr        # mulExpr
  | expr op=('+'|'-') expr            # addExpr
  | CALL (expr (',' expr)*)? ')'      # callExpr
  | '(' expr ')'                      # parenExpr
  | literal                           # literalExpr
  | VAR                               # varExpr
  ;

literal : ID | INT | DECIMAL | STRING ;
signedInt : '-'? INT ;
word : ID | keyword ;
// Keywords are reserved only where a section or declaration may start; inside a fact they are
// plain symbols, so `(Robot add)` is a fact like any other.
keyword
  : IMPORT | PRIORITIES | STATES | INIT | RULE | PRE | DELETE | ADD | ACTION | DELAY | PRIORITY
  | UNCONDITIONAL | EVERY | KW_NULL | GOAL | NOT | PLAN | HEURISTIC | HELD | UNITS | ROBOTS | FETCH | OP_TIME
  ;

IMPORT        : 'import' ;
PRIORITIES    : 'priorities' ;
STATES        : 'states' ;
INIT          : 'init' ;
RULE          : 'rule' ;
PRE           : 'pre' | 'precondition' ;
DELETE        : 'delete' ;
ADD           : 'add' ;
ACTION        : 'action' ;
DELAY         : 'delay' ;
PRIORITY      : 'priority' ;
UNCONDITIONAL : 'unconditional' ;
EVERY         : 'every' ;
KW_NULL          : 'NULL' ;
GOAL          : 'goal' ;
NOT           : 'not' ;
PLAN          : 'plan' ;
HEURISTIC     : 'heuristic' ;
HELD          : 'held' ;
UNITS         : 'units' ;
ROBOTS        : 'robots' ;
FETCH         : 'fetch' ;
OP_TIME       : 'op_time' ;

VAR     : '?' [A-Za-z_] [A-Za-z0-9_]* ;
// A call is a name glued to its '(' (`uniform(1, 3)`), so `(A B (1 + 2))` stays a tuple of three.
CALL    : [A-Za-z_] [A-Za-z0-9_]* '(' ;
ID      : [A-Za-z_] [A-Za-z0-9_]* ;
// A '-' glued to a digit is a sign: `(Count arrivals -1)` has three fields, `?k - 1` subtracts.
DECIMAL : '-'? [0-9]+ '.' [0-9]+ ([eE] [+-]? [0-9]+)? ;
INT     : '-'? [0-9]+ ;
STRING  : '"' (~["\\\r\n] | '\\' ["\\nt])* '"' ;

// Comments are kept on the hidden channel: the parser never sees them, `fasc fmt` does.
LINE_COMMENT  : '//' ~[\r\n]* -> channel(HIDDEN) ;
BLOCK_COMMENT : '/*' .*? '*/' -> channel(HIDDEN) ;
WS            : [ \t\r\n]+ -> skip ;

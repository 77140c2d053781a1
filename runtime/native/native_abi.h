/* The seam between the runtime and a native module (a rule set's matcher compiled to C++ by
 * `fasc compile --native`, docs/native.md). Plain C types only: the runtime loads a module with
 * dlopen, finds fasc_native_module_v1, checks every field below before it calls anything, and
 * then drives the module with the facts coming and going; the module gives back activations
 * through the host's callbacks. The generated sources include a copy of this header. */
#ifndef FASC_NATIVE_ABI_H
#define FASC_NATIVE_ABI_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised whenever any struct here, the value layout or the callbacks' meaning changes. */
#define FASC_NATIVE_ABI 6
/* A level of a match with no fact (a `not`). */
#define FASC_NO_FACT 0xFFFFFFFFu
/* The rule index the goal's matches are reported under (it has no activation). */
#define FASC_GOAL_RULE 0xFFFFFFFFu
/* create()'s flags. RECOMPUTE: the matcher keeps its memories and indexes only, and reports no
 * matches through the host; matches() and goal_matches() join them afresh at each call (what a
 * search asks once a node). */
#define FASC_NATIVE_RECOMPUTE 1u

/* A fact's field, laid out as fas::Value: the payload (an integer, a decimal's bits, or a
 * symbol's or string's id), then the kind (0 symbol, 1 integer, 2 decimal, 3 string). */
typedef struct fasc_value {
  int64_t bits;
  uint8_t kind;
} fasc_value;

/* The host keeps every fact's fields, and the module reads them where they are: `*fields` is
 * the start of the host's pool of fields (fasc_value each), and a fact's are at the offset
 * insert() and unerase() gave, there while the fact is. The pool may move between calls; the
 * host keeps *fields current before each call into the module, which reads it afresh in each.
 *
 * What the module calls: a new match of rule `rule` (its facts per level, FASC_NO_FACT at a
 * `not`) gives an activation handle; a match that goes takes its handle back. The goal's matches
 * are counted in the module and never reported. With its undo log kept (keep_log), a match that
 * goes suspends its activation instead (out of the agenda, its handle still its own), and an
 * undo brings it back (resume) or removes it. */
typedef struct fasc_native_host {
  void* ctx;
  const fasc_value* const* fields;
  uint32_t (*add)(void* ctx, uint32_t rule, const uint32_t* facts);
  void (*remove)(void* ctx, uint32_t handle);
  void (*suspend)(void* ctx, uint32_t handle);
  void (*resume)(void* ctx, uint32_t handle);
} fasc_native_host;

typedef struct fasc_native_module {
  uint32_t abi;                  /* FASC_NATIVE_ABI */
  const char* runtime_version;   /* fas::kVersion of the fasc that generated it */
  uint64_t support_hash;         /* of the support headers the module was compiled with */
  uint64_t network_hash;         /* of the rule set it matches (fas::native_network_hash) */
  const unsigned char* fasb;     /* the rule set itself, as a .fasb file's bytes */
  uint64_t fasb_size;
  const char* name;              /* the rule set's name, for messages */
  /* One matcher: its memories start empty (no facts); `flags`: FASC_NATIVE_RECOMPUTE or 0. */
  void* (*create)(const fasc_native_host* host, uint32_t flags);
  void (*destroy)(void* matcher);
  /* A fact entered the state list (its `arity` fields at `offset` in the host's pool), or is
   * about to leave it. `hold` nonzero: the host holds the fact that leaves (its id and its
   * fields at the same offset stay its own until it comes back: a search's erase). A recomputing
   * matcher may then keep it in its memories, dead (its joins skip it), and make it live again
   * when it comes back, by insert or unerase, under that id at that offset. */
  void (*insert)(void* matcher, uint32_t fact, uint32_t offset, uint32_t arity);
  void (*erase)(void* matcher, uint32_t fact, int hold);
  /* From now on, log every change for the undos below (a search's backtracking). */
  void (*keep_log)(void* matcher);
  /* The log's size: taken before an insert or erase, it is what undoing that change goes back to. */
  uint64_t (*log_mark)(const void* matcher);
  /* Undo insert(fact) (the newest change not undone, logged from `mark`): the matches it made go,
   * the ones it blocked come back, without matching; `hold` as erase's (an insert that brought
   * a held fact back, undone: it is held again). */
  void (*uninsert)(void* matcher, uint32_t fact, uint64_t mark, int hold);
  /* Undo erase(fact) likewise: the fact is back, under the same id, its fields at `offset`. */
  void (*unerase)(void* matcher, uint32_t fact, uint32_t offset, uint32_t arity, uint64_t mark);
  /* The matches of the goal's conditions that hold now. */
  uint64_t (*goal_matches)(void* matcher);
  /* A recomputing matcher's matches now, of the unconditional rules (periodic 1) or of the others
   * (0), in no particular order: per match its rule, then its facts per level (as many as the
   * rule has, FASC_NO_FACT at a `not`), into a buffer of the matcher's, valid until the next
   * call of matches or goal_matches; `words` gets the buffer's length. */
  const uint32_t* (*matches)(void* matcher, int periodic, uint64_t* words);
  /* A firing of rule `rule` evaluated (it needs no matcher): `rows` holds its match's facts'
   * fields per level (null at a `not`). Writes the fields of its adds, then of its actions, in
   * the order the rule writes them, into `out`, and its delay's value into `delay` when the
   * delay is computed. 0 when an expression cannot be computed (the host's interpreter then
   * says which and why), else 1. */
  int (*evaluate)(uint32_t rule, const fasc_value* const* rows, fasc_value* out, fasc_value* delay);
} fasc_native_module;

typedef const fasc_native_module* (*fasc_native_entry)(void);

#ifdef __cplusplus
}
#endif

#endif

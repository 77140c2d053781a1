// How an environment finds its activations (engine/environment.h), and a search's choice of it
// (detail/search.h).
#pragma once

namespace fas {

enum class MatchKind {
  // Kept from the facts' deltas, in the agenda: the RETE interpreter's network, or the rule set's
  // native module keeping its matches (and, under a search, an undo log of them).
  Incremental,
  // With a native module: it keeps only its memories and indexes from the deltas, and its joins
  // run afresh each time the activations are asked for (a search asks once a node); the agenda
  // stays empty. Without one, Incremental (the interpreter's memories are its network).
  Recompute,
  // Every rule rematched against the whole state at each ask: the reference matcher.
  Naive,
};

}  // namespace fas

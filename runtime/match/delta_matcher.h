// The matcher seam: what the environment tells an incremental matcher and asks of it. Behind
// it, the RETE interpreter (match/rete_matcher.h) or a rule set's generated native module
// (native/native_matcher.h); both keep the same agenda from the same deltas, so a run is the
// same run on either (docs/architecture.md, "two back ends").
#pragma once

#include <cstddef>
#include <vector>

#include "detail/agenda.h"
#include "detail/working_memory.h"

namespace fas {

class DeltaMatcher {
 public:
  DeltaMatcher() = default;
  DeltaMatcher(const DeltaMatcher&) = delete;
  DeltaMatcher& operator=(const DeltaMatcher&) = delete;
  virtual ~DeltaMatcher() = default;

  // Call after wm.insert(...) made a new fact.
  virtual void on_insert(FactId f) = 0;
  // Call before wm.erase(f): the fact's fields are read while its matches are undone.
  virtual void on_erase(FactId f) = 0;
  // Call before wm.erase(f, Keep::Entry): the fact goes as on_erase, and is held (its id and
  // fields its own until it is revived). A matcher may keep it in its memories, out of every
  // match, for the revival (an on_insert or undo_erase of f with its fields where they were).
  virtual void on_hold(FactId f) { on_erase(f); }
  // The matches of the goal's conditions that hold now.
  [[nodiscard]] virtual std::size_t goal_matches() const = 0;

  // Backtracking (a search's undo trail). A matcher may keep an undo log from keep_log() on, so
  // that undoing a fact's coming or going puts back what the matcher had instead of matching
  // again; log_mark(), taken before on_insert or on_erase, is what the undo goes back to. The
  // undos come newest first, each with the working memory as it was right after the change. One
  // that keeps no log (the RETE interpreter) matches the fact out or in again.
  virtual void keep_log() {}
  [[nodiscard]] virtual std::size_t log_mark() const { return 0; }
  // Undoes on_insert(f); f is still in the working memory, and leaves it after.
  virtual void undo_insert(FactId f, [[maybe_unused]] std::size_t mark) { on_erase(f); }
  // Undoes on_insert(f) of a revived f (it leaves the working memory held, as on_hold).
  virtual void undo_insert_held(FactId f, std::size_t mark) { undo_insert(f, mark); }
  // Undoes on_erase(f) or on_hold(f); f is back in the working memory, under the same id.
  virtual void undo_erase(FactId f, [[maybe_unused]] std::size_t mark) { on_insert(f); }

  // A matcher may keep no agenda (recomputes()): it follows the facts into its memories and
  // indexes only, and joins them afresh when asked for the activations, which it gives in agenda
  // order (the unconditional rules' with `periodic`, else the others'), as the naive matcher does.
  [[nodiscard]] virtual bool recomputes() const { return false; }
  virtual void activations([[maybe_unused]] bool periodic, std::vector<Activation>& out) const { out.clear(); }
};

}  // namespace fas

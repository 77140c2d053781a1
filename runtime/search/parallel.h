// Parallel IDA* by tree splitting with a shared bound (issue 13; the seed's reference [8] names
// Powley and Korf's parallel window search, the other classic way). Every iteration has one
// bound. Small iterations run on one thread, exactly as the serial search does them, so a search
// that ends early has the serial search's schedule and counts. From the first iteration after
// one of `SearchOptions::parallel_from` nodes or more (50,000, a fraction of a second), each
// iteration is split: the tree within the bound is walked to a depth where there are enough
// nodes for every thread to take many, and the threads take those subtrees from a common list,
// each with its own environment and estimator (kept from iteration to iteration), all with one
// transposition table (search/transposition_table.h, lockless). The least f beyond the bound
// over all of them is the next bound. A schedule found in an iteration is optimal (every bound
// below failed), so its makespan is the serial search's, though it may be another schedule of
// that makespan.
#pragma once

#include "detail/search.h"

namespace fas::search {

SearchResult parallel_plan(const CompiledRules& rs, const SearchOptions& o);

}  // namespace fas::search


#include "search/ida_star.h"
#include "search/parallel.h"

namespace fas {

const char* proof_name(Proof p) {
  switch (p) {
    case Proof::Optimal: return "optimal";
    case Proof::OptimalNondelay: return "optimal-nondelay";
    case Proof::BestFound: return "best-found";
  }
  return "?";
}

SearchResult plan_schedule(const CompiledRules& rs, const SearchOptions& options) {
  if (options.threads > 1) return search::parallel_plan(rs, options);
  return search::IdaStar(rs, options).run();
}

}  // namespace fas

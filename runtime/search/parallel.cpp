#include "search/parallel.h"

#include <chrono>
#include <exception>
#include <memory>
#include <thread>

#include "search/ida_star.h"

namespace fas::search {

namespace {

// Enough subtrees per thread that one large subtree leaves the others work, few enough that
// walking to them and finding each again costs little.
constexpr std::size_t kItemsPerThread = 16;
constexpr std::size_t kMaxCut = 24;

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

SearchResult parallel_plan(const CompiledRules& rs, const SearchOptions& o) {
  SharedSearch shared;
  IdaStar lead(rs, o, &shared);  // the serial iterations and the splits
  // The threads' searches, made at the first split.
  SearchOptions wo = o;
  wo.on_progress = nullptr;
  wo.on_progress_end = nullptr;
  std::vector<std::unique_ptr<IdaStar>> workers;
  DiveResult first = lead.first_dive();
  shared.nodes.fetch_add(first.expanded, std::memory_order_relaxed);
  SearchStats& stats = lead.stats();
  stats.threads = o.threads;
  stats.thread_expanded.assign(o.threads, 0);

  Time bound = lead.root_bound();
  bool found = false;
  Time best_time;
  std::vector<PlanStep> best;
  std::string stopped_by;
  std::uint64_t last_iteration = 0;  // nodes of the last iteration (0: none yet)
  bool split = false;
  double busy = 0, offered = 0;       // thread-seconds searching, and available, when split
  std::vector<NodePath> items;
  std::vector<Time> values;
  double next_progress = 1;
  while (!shared.stop.load(std::memory_order_relaxed)) {
    lead.set_bound_reached(bound);
    if (first.found && bound >= first.makespan) break;  // nothing shorter than the dive's
    ++stats.iterations;
    std::uint64_t before = shared.nodes.load(std::memory_order_relaxed);
    Time next;
    split = split || (o.parallel_from == 0 || last_iteration >= o.parallel_from);
    if (!split) {
      next = lead.iterate(bound);
      if (lead.found()) {
        found = true;
        best_time = lead.best_time();
        best = lead.best();
      }
    } else {
      if (workers.empty())  // their budgets' clocks run from the search's start (shared.start)
        for (unsigned t = 0; t < o.threads; ++t) workers.push_back(std::make_unique<IdaStar>(rs, wo, &shared, &lead.table()));
      double split_start = now_seconds();
      // The split: deeper until there are enough subtrees (or the tree is that narrow).
      Time least;
      for (std::size_t cut = 1;; ++cut) {
        items.clear();
        least = lead.frontier(bound, cut, items);
        if (lead.found() || lead.stopped() || items.empty() || items.size() >= kItemsPerThread * o.threads ||
            cut >= kMaxCut)
          break;
      }
      if (lead.found()) {
        found = true;
        best_time = lead.best_time();
        best = lead.best();
      }
      next = least;
      if (!found && !lead.stopped() && !items.empty()) {
        values.assign(items.size(), Time::infinity());
        std::atomic<std::size_t> take{0};
        std::atomic<int> winner{-1};
        std::vector<double> searching(workers.size(), 0);
        std::vector<std::exception_ptr> failed(workers.size());
        auto work = [&](std::size_t w) {
          IdaStar& s = *workers[w];
          std::uint64_t had = s.stats().expanded;
          double t0 = now_seconds();
          try {
            for (std::size_t i; (i = take.fetch_add(1, std::memory_order_relaxed)) < items.size();) {
              Time v = s.search_item(items[i], bound);
              if (s.found()) {
                int none = -1;
                winner.compare_exchange_strong(none, static_cast<int>(w));
                shared.stop.store(true, std::memory_order_relaxed);
                break;
              }
              if (s.stopped()) break;
              values[i] = v;
            }
          } catch (...) {
            failed[w] = std::current_exception();
            shared.stop.store(true, std::memory_order_relaxed);
          }
          searching[w] = now_seconds() - t0;
          stats.thread_expanded[w] += s.stats().expanded - had;
        };
        std::vector<std::thread> threads;
        for (std::size_t w = 1; w < workers.size(); ++w) threads.emplace_back(work, w);
        work(0);
        for (std::thread& t : threads) t.join();
        double end = now_seconds();
        for (const std::exception_ptr& e : failed)
          if (e) std::rethrow_exception(e);
        for (double b : searching) busy += b;
        offered += (end - split_start) * static_cast<double>(workers.size());
        if (winner.load() >= 0) {
          IdaStar& s = *workers[static_cast<std::size_t>(winner.load())];
          found = true;
          best_time = s.best_time();
          best = s.best();
        }
        for (Time v : values) next = std::min(next, v);
      }
    }
    last_iteration = shared.nodes.load(std::memory_order_relaxed) - before;
    if (found || shared.stop.load(std::memory_order_relaxed)) break;
    if (o.on_progress) {
      double s = lead.budget().seconds();
      if (s >= next_progress) {
        o.on_progress(SearchProgress{stats.iterations, bound, shared.nodes.load(std::memory_order_relaxed), s});
        next_progress = s + 1;
      }
    }
    if (!next.finite()) break;  // nothing beyond the bound: no schedule at all
    bound = next;
  }
  // What the threads did, into the lead's statistics; the deepest state any reached.
  if (!found) {
    if (!lead.stopped_by().empty()) stopped_by = lead.stopped_by();
    for (auto& w : workers)
      if (stopped_by.empty() && !w->stopped_by().empty()) stopped_by = w->stopped_by();
    if (stopped_by.empty() && shared.stop.load() && o.interrupt && o.interrupt->load()) stopped_by = "interrupted";
  }
  for (auto& w : workers) {
    const SearchStats& ws = w->stats();
    stats.expanded += ws.expanded;
    stats.generated += ws.generated;
    stats.tt_hits += ws.tt_hits;
    stats.cycle_prunes += ws.cycle_prunes;
    stats.commute_prunes += ws.commute_prunes;
    stats.hash_collisions += ws.hash_collisions;
    stats.symmetry_prunes += ws.symmetry_prunes;
    if (w->deepest().depth > lead.deepest().depth) lead.deepest() = std::move(w->deepest());
  }
  stats.idle_share = offered > 0 ? std::max(0.0, 1 - busy / offered) : 0;
  return lead.result(std::move(first), found, best_time, best, stopped_by);
}

}  // namespace fas::search

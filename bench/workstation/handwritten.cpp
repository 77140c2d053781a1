// The limit a generic engine is held against: seed 001's workstation (examples/workstation)
// searched by hand-written C++, no rule engine. A state is two hands (the node each holds, or
// none), the buffered parts as a bit set and the next part the feeder presents; the actions
// and their timing are workstation.fas's (acquire, buffer, retrieve, mate; one at a time, one
// time unit each), and the search is fasc's plain IDA* (no Sort, Cycle, Trans or Commute):
// a firing's node at its instant, then the node where its adds arrive, so the trees and node
// counts are fasc's. The estimate is workstation.fas's `heuristic assembly { robots 1 fetch 1
// op_time 1 }` or zero, precomputed for every pair of held nodes. The graph is read from the
// .aog through fasc's front end (a data structure, not the engine).
//
//   fasc_workstation GRAPH.aog PART,PART,... (assembly|zero) SECONDS
//
// Prints one JSON line: makespan, expanded (all iterations, the search stopping at the first
// schedule found), before_last (the iterations before the last), last_full (the last
// iteration searched whole: any child order expands between before_last and before_last +
// last_full nodes), and the node rate over repeated searches for at least SECONDS.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "diag/render.h"
#include "front_end.h"

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct State {
  int hand[2] = {-1, -1};     // node held by manipulators 1 and 2, -1: free
  std::uint64_t buffered = 0;  // parts put down, by node index
  int next = 0;                // the arrival presented now (index into the order)
};

class Workstation {
 public:
  Workstation(const fas::andor::Graph& g, std::vector<int> order, bool assembly)
      : g_(g), order_(std::move(order)), n_(static_cast<int>(g.nodes.size())) {
    for (std::size_t o = 0; o < g.ops.size(); ++o)
      if (g.ops[o].children.size() == 2)
        joins_.push_back({static_cast<int>(g.ops[o].children[0].index()),
                          static_cast<int>(g.ops[o].children[1].index()), static_cast<int>(g.ops[o].parent.index())});
    h_.assign(static_cast<std::size_t>((n_ + 1) * (n_ + 1)), 0.0);
    if (assembly)
      for (int a = -1; a < n_; ++a)
        for (int b = -1; b < n_; ++b) h_[index(a, b)] = estimate(a, b);
  }

  // IDA*: the least makespan, with the node counts.
  struct Result {
    double makespan = kInf;
    long long expanded = 0, before_last = 0, last_full = 0;
  };

  Result solve() {
    Result r;
    State s;
    double bound = h(s);
    for (;;) {
      long long before = expanded_;
      found_ = false;
      double t = dfs(s, 0, bound, true);
      if (found_) {
        r.makespan = best_;
        r.before_last = before;
        r.expanded = expanded_;
        break;
      }
      if (!std::isfinite(t)) break;
      bound = t;
    }
    if (std::isfinite(r.makespan)) {
      found_ = false;
      long long before = expanded_;
      dfs(s, 0, r.makespan, false);
      r.last_full = expanded_ - before;
    }
    expanded_ = 0;
    return r;
  }

 private:
  std::size_t index(int a, int b) const { return static_cast<std::size_t>((a + 1) * (n_ + 1) + (b + 1)); }
  double h(const State& s) const { return h_[index(s.hand[0], s.hand[1])]; }
  bool goal(const State& s) const {
    int root = static_cast<int>(g_.root.index());
    return s.hand[0] == root || s.hand[1] == root;
  }

  // The assembly estimate with held nodes a and b (fasc's Estimator::combine, robots 1,
  // fetch 1, op_time 1): max(critical path, work) over the cheapest trees left.
  double estimate(int a, int b) const {
    std::vector<std::size_t> order(g_.nodes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return g_.nodes[x].parts.count() < g_.nodes[y].parts.count();
    });
    std::vector<double> w(order.size(), 0), p(order.size(), 0);
    for (std::size_t i : order) {
      if (static_cast<int>(i) == a || static_cast<int>(i) == b) continue;
      if (g_.nodes[i].is_part) {
        w[i] = p[i] = 1;
        continue;
      }
      double bw = kInf, bp = kInf;
      for (fas::andor::OpId o : g_.nodes[i].made_by) {
        double sw = 1, sp = 0;
        for (fas::andor::NodeId c : g_.op(o).children) {
          sw += w[c.index()];
          sp = std::max(sp, p[c.index()]);
        }
        bw = std::min(bw, sw);
        bp = std::min(bp, 1 + sp);
      }
      w[i] = bw;
      p[i] = bp;
    }
    std::size_t root = g_.root.index();
    double work = std::isfinite(w[root]) ? w[root] : 0, path = std::isfinite(p[root]) ? p[root] : 0;
    return std::max(path, work);
  }

  // A decision node at time t (the controller free); `stop` ends the search at a goal.
  double dfs(const State& s, int t, double bound, bool stop) {
    ++expanded_;
    double f = t + h(s);
    if (f > bound) return f;
    if (goal(s)) {
      if (stop) {
        found_ = true;
        best_ = t;
      }
      return f;
    }
    double least = kInf;
    auto child = [&](const State& c) {
      // The firing's node at t (its adds on their way: nothing enabled), then time moves on.
      ++expanded_;
      double fc = t + h(c);
      double r = fc > bound ? fc : dfs(c, t + 1, bound, stop);
      least = std::min(least, r);
      return found_;
    };
    for (int m = 0; m < 2; ++m)  // acquire
      if (s.hand[m] < 0 && s.next < static_cast<int>(order_.size())) {
        State c = s;
        c.hand[m] = order_[static_cast<std::size_t>(s.next)];
        ++c.next;
        if (child(c)) return least;
      }
    for (int m = 0; m < 2; ++m)  // buffer a part
      if (s.hand[m] >= 0 && g_.nodes[static_cast<std::size_t>(s.hand[m])].is_part) {
        State c = s;
        c.buffered |= std::uint64_t{1} << s.hand[m];
        c.hand[m] = -1;
        if (child(c)) return least;
      }
    for (std::uint64_t rest = s.buffered; rest; rest &= rest - 1) {  // retrieve
      int part = __builtin_ctzll(rest);
      for (int m = 0; m < 2; ++m)
        if (s.hand[m] < 0) {
          State c = s;
          c.buffered &= ~(std::uint64_t{1} << part);
          c.hand[m] = part;
          if (child(c)) return least;
        }
    }
    if (s.hand[0] >= 0 && s.hand[1] >= 0)  // mate: hand 1 keeps the assembly
      for (const Join& j : joins_)
        if ((j.a == s.hand[0] && j.b == s.hand[1]) || (j.a == s.hand[1] && j.b == s.hand[0])) {
          State c = s;
          c.hand[0] = j.made;
          c.hand[1] = -1;
          if (child(c)) return least;
        }
    return least;  // nothing enabled and nothing on its way: a dead end
  }

  struct Join {
    int a, b, made;
  };
  const fas::andor::Graph& g_;
  std::vector<int> order_;
  int n_;
  std::vector<Join> joins_;
  std::vector<double> h_;
  long long expanded_ = 0;
  bool found_ = false;
  double best_ = kInf;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 || (std::string(argv[3]) != "assembly" && std::string(argv[3]) != "zero")) {
    std::fprintf(stderr, "usage: fasc_workstation GRAPH.aog PART,PART,... (assembly|zero) SECONDS\n");
    return 2;
  }
  fas::SourceManager sources;
  fas::Diagnostics diags;
  std::vector<std::string> files = {argv[1]};
  fas::FrontEnd fe = fas::run_front_end(files, fas::LoadOptions{}, sources, diags);
  if (diags.has_errors() || !fe.checked || fe.checked->graphs.size() != 1) {
    std::fputs(fas::render_all(diags, sources).c_str(), stderr);
    std::fprintf(stderr, "%s: error: want one AND/OR graph\n", argv[1]);
    return 1;
  }
  const fas::andor::Graph& g = fe.checked->graphs[0];
  std::vector<int> order;
  std::string list = argv[2];
  for (std::size_t start = 0; start <= list.size();) {
    std::size_t end = std::min(list.find(',', start), list.size());
    std::string name = list.substr(start, end - start);
    auto it = std::find_if(g.nodes.begin(), g.nodes.end(), [&](const auto& n) { return n.is_part && n.name == name; });
    if (it == g.nodes.end()) {
      std::fprintf(stderr, "fasc_workstation: error: graph %s has no part %s\n", g.name.c_str(), name.c_str());
      return 1;
    }
    order.push_back(static_cast<int>(it - g.nodes.begin()));
    start = end + 1;
  }
  Workstation w(g, order, std::string(argv[3]) == "assembly");
  Workstation::Result r = w.solve();
  double min_seconds = std::atof(argv[4]);
  long long searches = 0, nodes = 0;
  auto t0 = std::chrono::steady_clock::now();
  double seconds = 0;
  do {
    nodes += w.solve().expanded;
    ++searches;
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } while (seconds < min_seconds);
  std::printf("{\"makespan\": %g, \"expanded\": %lld, \"before_last\": %lld, \"last_full\": %lld, "
              "\"searches\": %lld, \"seconds\": %.6f, \"nodes_per_second\": %.0f}\n",
              r.makespan, r.expanded, r.before_last, r.last_full, searches, seconds, nodes / seconds);
  return 0;
}

#include "match/rete_matcher.h"

#include <algorithm>
#include <bit>

#include "detail/hash.h"
#include "match/eval.h"

namespace fas {

namespace {

// A join key's step for one field (match/join_index.h).
std::uint64_t key_step(std::uint64_t h, const Value& v) { return join_key(h, value_bits(v), static_cast<std::uint64_t>(v.kind())); }

// A group is split when it has at least this many alphas, on a field at least half test.
constexpr std::size_t kSplitAt = 8;

const Value* const_at(const AlphaNode& a, std::uint16_t field) {
  for (const ConstTest& t : a.consts)
    if (t.field == field) return &t.value;
  return nullptr;
}

// The candidates of a join or `not` node for one key, read in place: every item of `all` when
// the node has no equality test, else the items under the key in `index`.
template <class Items, class F>
void for_each_candidate(const BetaNode& n, const Items& all, const JoinIndex& index, std::uint64_t key, F&& f) {
  using Item = typename Items::value_type;
  if (n.tests.empty()) {
    for (std::size_t i = 0; i < all.size(); ++i) f(all[i]);
  } else if (const JoinIndex::Bucket* b = index.find(key)) {
    for (std::size_t i = 0; i < b->size(); ++i) f(Item((*b)[i]));
  }
}

}  // namespace

ReteMatcher::ReteMatcher(const CompiledRules& rs, const WorkingMemory& wm, Agenda& agenda)
    : rs_(rs), wm_(wm), agenda_(agenda), nodes_(rs.nodes.size()), alphas_(rs.alphas.size()) {
  for (std::size_t i = 0; i < rs.alphas.size(); ++i) {
    const AlphaNode& a = rs.alphas[i];
    auto head = std::find_if(a.consts.begin(), a.consts.end(), [](const ConstTest& t) { return t.field == 0; });
    if (head != a.consts.end()) {
      alpha_by_head_[Head{a.arity, head->value}].rest.push_back(AlphaId::from_index(i));
    } else {
      if (a.arity >= alpha_by_arity_.size()) alpha_by_arity_.resize(a.arity + 1);
      alpha_by_arity_[a.arity].rest.push_back(AlphaId::from_index(i));
    }
  }
  for (auto& [key, g] : alpha_by_head_) split(g, rs);
  for (AlphaGroup& g : alpha_by_arity_) split(g, rs);
  // The root's one empty match starts every chain.
  root_token_ = make_token(NodeId(0), kNone, FactId());
  emit(NodeId(0), root_token_);
}

bool ReteMatcher::alpha_accepts(const AlphaNode& a, std::span<const Value> f) const {
  if (f.size() != a.arity) return false;
  for (const ConstTest& t : a.consts)
    if (!(f[t.field] == t.value)) return false;
  for (const SameTest& t : a.sames)
    if (!(f[t.a] == f[t.b])) return false;
  return true;
}

void ReteMatcher::split(AlphaGroup& g, const CompiledRules& rs) {
  if (g.rest.size() < kSplitAt) return;
  std::uint16_t arity = rs.alpha(g.rest[0]).arity;
  std::uint16_t best = 0;
  std::size_t best_count = 0;
  for (std::uint16_t field = 1; field < arity; ++field) {
    std::size_t count = 0;
    for (AlphaId a : g.rest) count += const_at(rs.alpha(a), field) != nullptr;
    if (count > best_count) {
      best = field;
      best_count = count;
    }
  }
  if (2 * best_count < g.rest.size()) return;
  std::vector<AlphaId> rest;
  for (AlphaId a : g.rest) {
    if (const Value* v = const_at(rs.alpha(a), best)) g.by_value[*v].push_back(a);
    else rest.push_back(a);
  }
  g.rest = std::move(rest);
  g.field = best;
}

std::size_t ReteMatcher::split_groups() const {
  std::size_t n = 0;
  for (const auto& [key, g] : alpha_by_head_) n += g.field != 0;
  for (const AlphaGroup& g : alpha_by_arity_) n += g.field != 0;
  return n;
}

void ReteMatcher::for_each_in(const AlphaGroup& g, std::span<const Value> fields, auto&& fn) const {
  if (g.field != 0)
    if (auto it = g.by_value.find(fields[g.field]); it != g.by_value.end())
      for (AlphaId a : it->second)
        if (alpha_accepts(rs_.alpha(a), fields)) fn(a);
  for (AlphaId a : g.rest)
    if (alpha_accepts(rs_.alpha(a), fields)) fn(a);
}

void ReteMatcher::for_each_alpha(FactId f, auto&& fn) const {
  std::span<const Value> fields = wm_.fields(f);
  if (auto it = alpha_by_head_.find(Head{fields.size(), fields[0]}); it != alpha_by_head_.end())
    for_each_in(it->second, fields, fn);
  if (fields.size() < alpha_by_arity_.size()) for_each_in(alpha_by_arity_[fields.size()], fields, fn);
}

std::uint64_t ReteMatcher::left_key(const BetaNode& n, TokenId t) const {
  std::uint64_t h = 0;
  for (const JoinTest& jt : n.tests) h = key_step(h, wm_.fields(fact_at(t, jt.left.level))[jt.left.field]);
  return h;
}

std::uint64_t ReteMatcher::right_key(const BetaNode& n, FactId f) const {
  std::uint64_t h = 0;
  std::span<const Value> fields = wm_.fields(f);
  for (const JoinTest& jt : n.tests) h = key_step(h, fields[jt.right_field]);
  return h;
}

// Whether the fact f joins the match `parent` at node n: the equality tests, then the filters.
bool ReteMatcher::joins(const BetaNode& n, TokenId parent, FactId f) const {
  std::span<const Value> fields = wm_.fields(f);
  for (const JoinTest& jt : n.tests)
    if (!(wm_.fields(fact_at(parent, jt.left.level))[jt.left.field] == fields[jt.right_field])) return false;
  if (n.filters.empty()) return true;
  std::uint16_t last = n.level - 1;
  auto at = [&](std::uint16_t level) { return level == last ? f : fact_at(parent, level); };
  for (ExprId e : n.filters)
    if (!holds(rs_.exprs, wm_, e, at)) return false;
  return true;
}

ReteMatcher::TokenId ReteMatcher::make_token(NodeId node, TokenId parent, FactId fact) {
  TokenId t;
  if (!free_tokens_.empty()) {
    t = free_tokens_.back();
    free_tokens_.pop_back();
  } else {
    t = static_cast<TokenId>(tokens_.size());
    tokens_.emplace_back();
  }
  const BetaNode& n = rs_.node(node);
  std::uint16_t level = n.kind == NodeKind::Terminal ? rs_.node(n.parent).level : n.level;
  std::uint32_t facts = token_facts_.take(level);
  Token& tok = tokens_[t];
  tok = Token{};
  tok.node = node;
  tok.parent = parent;
  tok.fact = fact;
  tok.facts = facts;
  if (parent != kNone) {
    std::uint16_t plevel = static_cast<std::uint16_t>(level - (n.kind == NodeKind::Terminal ? 0 : 1));
    for (std::uint16_t i = 0; i < plevel; ++i) token_facts_[facts + i] = fact_at(parent, i);
    if (n.kind != NodeKind::Terminal) token_facts_[facts + level - 1] = fact;
    Token& p = tokens_[parent];
    tok.next_sibling = p.first_child;
    if (p.first_child != kNone) tokens_[p.first_child].prev_sibling = t;
    p.first_child = t;
  }
  if (fact.valid()) {
    if (fact.index() >= fact_tokens_.size()) fact_tokens_.resize(fact.index() + 1, kNone);
    tok.fact_next = fact_tokens_[fact.index()];
    if (tok.fact_next != kNone) tokens_[tok.fact_next].fact_prev = t;
    fact_tokens_[fact.index()] = t;
  }
  NodeState& ns = nodes_[node.index()];
  tok.pos = static_cast<std::uint32_t>(ns.tokens.size());
  ns.tokens.push_back(t);
  ++live_tokens_;
  return t;
}

// A `not` finds its own matches by key when a blocking fact comes or goes.
void ReteMatcher::index_own(NodeId node, TokenId t, std::uint64_t key, bool add) {
  const BetaNode& n = rs_.node(node);
  if (n.tests.empty()) return;
  if (add) nodes_[node.index()].left.add(key, t);
  else nodes_[node.index()].left.erase(key, t);
}

// Takes t out of its children's parent indexes (a join finds its parent's matches by key when
// a fact comes). A blocked `not` match is no parent of anything, so it is in no child's index.
void ReteMatcher::unindex_for_children(NodeId node, TokenId t) {
  const auto& children = rs_.node(node).children;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const BetaNode& child = rs_.node(children[i]);
    if (child.kind != NodeKind::Join || child.tests.empty()) continue;
    nodes_[children[i].index()].left.erase(i == 0 ? tokens_[t].child_key : left_key(child, t), t);
  }
}

void ReteMatcher::block(TokenId t) {
  remove_children(t);
  unindex_for_children(tokens_[t].node, t);
}

void ReteMatcher::unblock(TokenId t) { emit(tokens_[t].node, t); }

// A new (or unblocked) match goes on: into each child's parent index, and down each child.
// Both use the child's key of t, hashed once (and kept for the first child, for removal).
void ReteMatcher::emit(NodeId node, TokenId t) {
  const auto& children = rs_.node(node).children;
  for (std::size_t i = 0; i < children.size(); ++i) {
    NodeId c = children[i];
    const BetaNode& child = rs_.node(c);
    std::uint64_t key = child.tests.empty() ? 0 : left_key(child, t);
    if (i == 0) tokens_[t].child_key = key;
    if (child.kind == NodeKind::Join && !child.tests.empty()) nodes_[c.index()].left.add(key, t);
    left_activate(c, t, key);
  }
}

void ReteMatcher::left_activate(NodeId node, TokenId parent, std::uint64_t key) {
  const BetaNode& n = rs_.node(node);
  switch (n.kind) {
    case NodeKind::Join: {
      // Propagation changes no right index (only facts coming and going do).
      for_each_candidate(n, alphas_[n.alpha.index()].items, nodes_[node.index()].right, key, [&](FactId f) {
        if (joins(n, parent, f)) emit(node, make_token(node, parent, f));
      });
      break;
    }
    case NodeKind::Negative: {
      TokenId t = make_token(node, parent, FactId());
      std::uint32_t blockers = 0;
      for_each_candidate(n, alphas_[n.alpha.index()].items, nodes_[node.index()].right, key,
                         [&](FactId f) { blockers += joins(n, parent, f); });
      tokens_[t].blockers = blockers;
      index_own(node, t, key, true);  // its facts are its parent's: the same key
      if (blockers == 0) unblock(t);
      break;
    }
    case NodeKind::Terminal: {
      TokenId t = make_token(node, parent, FactId());
      if (!n.rule.valid()) {
        ++goal_matches_;
        break;
      }
      const Rule& r = rs_.rule(n.rule);
      std::span<const FactId> facts = token_facts_.get(tokens_[t].facts, r.levels);
      tokens_[t].activation = agenda_.add(rs_, n.rule, facts, r.unconditional);
      break;
    }
    case NodeKind::Root: break;
  }
}

void ReteMatcher::right_activate(NodeId node, FactId f, std::uint64_t key) {
  const BetaNode& n = rs_.node(node);
  NodeState& ns = nodes_[node.index()];
  if (n.kind == NodeKind::Join) {
    // The candidates are read in place: what the new matches change is below this node (its
    // children's indexes and tokens), never the parent's tokens or this node's own index.
    for_each_candidate(n, nodes_[n.parent.index()].tokens, ns.left, key, [&](TokenId p) {
      if (tokens_[p].blockers == 0 && joins(n, p, f)) emit(node, make_token(node, p, f));
    });
    return;
  }
  // A `not`: each of its matches that f also matches is blocked once more (blocking removes
  // tokens below this node only, so its own tokens and index stay as they are).
  for_each_candidate(n, ns.tokens, ns.left, key, [&](TokenId t) {
    if (joins(n, tokens_[t].parent, f) && tokens_[t].blockers++ == 0) block(t);
  });
}

void ReteMatcher::remove_children(TokenId t) {
  while (tokens_[t].first_child != kNone) remove_token(tokens_[t].first_child);
}

void ReteMatcher::remove_token(TokenId t) {
  remove_children(t);
  Token& tok = tokens_[t];
  const BetaNode& n = rs_.node(tok.node);
  if (tok.activation != kNoActivation) agenda_.remove(tok.activation);
  if (n.kind == NodeKind::Terminal && !n.rule.valid()) --goal_matches_;
  if (n.kind == NodeKind::Negative) index_own(tok.node, t, left_key(n, t), false);
  if (n.kind != NodeKind::Terminal && tok.blockers == 0) unindex_for_children(tok.node, t);
  if (tok.parent != kNone) {
    if (tok.prev_sibling != kNone) tokens_[tok.prev_sibling].next_sibling = tok.next_sibling;
    else tokens_[tok.parent].first_child = tok.next_sibling;
    if (tok.next_sibling != kNone) tokens_[tok.next_sibling].prev_sibling = tok.prev_sibling;
  }
  if (tok.fact.valid()) {
    if (tok.fact_prev != kNone) tokens_[tok.fact_prev].fact_next = tok.fact_next;
    else fact_tokens_[tok.fact.index()] = tok.fact_next;
    if (tok.fact_next != kNone) tokens_[tok.fact_next].fact_prev = tok.fact_prev;
  }
  NodeState& ns = nodes_[tok.node.index()];
  TokenId moved = ns.tokens.back();
  ns.tokens[tok.pos] = moved;
  tokens_[moved].pos = tok.pos;
  ns.tokens.pop_back();
  std::uint16_t level = n.kind == NodeKind::Terminal ? rs_.node(n.parent).level : n.level;
  token_facts_.free(tok.facts, level);
  tok.activation = kNoActivation;
  free_tokens_.push_back(t);
  --live_tokens_;
}

void ReteMatcher::on_insert(FactId f) {
  if (f.index() >= fact_alphas_.size()) fact_alphas_.resize(f.index() + 1);
  fact_alphas_[f.index()].clear();
  for_each_alpha(f, [&](AlphaId a) {
    auto& items = alphas_[a.index()].items;
    fact_alphas_[f.index()].emplace_back(a, static_cast<std::uint32_t>(items.size()));
    items.push_back(f);
    const auto& successors = rs_.alpha(a).successors;
    // Each successor's key of f, hashed once for its index and its probe.
    boost::container::small_vector<std::uint64_t, 8> keys(successors.size(), 0);
    for (std::size_t i = 0; i < successors.size(); ++i) {
      const BetaNode& n = rs_.node(successors[i]);
      if (n.tests.empty()) continue;
      keys[i] = right_key(n, f);
      nodes_[successors[i].index()].right.add(keys[i], f.value);
    }
    // Deepest successors first, so a match made by a shallower one is not made twice.
    for (std::size_t i = 0; i < successors.size(); ++i) right_activate(successors[i], f, keys[i]);
  });
}

void ReteMatcher::on_erase(FactId f) {
  // The matches that contain f go, with everything built on them.
  if (f.index() < fact_tokens_.size())
    while (fact_tokens_[f.index()] != kNone) remove_token(fact_tokens_[f.index()]);
  // f leaves every alpha memory and index first, so that nothing matched from here on joins it.
  // The `not`s it blocked are listed with their keys of f, to be blocked once less below.
  struct Unblocking {
    NodeId node;
    std::uint64_t key;
  };
  boost::container::small_vector<Unblocking, 8> nots;
  for (auto [a, pos] : fact_alphas_[f.index()]) {
    auto& items = alphas_[a.index()].items;
    FactId moved = items.back();
    items[pos] = moved;
    items.pop_back();
    if (moved != f)
      for (auto& m : fact_alphas_[moved.index()])
        if (m.first == a) m.second = pos;
    for (NodeId s : rs_.alpha(a).successors) {
      const BetaNode& n = rs_.node(s);
      std::uint64_t key = n.tests.empty() ? 0 : right_key(n, f);
      if (!n.tests.empty()) nodes_[s.index()].right.erase(key, f.value);
      if (n.kind == NodeKind::Negative) nots.push_back({s, key});
    }
  }
  fact_alphas_[f.index()].clear();
  // Then each `not` that f blocked is blocked once less; at zero its match goes on. Deepest
  // first: a match that a shallower `not` lets go on makes new matches below it, whose blockers
  // are counted without f (it has left the memories), so a deeper `not` must not count f out of
  // them again. Its own matches that counted f are the ones it had before, done first. (f can be
  // in two alphas that feed one chain: `not (P1 1 ?x)` and `not (P1 ?_ ?o)`.)
  std::stable_sort(nots.begin(), nots.end(),
                   [&](const Unblocking& x, const Unblocking& y) { return rs_.node(x.node).level > rs_.node(y.node).level; });
  for (const auto& [s, key] : nots) {
    const BetaNode& n = rs_.node(s);
    NodeState& ns = nodes_[s.index()];
    for_each_candidate(n, ns.tokens, ns.left, key, [&](TokenId t) {
      if (joins(n, tokens_[t].parent, f) && --tokens_[t].blockers == 0) unblock(t);
    });
  }
}

}  // namespace fas

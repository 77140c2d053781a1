// The incremental matcher: the RETE network's memories for one session. Each fact inserted or
// erased is a delta pushed through the network; the agenda gains and loses exactly the
// activations that delta makes or breaks, and nothing is rematched.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "detail/array_pool.h"
#include "detail/hash.h"
#include "detail/working_memory.h"
#include "match/delta_matcher.h"
#include "match/join_index.h"

namespace fas {

class ReteMatcher final : public DeltaMatcher {
 public:
  ReteMatcher(const CompiledRules& rs, const WorkingMemory& wm, Agenda& agenda);

  // The seam's calls (match/delta_matcher.h).
  void on_insert(FactId f) override;
  void on_erase(FactId f) override;

  [[nodiscard]] std::size_t goal_matches() const override { return goal_matches_; }
  [[nodiscard]] std::size_t token_count() const { return live_tokens_; }
  // Alpha groups split on a second field (tests).
  [[nodiscard]] std::size_t split_groups() const;

 private:
  using TokenId = std::uint32_t;
  static constexpr TokenId kNone = 0xFFFFFFFFu;
  static constexpr Agenda::Handle kNoActivation = 0xFFFFFFFFu;
  using Index = JoinIndex;

  struct Token {
    NodeId node;
    TokenId parent = kNone;
    FactId fact;                       // the fact joined at this token's level (none at a `not`)
    std::uint32_t facts = 0;           // offset of its level-long fact list in token_facts_
    std::uint32_t pos = 0;             // index in its node's token list
    TokenId first_child = kNone, next_sibling = kNone, prev_sibling = kNone;
    TokenId fact_next = kNone, fact_prev = kNone;  // the tokens that joined the same fact
    std::uint32_t blockers = 0;        // `not` tokens: facts matching the negated pattern
    Agenda::Handle activation = kNoActivation;  // a terminal token's, if it has one
    // The join key kept, not rehashed from the facts: this token's key in its node's first
    // child's parent index (and the first child's right-index probe). 56 bytes in all.
    std::uint64_t child_key = 0;
  };

  struct NodeState {
    std::vector<TokenId> tokens;
    Index left;   // Join: the parent's tokens by join key; Negative: its own tokens by key
    Index right;  // Join, Negative: the alpha memory's facts by join key
  };

  struct AlphaState {
    std::vector<FactId> items;
  };

  // alpha
  bool alpha_accepts(const AlphaNode& a, std::span<const Value> f) const;
  void for_each_alpha(FactId f, auto&& fn) const;
  // keys
  std::uint64_t left_key(const BetaNode& n, TokenId t) const;
  std::uint64_t right_key(const BetaNode& n, FactId f) const;
  bool joins(const BetaNode& n, TokenId parent, FactId f) const;
  // tokens
  FactId fact_at(TokenId t, std::uint16_t level) const { return token_facts_[tokens_[t].facts + level]; }
  TokenId make_token(NodeId node, TokenId parent, FactId fact);
  void remove_token(TokenId t);
  void remove_children(TokenId t);
  void index_own(NodeId node, TokenId t, std::uint64_t key, bool add);
  void unindex_for_children(NodeId node, TokenId t);
  void block(TokenId t);
  void unblock(TokenId t);
  // activations
  void left_activate(NodeId node, TokenId parent, std::uint64_t key);
  void right_activate(NodeId node, FactId f, std::uint64_t key);
  void emit(NodeId node, TokenId t);

  const CompiledRules& rs_;
  const WorkingMemory& wm_;
  Agenda& agenda_;
  std::vector<NodeState> nodes_;
  std::vector<AlphaState> alphas_;
  std::vector<boost::container::small_vector<std::pair<AlphaId, std::uint32_t>, 2>> fact_alphas_;
  std::vector<TokenId> fact_tokens_;  // per fact: head of its token list
  std::vector<Token> tokens_;
  std::vector<TokenId> free_tokens_;
  ArrayPool<FactId> token_facts_;  // each token's facts, level-long
  // The alpha network's discrimination: a fact reaches only the alpha memories whose constant
  // tests can hold. Alphas are grouped by (arity, field 0's constant); a large group is split
  // again on the field most of its alphas test with a constant (a rule set of 10,000 rules
  // over one state would else test every fact against 10,000 alphas).
  // The groups are keyed exactly (a key's hash that collided would put a fact of one arity in a
  // group of another, which reads its split field), hashed by join_key.
  struct ValueHash {
    std::size_t operator()(const Value& v) const { return join_key(0, value_bits(v), static_cast<std::uint64_t>(v.kind())); }
  };
  struct Head {
    std::size_t arity;
    Value value;  // of field 0
    friend bool operator==(const Head&, const Head&) = default;
  };
  struct HeadHash {
    std::size_t operator()(const Head& h) const { return join_key(ValueHash{}(h.value), h.arity, 0); }
  };
  struct AlphaGroup {
    std::vector<AlphaId> rest;  // all of the group, or those with no constant at `field`
    std::uint16_t field = 0;    // 0: not split
    std::unordered_map<Value, std::vector<AlphaId>, ValueHash> by_value;  // by the constant at `field`
  };
  static void split(AlphaGroup& g, const CompiledRules& rs);
  void for_each_in(const AlphaGroup& g, std::span<const Value> fields, auto&& fn) const;
  std::unordered_map<Head, AlphaGroup, HeadHash> alpha_by_head_;
  std::vector<AlphaGroup> alpha_by_arity_;  // alphas with no test on field 0
  TokenId root_token_ = kNone;
  std::size_t goal_matches_ = 0;
  std::size_t live_tokens_ = 0;
};

}  // namespace fas

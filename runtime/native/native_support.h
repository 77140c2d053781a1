// The support code of a generated native matcher (compiler/native/emit_native.cpp writes the
// rest): its facts' places, alpha memories, join indexes and activation records. Copied beside the
// generated sources (as fasc_native_support.h, with fasc_join_index.h, fasc_value_ops.h and
// fasc_native_abi.h), so a module compiles with the standard library alone.
//
// The matcher keeps where each fact's fields are in the host's pool (it reads them there, and
// copies none), the facts of each alpha memory, hash indexes on the fields
// each join probes, and the matches that made activations, linked from each of their facts so
// that a fact's going takes its matches with it without a search. Of beta memories it keeps one
// kind (docs/architecture.md, "Two back ends, one seam"): a rule's memo, the matches of its stable
// conditions (those before the run of often-changed ones it ends with), which the changing ones
// join in one probe instead of joining every condition again.
//
// Under a search it also keeps an undo log (keep_log()): every record made and every record gone,
// in order. A record that goes is kept, its activation suspended in the agenda, not removed; so
// undoing a fact's coming or going (rewind() to the log's size before it) kills what it made and
// brings back what it took, and never joins again: backtracking costs what the links cost, not
// what the match cost.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include "fasc_join_index.h"
#include "fasc_native_abi.h"
#include "fasc_value_ops.h"

namespace fasc_native {

// A field, with the interface fas::value_ops reads (the layout of fasc_value).
struct V {
  std::int64_t bits;
  std::uint8_t kind;
  static V integer(std::int64_t i) { return {i, 1}; }
  static V decimal(double d) {
    V v{0, 2};
    std::memcpy(&v.bits, &d, sizeof d);
    return v;
  }
  [[nodiscard]] bool is_int() const { return kind == 1; }
  [[nodiscard]] bool is_number() const { return kind == 1 || kind == 2; }
  [[nodiscard]] std::int64_t as_int() const { return bits; }
  [[nodiscard]] double as_decimal() const {
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  [[nodiscard]] double as_number() const { return kind == 1 ? static_cast<double>(bits) : as_decimal(); }
  friend bool operator==(const V& a, const V& b) { return a.kind == b.kind && a.bits == b.bits; }
};
static_assert(sizeof(V) == sizeof(fasc_value) && alignof(V) == alignof(fasc_value));

namespace ops = fas::value_ops;
using R = ops::Result<V>;
using Op = ops::Op;

// An expression's value as a filter reads it: true when it computes a nonzero integer.
inline bool truth(const R& r) { return r.ok() && r.value.as_int() != 0; }
inline R cmp(Op op, const R& a, const R& b) {
  if (!a.ok()) return a;
  if (!b.ok()) return b;
  ops::Error e = ops::Error::None;
  bool t = ops::compare(op, a.value, b.value, e);
  return {V::integer(t ? 1 : 0), e};
}
// truth(cmp(op, a, b)) for a comparison of two values that are there (slots, constants),
// without the Results: compare() is false where it fails (not two numbers), as truth() is.
inline bool order(Op op, const V& a, const V& b) {
  ops::Error e = ops::Error::None;
  return ops::compare(op, a, b, e);
}
inline R arith(Op op, const R& a, const R& b) {
  if (!a.ok()) return a;
  if (!b.ok()) return b;
  return ops::arith(op, a.value, b.value);
}
inline R function(Op op, const R& a, const R& b) {
  if (!a.ok()) return a;
  if (!b.ok()) return b;
  return ops::function(op, a.value, b.value);
}
inline R negate(const R& a) { return a.ok() ? ops::negate(a.value) : a; }

// A join key (fasc_join_index.h's join_key, the interpreter's too).
inline std::uint64_t key(std::uint64_t h, const V& v) { return fas::join_key(h, static_cast<std::uint64_t>(v.bits), v.kind); }

// The numbers in one field of an alpha memory's facts, ordered (integers and decimals apart, as
// value_ops::compare tells them apart): whether some fact's field compares true against a value
// is then a look at the least or the greatest, where a scan would try every fact. What a `not`
// with one ordering test and no equality asks ("no junction with a greater ?b"). Other values
// (symbols, strings) never compare true by an ordering, and a NaN by none: they are left out.
class Extremes {
 public:
  void add(const V& v) {
    if (v.is_int()) ints_.insert(v.as_int());
    else if (v.is_number() && v.as_decimal() == v.as_decimal()) decimals_.insert(v.as_decimal());
  }
  void remove(const V& v) {  // a value add() took (its fact leaving the memory)
    if (v.is_int()) erase_one(ints_, v.as_int());
    else if (v.is_number() && v.as_decimal() == v.as_decimal()) erase_one(decimals_, v.as_decimal());
  }
  // Some field f with compare(op, f, x) true; op is Lt, Le, Gt or Ge. Each kind's extreme is its
  // best witness (the comparison is monotone in f), tested by compare itself.
  [[nodiscard]] bool any(Op op, const V& x) const {
    bool up = op == Op::Gt || op == Op::Ge;
    auto holds = [&](const V& f) {
      ops::Error e = ops::Error::None;
      return ops::compare(op, f, x, e) && e == ops::Error::None;
    };
    if (!ints_.empty() && holds(V::integer(up ? *ints_.rbegin() : *ints_.begin()))) return true;
    return !decimals_.empty() && holds(V::decimal(up ? *decimals_.rbegin() : *decimals_.begin()));
  }

 private:
  template <class S, class T>
  static void erase_one(S& set, T x) {
    if (auto it = set.find(x); it != set.end()) set.erase(it);
  }
  std::multiset<std::int64_t> ints_;
  std::multiset<double> decimals_;
};

class Matcher {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  // `memo_keys`: the most indexes any memo has.
  Matcher(const fasc_native_host& host, std::uint32_t levels, std::uint32_t alphas, std::uint32_t indexes,
          std::uint32_t extremes, std::uint32_t memos, std::uint32_t memo_keys)
      : host_(host),
        levels_(levels),
        memo_keys_(memo_keys),
        alpha_items_(alphas),
        live_items_(alphas, 0),
        indexes_(indexes),
        extremes_(extremes),
        memo_items_(memos) {}

  // A fact's fields, where the host keeps them (fasc_native_host::fields).
  [[nodiscard]] const V* row(std::uint32_t f) const { return reinterpret_cast<const V*>(*host_.fields) + offsets_[f]; }
  [[nodiscard]] bool present(std::uint32_t f) const { return f < present_.size() && present_[f]; }
  // An alpha memory's live facts (a held fact's dead entry is after them, Matcher::hold).
  [[nodiscard]] std::span<const std::uint32_t> items(std::uint32_t alpha) const { return {alpha_items_[alpha].data(), live_items_[alpha]}; }
  [[nodiscard]] std::uint64_t goal_matches() const { return goal_; }

  // The fact is present, its fields at `offset` in the host's pool until it is erased. (Inline,
  // the room for new ids out of line: a search stores a fact three times a node.)
  const V* store(std::uint32_t f, std::uint32_t offset) {
    if (f >= present_.size()) [[unlikely]]
      room_for(f);
    offsets_[f] = offset;
    present_[f] = 1;
    return row(f);
  }
  void forget(std::uint32_t f) { present_[f] = 0; }

  // Holding (a recomputing matcher, the host holding the fact that goes: erase's `hold`): the
  // fact stays in its indexes, dead, and its alpha memories keep it after their live facts (so
  // a scan of a memory, items(), never meets it, and a probe of an index skips it: live()); when
  // it comes back under its id, its fields where they were (the host holds both), it is live
  // again, moved back among the live, its index entries as they were. A search erases a fact and
  // adds it back again and again (a firing's `delete` then `add` of `(Controller Free)`), and each
  // time it went out of every memory and index and back in. A fact in an alpha memory with
  // extremes is pinned (pin()) and goes out for good instead: the extremes would read its value.
  [[nodiscard]] bool live(std::uint32_t f) const { return present_[f] != 0; }
  void pin(std::uint32_t f) { present_[f] |= kPinned; }
  [[nodiscard]] bool holds(std::uint32_t f) const { return recompute_ && !(present_[f] & kPinned); }
  [[gnu::noinline]] void hold(std::uint32_t f) {
    present_[f] = 0;
    for (std::uint32_t m = member_head_[f]; m != kNone; m = members_[m].next) move_item(f, members_[m], --live_items_[members_[m].alpha]);
  }
  // f is held, dead in its memories (its id out of the state, its entries kept).
  [[nodiscard]] bool dead(std::uint32_t f) const { return f < present_.size() && !present_[f] && member_head_[f] != kNone; }
  // f is dead, its fields at `offset`: what live_again() takes (a dead f with its fields elsewhere is
  // not what the host does; the caller takes it out of its memories and files it anew).
  [[nodiscard]] bool held_at(std::uint32_t f, std::uint32_t offset) const { return dead(f) && offsets_[f] == offset; }
  // A dead f live again.
  [[gnu::noinline]] void live_again(std::uint32_t f) {
    present_[f] = 1;
    for (std::uint32_t m = member_head_[f]; m != kNone; m = members_[m].next) move_item(f, members_[m], live_items_[members_[m].alpha]++);
  }

  [[gnu::noinline]] void alpha_add(std::uint32_t alpha, std::uint32_t f) {
    auto& items = alpha_items_[alpha];
    std::uint32_t m;
    if (free_member_ != kNone) {
      m = free_member_;
      free_member_ = members_[m].next;
    } else {
      m = static_cast<std::uint32_t>(members_.size());
      members_.emplace_back();
    }
    // At the end of the live facts: the first dead one, if any, to the end of all.
    std::uint32_t pos = live_items_[alpha]++;
    if (pos < items.size()) {
      std::uint32_t d = items[pos];
      items.push_back(d);
      set_pos(d, alpha, pos, static_cast<std::uint32_t>(items.size() - 1));
      items[pos] = f;
    } else {
      items.push_back(f);
    }
    members_[m] = Member{alpha, pos, member_head_[f]};
    member_head_[f] = m;
  }
  // The alphas f is in, into out, in the order it joined them; how many.
  std::uint32_t alphas_of(std::uint32_t f, std::uint32_t* out) const {
    std::uint32_t n = 0;
    for (std::uint32_t m = member_head_[f]; m != kNone; m = members_[m].next) out[n++] = members_[m].alpha;
    std::reverse(out, out + n);
    return n;
  }
  // Takes f out of every alpha memory it is in.
  [[gnu::noinline]] void alpha_remove_all(std::uint32_t f) {
    alpha_remove_all(f, [](std::uint32_t) {});
  }
  // The same, calling before(alpha) for each (newest first) before f leaves it: one walk of
  // f's memberships where alphas_of and then alpha_remove_all took two.
  template <class Before>
  void alpha_remove_all(std::uint32_t f, Before&& before) {
    std::uint32_t m = member_head_[f];
    while (m != kNone) {
      before(members_[m].alpha);
      const std::uint32_t alpha = members_[m].alpha, next = members_[m].next;
      // The last item takes f's place; but a live f with dead facts after the live goes first to
      // the end of the live (the last live fact taking its place), so that a dead one takes the
      // place it leaves there.
      auto& items = alpha_items_[alpha];
      std::uint32_t pos = members_[m].pos;
      const auto last = static_cast<std::uint32_t>(items.size() - 1);
      if (pos < live_items_[alpha] && --live_items_[alpha] != last) {
        move_item(f, members_[m], live_items_[alpha]);
        pos = members_[m].pos;
      }
      const std::uint32_t moved = items[last];
      items[pos] = moved;
      items.pop_back();
      if (moved != f) set_pos(moved, alpha, last, pos);
      members_[m].next = free_member_;
      free_member_ = m;
      m = next;
    }
    member_head_[f] = kNone;
  }

  // From now on, every record made and gone is logged, and one that goes is kept for rewind().
  void keep_log() { logging_ = true; }
  [[nodiscard]] std::uint64_t log_mark() const { return log_.size(); }
  // Undoes the changes logged since `mark` (the log's size then), newest first: a record made
  // goes for good, a record gone comes back as it was. The facts of every record coming back are
  // present again under the same ids (the caller undoes the facts' comings and goings in the
  // reverse order), so each is linked and filed again as it was, without a join.
  void rewind(std::uint64_t mark) {
    if (log_.size() > mark) rewind_to(mark);  // (nothing logged, a recomputing matcher's case: no call)
  }
  [[gnu::noinline]] void rewind_to(std::uint64_t mark) {
    while (log_.size() > mark) {
      std::uint32_t e = log_.back();
      log_.pop_back();
      if (e & 1u) revive(e >> 1);
      else drop(e >> 1);
    }
  }

  // Recomputing (FASC_NATIVE_RECOMPUTE): only the memories and indexes are kept; the joins run
  // afresh at each collect(), and found() adds to its buffer instead of making records.
  void recompute() { recompute_ = true; }
  [[nodiscard]] bool recomputes() const { return recompute_; }
  // The buffer emptied (and the goal's count zeroed) for a new round of joins.
  void collect() {
    collected_.clear();
    goal_ = 0;
  }
  [[nodiscard]] const std::vector<std::uint32_t>& collected() const { return collected_; }

  // A new match of `rule` (facts per level).
  [[gnu::noinline]] void found(std::uint32_t rule, const std::uint32_t* facts, std::uint32_t levels) {
    if (recompute_) {
      if (rule == FASC_GOAL_RULE) {
        ++goal_;
        return;
      }
      collected_.push_back(rule);
      collected_.insert(collected_.end(), facts, facts + levels);
      return;
    }
    std::uint32_t a = record(facts, levels);
    Act& act = acts_[a];
    act.rule = rule;
    if (rule == FASC_GOAL_RULE) {
      act.handle = kNone;
      ++goal_;
    } else {
      act.handle = host_.add(host_.ctx, rule, facts);
    }
    act.filed = act.links != 0 && files(rule);
    findable(a, act);
  }

  // A memo's tuples (ids for tuple()), and one's facts per level (FASC_NO_FACT at the levels
  // the memo does not hold). Valid until the next record is made.
  [[nodiscard]] const std::vector<std::uint32_t>& tuples(std::uint32_t memo) const { return memo_items_[memo]; }
  [[nodiscard]] const std::uint32_t* tuple(std::uint32_t t) const { return act_facts_.data() + static_cast<std::size_t>(t) * levels_; }

  // A new tuple of `memo`, filed under each of its indexes (index[i], key[i]): it reports no
  // activation, and goes, like a match, when one of its facts does.
  [[gnu::noinline]] void memo_add(std::uint32_t memo, const std::uint32_t* facts, std::uint32_t levels, const std::uint32_t* index,
                                  const std::uint64_t* key, std::uint32_t keys) {
    std::uint32_t a = record(facts, levels);
    Act& act = acts_[a];
    act.memo = memo;
    act.handle = static_cast<std::uint32_t>(memo_items_[memo].size());
    act.keys = keys;
    memo_items_[memo].push_back(a);
    auto* mine = memo_index_keys_.data() + static_cast<std::size_t>(a) * memo_keys_;
    for (std::uint32_t i = 0; i < keys; ++i) {
      mine[i] = {index[i], key[i]};
      indexes_[index[i]].add(key[i], a);
    }
  }

  // A match of `rule` that a fact coming blocks: its activation goes. Found in the list of the
  // fact of its that is in the fewest records (a match with no facts, all its conditions `not`,
  // among the few such), not in an index of every match: the index's upkeep, at each match
  // made and gone, cost more than these searches (Manners: 746,000 matches, 8,000 lost). A rule
  // whose losses walk long lists (`(phase run) not (item ?_)`: its match's one fact a control
  // fact in every match of the phase, blocked and unblocked again and again) has its matches
  // from then on filed in an index as well, by their facts.
  [[gnu::noinline]] void lose(std::uint32_t rule, const std::uint32_t* facts, std::uint32_t levels) {
    std::uint32_t fewest = kNone, best = FASC_NO_FACT;
    for (std::uint32_t l = 0; l < levels; ++l)
      if (facts[l] != FASC_NO_FACT && links_[facts[l]] < fewest) {
        fewest = links_[facts[l]];
        best = facts[l];
      }
    auto same = [&](std::uint32_t a) {
      const Act& act = acts_[a];
      return act.memo == kNone && act.rule == rule && act.levels == levels &&
             std::memcmp(act_facts_.data() + static_cast<std::size_t>(a) * levels_, facts, levels * sizeof(std::uint32_t)) == 0;
    };
    if (best == FASC_NO_FACT) {
      for (std::uint32_t a : factless_)
        if (same(a)) return kill(a);
      return;
    }
    if (files(rule))
      if (const fas::JoinBucket* b = by_match_.find(match_key(rule, facts, levels)))
        for (std::uint32_t a : *b)
          if (same(a)) return kill(a);
    std::uint32_t walked = 0;
    for (std::uint32_t link = fact_head_[best]; link != kNone; link = next_[link], ++walked)
      if (same(link / levels_)) {
        if (walked >= kLongWalk) file(rule);
        return kill(link / levels_);
      }
  }

  // Every match with the fact f in it goes.
  [[gnu::noinline]] void drop_matches_of(std::uint32_t f) {
    while (fact_head_[f] != kNone) kill(fact_head_[f] / levels_);
  }

  // The join indexes the generated code probes (found inline; kept out of line, where the
  // generated code would otherwise inline the whole index at every call).
  [[nodiscard]] const fas::JoinBucket* find(std::uint32_t index, std::uint64_t k) const { return indexes_[index].find(k); }
  [[gnu::noinline]] void index_add(std::uint32_t index, std::uint64_t k, std::uint32_t f) { indexes_[index].add(k, f); }
  [[gnu::noinline]] void index_erase(std::uint32_t index, std::uint64_t k, std::uint32_t f) { indexes_[index].erase(k, f); }
  [[nodiscard]] const Extremes& extremes(std::uint32_t id) const { return extremes_[id]; }
  [[gnu::noinline]] void extremes_add(std::uint32_t id, const V& v) { extremes_[id].add(v); }
  [[gnu::noinline]] void extremes_remove(std::uint32_t id, const V& v) { extremes_[id].remove(v); }

 private:
  // A match (memo kNone; handle: its activation's) or a memo's tuple (handle: its place in the
  // memo's items; keys: how many indexes it is filed under).
  // links: how many of its levels have a fact (none: a match of `not`s alone, in factless_).
  // filed: a match in by_match_ (its rule files() when it came).
  struct Act {
    std::uint32_t rule = 0, handle = 0, levels = 0, memo = kNone, keys = 0, links = 0;
    bool filed = false;
  };

  // Per fact, the alpha memories it is in: a list of members (its alpha and its position there)
  // in one pool, newest first, so a fact's first membership allocates nothing.
  struct Member {
    std::uint32_t alpha = 0, pos = 0, next = kNone;
  };
  // f's item in its membership `mine` to place `to` of the memory, the item there to f's place.
  void move_item(std::uint32_t f, Member& mine, std::uint32_t to) {
    if (mine.pos == to) return;
    auto& items = alpha_items_[mine.alpha];
    const std::uint32_t other = items[to];
    items[mine.pos] = other;
    set_pos(other, mine.alpha, to, mine.pos);
    items[to] = f;
    mine.pos = to;
  }
  // The membership of f in `alpha`, at place `from`, is at `to` now.
  void set_pos(std::uint32_t f, std::uint32_t alpha, std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = member_head_[f]; k != kNone; k = members_[k].next)
      if (members_[k].alpha == alpha && members_[k].pos == from) {
        members_[k].pos = to;
        return;
      }
  }

  // A loss that walks this far files its rule's matches from then on.
  static constexpr std::uint32_t kLongWalk = 64;
  // present_: 1 present, | kPinned in an alpha memory with extremes, 0 gone or dead.
  static constexpr std::uint8_t kPinned = 2;
  // Whether rule's matches are filed; file() says from now on.
  static std::size_t filing_slot(std::uint32_t rule) { return rule == FASC_GOAL_RULE ? 0 : std::size_t{rule} + 1; }
  [[nodiscard]] bool files(std::uint32_t rule) const {
    std::size_t i = filing_slot(rule);
    return i < filing_.size() && filing_[i];
  }
  void file(std::uint32_t rule) {
    std::size_t i = filing_slot(rule);
    if (i >= filing_.size()) filing_.resize(i + 1, 0);
    filing_[i] = 1;
  }
  // A match's key in by_match_ (equal keys are told apart by their facts in lose()).
  static std::uint64_t match_key(std::uint32_t rule, const std::uint32_t* facts, std::uint32_t levels) {
    std::uint64_t h = rule + 0x9E3779B97F4A7C15ull;
    for (std::uint32_t l = 0; l < levels; ++l) {
      h = (h + facts[l] + 1) * 0x632BE59BD9B4E019ull;
      h ^= h >> 29;
    }
    return fas::avalanche(h);
  }
  [[nodiscard]] std::uint64_t match_key(std::uint32_t a) const {
    return match_key(acts_[a].rule, act_facts_.data() + static_cast<std::size_t>(a) * levels_, acts_[a].levels);
  }

  // A match where lose() looks beside its facts' lists: factless_ (no facts), by_match_ (filed).
  void findable(std::uint32_t a, const Act& act) {
    if (act.links == 0) factless_.push_back(a);
    else if (act.filed) by_match_.add(match_key(a), a);
  }
  void unfindable(std::uint32_t a, const Act& act) {
    if (act.links == 0) {
      auto it = std::find(factless_.begin(), factless_.end(), a);
      *it = factless_.back();
      factless_.pop_back();
    } else if (act.filed) {
      by_match_.erase(match_key(a), a);
    }
  }

  // A free record (a match's or a memo tuple's) with these facts, linked from each of them.
  std::uint32_t record(const std::uint32_t* facts, std::uint32_t levels) {
    std::uint32_t a;
    if (!free_.empty()) {
      a = free_.back();
      free_.pop_back();
    } else {
      a = static_cast<std::uint32_t>(acts_.size());
      acts_.emplace_back();
      act_facts_.resize(act_facts_.size() + levels_);
      next_.resize(next_.size() + levels_, kNone);
      prev_.resize(prev_.size() + levels_, kNone);
      memo_index_keys_.resize(memo_index_keys_.size() + memo_keys_);
    }
    acts_[a] = Act{};
    acts_[a].levels = levels;
    std::uint32_t* mine = act_facts_.data() + static_cast<std::size_t>(a) * levels_;
    std::memcpy(mine, facts, levels * sizeof(std::uint32_t));
    link(a);
    if (logging_) log_.push_back(a << 1);
    return a;
  }

  // The record into the list of each of its facts.
  // (The lists' arrays are uint32_t, as a record's level count and facts are: read once into
  // locals, so that a store to a list does not make the compiler read them again.)
  void link(std::uint32_t a) {
    const std::uint32_t width = levels_, levels = acts_[a].levels, first = a * width;
    const std::uint32_t* facts = act_facts_.data() + first;
    std::uint32_t *next = next_.data(), *prev = prev_.data(), *heads = fact_head_.data(), *counts = links_.data();
    std::uint32_t n = 0;
    for (std::uint32_t l = 0; l < levels; ++l) {
      const std::uint32_t f = facts[l];
      if (f == FASC_NO_FACT) continue;
      const std::uint32_t link = first + l, head = heads[f];
      next[link] = head;
      prev[link] = kNone;
      if (head != kNone) prev[head] = link;
      heads[f] = link;
      ++counts[f];
      ++n;
    }
    acts_[a].links = n;
  }

  // A record goes: out of its facts' lists, its memo or the agenda. Logged, it is kept (its
  // activation suspended) for rewind() to bring back; else it is free.
  [[gnu::noinline]] void kill(std::uint32_t a) {
    unlink(a, logging_);
    if (logging_) log_.push_back(a << 1 | 1u);
    else free_.push_back(a);
  }
  // A record made since the mark goes for good (rewind()).
  void drop(std::uint32_t a) {
    unlink(a, false);
    free_.push_back(a);
  }
  // A record gone since the mark comes back (rewind()), linked and filed as it was.
  void revive(std::uint32_t a) {
    link(a);
    Act& act = acts_[a];
    if (act.memo != kNone) {
      const auto* mine = memo_index_keys_.data() + static_cast<std::size_t>(a) * memo_keys_;
      for (std::uint32_t i = 0; i < act.keys; ++i) indexes_[mine[i].first].add(mine[i].second, a);
      act.handle = static_cast<std::uint32_t>(memo_items_[act.memo].size());
      memo_items_[act.memo].push_back(a);
    } else {
      findable(a, act);
      if (act.rule == FASC_GOAL_RULE) ++goal_;
      else host_.resume(host_.ctx, act.handle);
    }
  }
  // `keep`: the activation is suspended, not removed.
  void unlink(std::uint32_t a, bool keep) {
    Act& act = acts_[a];
    {
      const std::uint32_t width = levels_, levels = act.levels, first = a * width;
      const std::uint32_t* facts = act_facts_.data() + first;
      std::uint32_t *next = next_.data(), *prev = prev_.data(), *heads = fact_head_.data(), *counts = links_.data();
      for (std::uint32_t l = 0; l < levels; ++l) {
        const std::uint32_t f = facts[l];
        if (f == FASC_NO_FACT) continue;
        const std::uint32_t link = first + l, n = next[link], p = prev[link];
        if (p != kNone) next[p] = n;
        else heads[f] = n;
        if (n != kNone) prev[n] = p;
        --counts[f];
      }
    }
    if (act.memo != kNone) {
      const auto* mine = memo_index_keys_.data() + static_cast<std::size_t>(a) * memo_keys_;
      for (std::uint32_t i = 0; i < act.keys; ++i) indexes_[mine[i].first].erase(mine[i].second, a);
      auto& items = memo_items_[act.memo];
      std::uint32_t moved = items.back();
      items[act.handle] = moved;
      acts_[moved].handle = act.handle;
      items.pop_back();
    } else {
      unfindable(a, act);
      if (act.rule == FASC_GOAL_RULE) --goal_;
      else if (keep) host_.suspend(host_.ctx, act.handle);
      else host_.remove(host_.ctx, act.handle);
    }
  }

  // Room in the per-fact tables for id f. Ids come in order as a data file loads: room made by
  // doubling, not one id at a time, and filled a chunk of ids at a time, so that the room not yet
  // used is memory not yet touched (a page's first touch is the kernel zeroing it: 23% of cell.clp
  // 1M's time).
  [[gnu::noinline]] void room_for(std::uint32_t f) {
    constexpr std::size_t kChunk = 1024;
    std::size_t n = std::max<std::size_t>(f + 1, present_.size() + kChunk);
    std::size_t room = n > present_.capacity() ? std::max<std::size_t>(n, present_.capacity() * 2) : 0;
    auto fit = [&](auto& per_fact, auto fill) {
      if (room) per_fact.reserve(room);
      per_fact.resize(n, fill);
    };
    fit(present_, std::uint8_t{0});
    fit(offsets_, std::uint32_t{0});
    fit(member_head_, kNone);
    fit(fact_head_, kNone);
    fit(links_, std::uint32_t{0});
  }

  fasc_native_host host_;
  std::uint32_t levels_, memo_keys_;
  std::vector<std::uint32_t> offsets_;  // per fact: its fields' in the host's pool
  std::vector<std::uint8_t> present_;
  std::vector<std::vector<std::uint32_t>> alpha_items_;
  std::vector<std::uint32_t> live_items_;  // per alpha: its live facts, first in alpha_items_
  std::vector<Member> members_;
  std::vector<std::uint32_t> member_head_;  // per fact
  std::uint32_t free_member_ = kNone;
  std::vector<Act> acts_;
  std::vector<std::uint32_t> act_facts_;  // levels_ per match
  std::vector<std::uint32_t> next_, prev_;  // per (match, level): the links of its fact's list
  std::vector<std::uint32_t> fact_head_;    // per fact: its first link
  std::vector<std::uint32_t> links_;        // per fact: how many links its list has
  std::vector<std::uint32_t> factless_;     // the matches with no fact (rules of `not`s alone)
  std::vector<std::uint32_t> free_;
  std::vector<fas::JoinIndex> indexes_;
  std::vector<Extremes> extremes_;  // per (alpha, field) an ordered `not` reads
  std::vector<std::vector<std::uint32_t>> memo_items_;                  // per memo: its tuples
  fas::JoinIndex by_match_{false};  // the filed matches, by match_key
  std::vector<std::uint8_t> filing_;  // at filing_slot(rule): files() its matches
  std::vector<std::pair<std::uint32_t, std::uint64_t>> memo_index_keys_;  // memo_keys_ per record: (index, key)
  std::uint64_t goal_ = 0;
  bool logging_ = false;
  bool recompute_ = false;
  std::vector<std::uint32_t> collected_;  // recomputing: per match, its rule then its facts
  std::vector<std::uint32_t> log_;  // record << 1, | 1 when it went (kept for rewind())
};

}  // namespace fasc_native

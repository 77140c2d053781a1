// Writing and reading .fasb files (docs/fasb.md).
#include <array>

#include "artifact/bytes.h"
#include "artifact/validate.h"

namespace fas {

namespace {

using artifact::Reader;
using artifact::Writer;

constexpr std::string_view kMagic{"FASB\r\n\x1a\n", 8};
constexpr std::uint16_t kNoUnitField = 0xFFFF;  // the heuristic names no unit

constexpr std::uint32_t tag(const char (&s)[5]) {
  return static_cast<std::uint32_t>(s[0]) | static_cast<std::uint32_t>(s[1]) << 8 |
         static_cast<std::uint32_t>(s[2]) << 16 | static_cast<std::uint32_t>(s[3]) << 24;
}

// The sections, in the order they are written and must be read.
constexpr std::array<std::uint32_t, 10> kSections = {tag("SYMS"), tag("META"), tag("STAT"), tag("EXPR"),
                                                     tag("ALPH"), tag("NODE"), tag("RULE"), tag("INIT"),
                                                     tag("GRPH"), tag("HEUR")};

void value(Writer& w, const Value& v) {
  w.u8(static_cast<std::uint8_t>(v.kind()));
  switch (v.kind()) {
    case ValueKind::Symbol:
    case ValueKind::String: w.u64(v.as_symbol().value); break;
    case ValueKind::Int: w.i64(v.as_int()); break;
    case ValueKind::Decimal: w.f64(v.as_decimal()); break;
  }
}

Value value(Reader& r, std::size_t symbols) {
  std::uint8_t kind = r.u8();
  switch (kind) {
    case 0:
    case 3: {
      std::uint64_t id = r.u64();
      if (id >= symbols) r.fail(fmt::format("symbol #{} does not exist", id));
      SymbolId s(static_cast<std::uint32_t>(id));
      return kind == 0 ? Value::symbol(s) : Value::string(s);
    }
    case 1: return Value::integer(r.i64());
    case 2: return Value::decimal(r.f64());
    default: r.fail(fmt::format("value kind {} does not exist", kind));
  }
}

void dist(Writer& w, const Distribution& d) {
  w.u8(static_cast<std::uint8_t>(d.kind));
  w.f64(d.a);
  w.f64(d.b);
  w.f64(d.c);
}

Distribution dist(Reader& r) {
  Distribution d;
  std::uint8_t k = r.u8();
  if (k > static_cast<std::uint8_t>(DistributionKind::Exponential)) r.fail("a distribution kind does not exist");
  d.kind = static_cast<DistributionKind>(k);
  d.a = r.f64();
  d.b = r.f64();
  d.c = r.f64();
  if (auto why = d.invalid_reason()) r.fail("an invalid duration: " + *why);
  return d;
}

void opt(Writer& w, const std::optional<double>& v) {
  w.u8(v ? 1 : 0);
  w.f64(v.value_or(0));
}

std::optional<double> opt(Reader& r) {
  bool has = r.u8() != 0;
  double v = r.f64();
  return has ? std::optional<double>(v) : std::nullopt;
}

template <class Id>
void id(Writer& w, Id i) { w.u32(i.value); }
template <class Id>
Id id(Reader& r) { return Id(r.u32()); }

// Any sized range: a vector, a span, the initial facts' FactList.
template <class Range, class F>
void list(Writer& w, const Range& v, F&& each) {
  w.u32(static_cast<std::uint32_t>(v.size()));
  for (const auto& x : v) each(x);
}

template <class T, class F>
std::vector<T> list(Reader& r, std::size_t min_size, F&& each) {
  std::uint32_t n = r.count(min_size);
  std::vector<T> v;
  v.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) v.push_back(each());
  return v;
}

void templ(Writer& w, const Template& t) { list(w, t.fields, [&](ExprId e) { id(w, e); }); }
Template templ(Reader& r) { return Template{list<ExprId>(r, 4, [&] { return id<ExprId>(r); })}; }

// An alpha node's tests: its arity, constant tests and same-field tests (the network's alpha
// memories and the heuristic's `held` pattern both are one).
void alpha_tests(Writer& w, const AlphaNode& a) {
  w.u16(a.arity);
  list(w, a.consts, [&](const ConstTest& t) {
    w.u16(t.field);
    value(w, t.value);
  });
  list(w, a.sames, [&](const SameTest& t) {
    w.u16(t.a);
    w.u16(t.b);
  });
}

void alpha_tests(Reader& r, std::size_t symbols, AlphaNode& a) {
  a.arity = r.u16();
  a.consts = list<ConstTest>(r, 11, [&] {
    std::uint16_t field = r.u16();
    return ConstTest{field, value(r, symbols)};
  });
  a.sames = list<SameTest>(r, 4, [&] {
    std::uint16_t x = r.u16();
    return SameTest{x, r.u16()};
  });
}

void write_section(Writer& out, std::uint32_t t, Writer& body) {
  out.u32(t);
  out.u64(body.data().size());
  out.bytes(body.data());
}

}  // namespace

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h) {
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

bool looks_like_fasb(std::string_view bytes) { return bytes.substr(0, kMagic.size()) == kMagic; }

std::string save_rule_set(const CompiledRules& rs, const ArtifactInfo& info) {
  Writer out;
  out.bytes(kMagic);
  out.u32(kFasbVersion);
  out.str(info.compiler_version);
  out.u64(info.source_hash);
  out.u32(static_cast<std::uint32_t>(kSections.size()));

  Writer s;
  s.u32(static_cast<std::uint32_t>(rs.symbols.size()));
  for (std::size_t i = 0; i < rs.symbols.size(); ++i) s.str(rs.symbols.text(SymbolId::from_index(i)));
  write_section(out, tag("SYMS"), s);

  Writer m;
  m.i64(rs.priority_levels);
  m.u32(rs.goal ? rs.goal->value : NodeId::kInvalid);
  write_section(out, tag("META"), m);

  Writer st;
  list(st, rs.states, [&](const State& state) {
    list(st, state.slots, [&](const StateSlot& sl) {
      st.u8(sl.is_const);
      value(st, sl.constant);
      st.u8(static_cast<std::uint8_t>(sl.type));
      st.str(sl.name);
    });
  });
  write_section(out, tag("STAT"), st);

  Writer e;
  list(e, rs.exprs, [&](const Expr& x) {
    e.u8(static_cast<std::uint8_t>(x.op));
    value(e, x.value);
    e.u16(x.slot.level);
    e.u16(x.slot.field);
    id(e, x.lhs);
    id(e, x.rhs);
  });
  write_section(out, tag("EXPR"), e);

  Writer a;
  list(a, rs.alphas, [&](const AlphaNode& x) {
    alpha_tests(a, x);
    list(a, x.successors, [&](NodeId n) { id(a, n); });
  });
  write_section(out, tag("ALPH"), a);

  Writer n;
  list(n, rs.nodes, [&](const BetaNode& x) {
    n.u8(static_cast<std::uint8_t>(x.kind));
    id(n, x.parent);
    id(n, x.alpha);
    n.u16(x.level);
    list(n, x.tests, [&](const JoinTest& t) {
      n.u16(t.left.level);
      n.u16(t.left.field);
      n.u16(t.right_field);
    });
    list(n, x.filters, [&](ExprId f) { id(n, f); });
    list(n, x.children, [&](NodeId c) { id(n, c); });
    id(n, x.rule);
  });
  write_section(out, tag("NODE"), n);

  Writer r;
  list(r, rs.rules, [&](const Rule& x) {
    r.str(x.name);
    r.i64(x.priority);
    id(r, x.terminal);
    r.u16(x.levels);
    list(r, x.deletes, [&](std::uint16_t l) { r.u16(l); });
    list(r, x.adds, [&](const Template& t) { templ(r, t); });
    list(r, x.actions, [&](const Template& t) { templ(r, t); });
    r.u8(static_cast<std::uint8_t>(x.delay.kind));
    dist(r, x.delay.fixed);
    opt(r, x.delay.plan);
    id(r, x.delay.expr);
    r.u8(x.unconditional);
    dist(r, x.period);
    opt(r, x.period_plan);
    list(r, x.vars, [&](const VarInfo& v) {
      r.str(v.name);
      r.u16(v.slot.level);
      r.u16(v.slot.field);
    });
    list(r, x.pattern_level, [&](std::uint16_t l) { r.u16(l); });
    std::vector<std::uint8_t> neg(x.negated_level.begin(), x.negated_level.end());
    list(r, neg, [&](std::uint8_t b) { r.u8(b); });
  });
  write_section(out, tag("RULE"), r);

  Writer in;
  list(in, rs.init, [&](std::span<const Value> f) { list(in, f, [&](const Value& v) { value(in, v); }); });
  write_section(out, tag("INIT"), in);

  Writer g;
  list(g, rs.graphs, [&](const andor::Graph& x) {
    g.str(x.name);
    g.u32(static_cast<std::uint32_t>(x.part_count));
    id(g, x.root);
    list(g, x.nodes, [&](const andor::Node& node) {
      g.str(node.name);
      g.u8(node.is_part);
      std::vector<std::uint32_t> parts;
      node.parts.for_each([&](std::size_t p) { parts.push_back(static_cast<std::uint32_t>(p)); });
      list(g, parts, [&](std::uint32_t p) { g.u32(p); });
      list(g, node.made_by, [&](andor::OpId o) { id(g, o); });
    });
    list(g, x.ops, [&](const andor::Op& op) {
      g.str(op.name);
      g.str(op.kind);
      id(g, op.parent);
      list(g, op.children, [&](andor::NodeId c) { id(g, c); });
      g.i64(op.weight);
      dist(g, op.time);
    });
  });
  write_section(out, tag("GRPH"), g);

  Writer hw;
  hw.u8(static_cast<std::uint8_t>(rs.heuristic.kind));
  alpha_tests(hw, rs.heuristic.held);
  hw.u16(rs.heuristic.field);
  hw.u16(rs.heuristic.unit_field.value_or(kNoUnitField));
  hw.u8(rs.heuristic.units ? 1 : 0);
  if (rs.heuristic.units) {
    alpha_tests(hw, *rs.heuristic.units);
    hw.u16(rs.heuristic.units_unit);
    hw.u16(rs.heuristic.units_graph);
  }
  hw.i64(rs.heuristic.robots);
  hw.f64(rs.heuristic.fetch);
  opt(hw, rs.heuristic.op_time);
  write_section(out, tag("HEUR"), hw);

  std::uint64_t sum = fnv1a(out.data());
  out.u64(sum);
  return std::move(out.data());
}

CompiledRules load_rule_set(std::string_view bytes, ArtifactInfo* info) {
  if (!looks_like_fasb(bytes)) throw ArtifactError("not a compiled rule set (.fasb): it does not start with FASB");
  if (bytes.size() < kMagic.size() + 8) throw ArtifactError("the file is truncated");
  std::string_view body = bytes.substr(0, bytes.size() - 8);
  Reader tail(bytes.substr(bytes.size() - 8), "checksum");
  Reader head(body, "header");
  head.take(kMagic.size());
  ArtifactInfo meta;
  meta.format_version = head.u32();
  if (meta.format_version != kFasbVersion)
    throw ArtifactError(fmt::format("format version {} (this fasc reads version {}): compile the sources again",
                                    meta.format_version, kFasbVersion));
  if (fnv1a(body) != tail.u64()) throw ArtifactError("the file is corrupted or truncated (its checksum does not match)");
  meta.compiler_version = head.str();
  meta.source_hash = head.u64();
  std::uint32_t sections = head.u32();
  if (sections != kSections.size()) head.fail(fmt::format("{} sections, not {}", sections, kSections.size()));

  CompiledRules rs;
  for (std::uint32_t want : kSections) {
    std::uint32_t got = head.u32();
    std::string name(reinterpret_cast<const char*>(&want), 4);
    if (got != want) head.fail("section " + name + " is missing");
    std::uint64_t len = head.u64();
    if (len > body.size()) head.fail("section " + name + " is longer than the file");
    Reader r(head.take(static_cast<std::size_t>(len)), "section " + name);
    std::size_t syms = rs.symbols.size();
    if (want == tag("SYMS")) {
      std::uint32_t n = r.count(4);
      for (std::uint32_t i = 0; i < n; ++i) {
        std::string text = r.str();
        if (rs.symbols.intern(text).value != i) r.fail("a symbol appears twice");
      }
    } else if (want == tag("META")) {
      rs.priority_levels = r.i64();
      NodeId goal = id<NodeId>(r);
      if (goal.valid()) rs.goal = goal;
    } else if (want == tag("STAT")) {
      rs.states = list<State>(r, 4, [&] {
        return State{list<StateSlot>(r, 12, [&] {
          StateSlot sl;
          sl.is_const = r.u8() != 0;
          sl.constant = value(r, syms);
          std::uint8_t type = r.u8();
          if (type > static_cast<std::uint8_t>(SlotType::Str)) r.fail("a slot type does not exist");
          sl.type = static_cast<SlotType>(type);
          sl.name = r.str();
          return sl;
        })};
      });
    } else if (want == tag("EXPR")) {
      rs.exprs = list<Expr>(r, 22, [&] {
        Expr x;
        std::uint8_t op = r.u8();
        if (op > static_cast<std::uint8_t>(ExprOp::Floor)) r.fail("an expression operation does not exist");
        x.op = static_cast<ExprOp>(op);
        x.value = value(r, syms);
        x.slot.level = r.u16();
        x.slot.field = r.u16();
        x.lhs = id<ExprId>(r);
        x.rhs = id<ExprId>(r);
        return x;
      });
    } else if (want == tag("ALPH")) {
      rs.alphas = list<AlphaNode>(r, 14, [&] {
        AlphaNode a;
        alpha_tests(r, syms, a);
        a.successors = list<NodeId>(r, 4, [&] { return id<NodeId>(r); });
        return a;
      });
    } else if (want == tag("NODE")) {
      rs.nodes = list<BetaNode>(r, 23, [&] {
        BetaNode n;
        std::uint8_t kind = r.u8();
        if (kind > static_cast<std::uint8_t>(NodeKind::Terminal)) r.fail("a node kind does not exist");
        n.kind = static_cast<NodeKind>(kind);
        n.parent = id<NodeId>(r);
        n.alpha = id<AlphaId>(r);
        n.level = r.u16();
        n.tests = list<JoinTest>(r, 6, [&] {
          JoinTest t;
          t.left.level = r.u16();
          t.left.field = r.u16();
          t.right_field = r.u16();
          return t;
        });
        n.filters = list<ExprId>(r, 4, [&] { return id<ExprId>(r); });
        n.children = list<NodeId>(r, 4, [&] { return id<NodeId>(r); });
        n.rule = id<RuleId>(r);
        return n;
      });
    } else if (want == tag("RULE")) {
      rs.rules = list<Rule>(r, 40, [&] {
        Rule x;
        x.name = r.str();
        x.priority = r.i64();
        x.terminal = id<NodeId>(r);
        x.levels = r.u16();
        x.deletes = list<std::uint16_t>(r, 2, [&] { return r.u16(); });
        x.adds = list<Template>(r, 4, [&] { return templ(r); });
        x.actions = list<Template>(r, 4, [&] { return templ(r); });
        std::uint8_t dk = r.u8();
        if (dk > 1) r.fail("a delay kind does not exist");
        x.delay.kind = static_cast<Delay::Kind>(dk);
        x.delay.fixed = dist(r);
        x.delay.plan = opt(r);
        x.delay.expr = id<ExprId>(r);
        x.unconditional = r.u8() != 0;
        x.period = dist(r);
        x.period_plan = opt(r);
        x.vars = list<VarInfo>(r, 8, [&] {
          VarInfo v;
          v.name = r.str();
          v.slot.level = r.u16();
          v.slot.field = r.u16();
          return v;
        });
        x.pattern_level = list<std::uint16_t>(r, 2, [&] { return r.u16(); });
        auto neg = list<std::uint8_t>(r, 1, [&] { return r.u8(); });
        x.negated_level.assign(neg.begin(), neg.end());
        return x;
      });
    } else if (want == tag("INIT")) {
      rs.init = FactList();
      std::uint32_t facts = r.count(4);
      std::vector<Value> fields;
      rs.init.reserve(facts, 0);
      for (std::uint32_t i = 0; i < facts; ++i) {
        std::uint32_t n = r.count(9);
        fields.clear();
        for (std::uint32_t k = 0; k < n; ++k) fields.push_back(value(r, syms));
        rs.init.push_back(fields);
      }
    } else if (want == tag("GRPH")) {
      rs.graphs = list<andor::Graph>(r, 12, [&] {
        andor::Graph g;
        g.name = r.str();
        g.part_count = r.bounded(r.u32(), 13);  // each part is a node of 13 bytes at least
        g.root = id<andor::NodeId>(r);
        g.nodes = list<andor::Node>(r, 13, [&] {
          andor::Node node;
          node.name = r.str();
          node.is_part = r.u8() != 0;
          node.parts = andor::PartSet(g.part_count);
          for (std::uint32_t p : list<std::uint32_t>(r, 4, [&] { return r.u32(); })) {
            if (p >= g.part_count) r.fail("a node names a part that does not exist");
            node.parts.insert(p);
          }
          node.made_by = list<andor::OpId>(r, 4, [&] { return id<andor::OpId>(r); });
          return node;
        });
        g.ops = list<andor::Op>(r, 44, [&] {
          andor::Op op;
          op.name = r.str();
          op.kind = r.str();
          op.parent = id<andor::NodeId>(r);
          op.children = list<andor::NodeId>(r, 4, [&] { return id<andor::NodeId>(r); });
          op.weight = r.i64();
          op.time = dist(r);
          return op;
        });
        return g;
      });
    } else if (want == tag("HEUR")) {
      Heuristic& h = rs.heuristic;
      std::uint8_t kind = r.u8();
      if (kind > 1) r.fail("a heuristic kind does not exist");
      h.kind = static_cast<Heuristic::Kind>(kind);
      alpha_tests(r, syms, h.held);
      h.field = r.u16();
      if (std::uint16_t u = r.u16(); u != kNoUnitField) h.unit_field = u;
      if (std::uint8_t has_units = r.u8(); has_units > 1) {
        r.fail("a flag is neither 0 nor 1");
      } else if (has_units) {
        alpha_tests(r, syms, h.units.emplace());
        h.units_unit = r.u16();
        h.units_graph = r.u16();
      }
      h.robots = r.i64();
      h.fetch = r.f64();
      h.op_time = opt(r);
    }
    if (!r.done()) r.fail("it has bytes after its end");
  }
  if (!head.done()) head.fail("there are bytes after the last section");
  artifact::validate(rs);
  if (info) *info = meta;
  return rs;
}

}  // namespace fas

// The scenario file (docs/simulation.md): arrivals one per line, or a random stream.
#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include <fmt/format.h>

#include "detail/simulate.h"
#include "detail/utf8.h"
#include "sim/sample.h"

namespace fas {

namespace {

struct Token {
  std::string text;
  int col = 0;
};

// Words separated by blanks; a call `exponential(3, 4)` is one word however it is spaced.
std::vector<Token> tokens(const std::string& line, int line_no) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
      continue;
    }
    if (line[i] == '#') break;
    Token t;
    t.col = static_cast<int>(i) + 1;
    int depth = 0;
    while (i < line.size() && (depth > 0 || !std::isspace(static_cast<unsigned char>(line[i])))) {
      if (line[i] == '#' && depth == 0) break;
      if (line[i] == '(') ++depth;
      if (line[i] == ')') --depth;
      if (!std::isspace(static_cast<unsigned char>(line[i]))) t.text += line[i];
      ++i;
    }
    if (depth > 0) throw ScenarioError(line_no, t.col, fmt::format("'{}' has no closing parenthesis", t.text));
    out.push_back(std::move(t));
  }
  return out;
}

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Time time_at(const Token& t, int line_no, const char* what) {
  auto v = number(t.text);
  if (!v) throw ScenarioError(line_no, t.col, fmt::format("'{}' is not a number ({} is a time)", t.text, what));
  if (*v < 0) throw ScenarioError(line_no, t.col, fmt::format("{} is negative: {} is a time, from 0", t.text, what));
  auto tm = Time::from_units(*v);
  if (!tm) throw ScenarioError(line_no, t.col, fmt::format("{} is beyond the largest time", t.text));
  return *tm;
}

// `exponential(3)`, `uniform(1, 4)`, or a number.
Distribution distribution(const Token& t, int line_no) {
  if (auto v = number(t.text)) {
    if (*v < 0) throw ScenarioError(line_no, t.col, fmt::format("{} is negative: a time between arrivals", t.text));
    return Distribution::constant(*v);
  }
  std::size_t open = t.text.find('(');
  if (open == std::string::npos || t.text.back() != ')')
    throw ScenarioError(line_no, t.col, fmt::format("'{}' is neither a number nor a distribution such as exponential(3)", t.text));
  auto sig = find_distribution(t.text.substr(0, open));
  if (!sig) throw ScenarioError(line_no, t.col, fmt::format("no distribution is named '{}'", t.text.substr(0, open)));
  std::vector<double> args;
  std::string inner = t.text.substr(open + 1, t.text.size() - open - 2), cur;
  for (char c : inner + ",") {
    if (c != ',') {
      cur += c;
      continue;
    }
    auto v = number(cur);
    if (!v) throw ScenarioError(line_no, t.col, fmt::format("'{}' is not a number, in {}", cur, t.text));
    args.push_back(*v);
    cur.clear();
  }
  if (static_cast<int>(args.size()) != sig->arity)
    throw ScenarioError(line_no, t.col, fmt::format("{} takes {} parameters", t.text.substr(0, open), sig->arity));
  Distribution d{sig->kind, args[0], args.size() > 1 ? args[1] : 0, args.size() > 2 ? args[2] : 0};
  if (auto why = d.invalid_reason()) throw ScenarioError(line_no, t.col, *why);
  return d;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const CompiledRules& rs, std::uint64_t seed) {
  // Every part of every graph, with its graph.
  std::map<std::string, std::vector<std::string>> graphs_of;
  std::map<std::string, const andor::Graph*> graph_named;
  for (const andor::Graph& g : rs.graphs) {
    graph_named[g.name] = &g;
    for (const andor::Node& n : g.nodes)
      if (n.is_part) graphs_of[n.name].push_back(g.name);
  }
  Scenario sc;
  std::map<std::string, std::pair<std::string, int>> unit_product;  // unit: product, line
  std::set<std::pair<std::string, std::string>> seen;              // unit, part
  struct StreamLine {
    int line = 0, col = 0;
    std::size_t units = 0;
    std::vector<std::pair<std::string, double>> mix;
    Distribution every = Distribution::constant(1);
    std::size_t spread = 0;
  };
  std::optional<StreamLine> stream;
  std::optional<std::uint64_t> own_seed;
  int explicit_line = 0;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // Names reach terminals and JSON: the text must be UTF-8 (docs/reliability.md).
    for (std::size_t i = 0, col = 1; i < line.size(); ++col) {
      std::size_t n = utf8_sequence_length(line, i);
      if (n == 0)
        throw ScenarioError(line_no, static_cast<int>(col),
                            fmt::format("byte 0x{:02X} is not UTF-8 (a scenario is UTF-8 text)", static_cast<unsigned char>(line[i])));
      i += n;
    }
    std::vector<Token> t = tokens(line, line_no);
    if (t.empty()) continue;
    const std::string& head = t[0].text;
    if (head == "seed") {
      if (t.size() != 2 || !number(t[1].text) || *number(t[1].text) < 0 || t[1].text.find('.') != std::string::npos)
        throw ScenarioError(line_no, t[0].col, "a seed line is `seed N`, N a whole number");
      own_seed = std::stoull(t[1].text);
    } else if (head == "stream") {
      if (stream) throw ScenarioError(line_no, t[0].col, fmt::format("a second stream (the first is on line {})", stream->line));
      StreamLine s;
      s.line = line_no;
      s.col = t[0].col;
      std::size_t i = 1;
      auto n = i < t.size() ? number(t[i].text) : std::nullopt;
      if (!n || *n < 1 || *n != static_cast<double>(static_cast<std::size_t>(*n)))
        throw ScenarioError(line_no, i < t.size() ? t[i].col : t[0].col, "a stream line is `stream N mix PRODUCT:WEIGHT ... every DIST`, N products");
      s.units = static_cast<std::size_t>(*n);
      ++i;
      while (i < t.size()) {
        const std::string& key = t[i].text;
        if (key == "mix") {
          ++i;
          while (i < t.size() && t[i].text.find(':') != std::string::npos) {
            std::string name = t[i].text.substr(0, t[i].text.find(':'));
            auto w = number(t[i].text.substr(t[i].text.find(':') + 1));
            if (!graph_named.count(name))
              throw ScenarioError(line_no, t[i].col, fmt::format("no imported graph is named '{}'", name));
            if (!w || *w <= 0) throw ScenarioError(line_no, t[i].col, fmt::format("'{}': a weight is a positive number", t[i].text));
            s.mix.emplace_back(name, *w);
            ++i;
          }
        } else if (key == "every" && i + 1 < t.size()) {
          s.every = distribution(t[i + 1], line_no);
          i += 2;
        } else if (key == "spread" && i + 1 < t.size() && number(t[i + 1].text) && *number(t[i + 1].text) >= 0) {
          s.spread = static_cast<std::size_t>(*number(t[i + 1].text));
          i += 2;
        } else {
          throw ScenarioError(line_no, t[i].col, fmt::format("'{}' is not part of a stream line (mix, every, spread)", key));
        }
      }
      if (s.mix.empty()) throw ScenarioError(line_no, t[0].col, "a stream needs a mix: mix Pump:2 Gearbox:1");
      stream = std::move(s);
    } else if (number(head) || head[0] == '-') {
      if (t.size() != 3)
        throw ScenarioError(line_no, t[0].col, "an arrival line is `TIME UNIT PART`, e.g. `4.5 pump1 PumpShaft`");
      Arrival a;
      a.at = time_at(t[0], line_no, "an arrival");
      a.unit = t[1].text;
      a.part = t[2].text;
      auto g = graphs_of.find(a.part);
      if (g == graphs_of.end())
        throw ScenarioError(line_no, t[2].col, fmt::format("no imported graph has a part '{}'", a.part));
      if (g->second.size() > 1)
        throw ScenarioError(line_no, t[2].col, fmt::format("'{}' is a part of {} and {}: which unit is which is ambiguous",
                                                           a.part, g->second[0], g->second[1]));
      a.product = g->second[0];
      auto [it, fresh] = unit_product.emplace(a.unit, std::pair(a.product, line_no));
      if (!fresh && it->second.first != a.product)
        throw ScenarioError(line_no, t[2].col, fmt::format("{} is a {} (line {}); {} is a part of {}", a.unit,
                                                           it->second.first, it->second.second, a.part, a.product));
      if (!seen.emplace(a.unit, a.part).second)
        throw ScenarioError(line_no, t[2].col, fmt::format("{} of {} arrives twice", a.part, a.unit));
      sc.arrivals.push_back(std::move(a));
      if (!explicit_line) explicit_line = line_no;
    } else {
      throw ScenarioError(line_no, t[0].col, fmt::format("'{}' starts no scenario line (an arrival `TIME UNIT PART`, "
                                                         "`stream ...` or `seed N`)", head));
    }
  }
  if (stream && explicit_line)
    throw ScenarioError(explicit_line, 1, fmt::format("arrivals listed and a stream (line {}): a scenario is one or the other", stream->line));
  if (stream) {
    sim::Sampler rng(own_seed.value_or(seed));
    double total = 0;
    for (auto& [name, w] : stream->mix) total += w;
    std::map<std::string, int> count;
    std::vector<Arrival> order;
    for (std::size_t u = 0; u < stream->units; ++u) {
      double x = rng.uniform01() * total;
      std::size_t k = 0;
      while (k + 1 < stream->mix.size() && x >= stream->mix[k].second) x -= stream->mix[k++].second;
      const std::string& product = stream->mix[k].first;
      std::string unit = fmt::format("{}{}", product, ++count[product]);
      std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return std::tolower(c); });
      std::vector<Arrival> parts;
      for (const andor::Node& n : graph_named[product]->nodes)
        if (n.is_part) parts.push_back(Arrival{Time(), unit, n.name, product});
      for (std::size_t i = parts.size(); i > 1; --i) std::swap(parts[i - 1], parts[rng.below(i)]);
      order.insert(order.end(), parts.begin(), parts.end());
    }
    // Products overlap on the conveyor: each part may move up to `spread` places ahead.
    for (std::size_t i = 0; i + 1 < order.size() && stream->spread > 0; ++i)
      std::swap(order[i], order[std::min(order.size() - 1, i + rng.below(stream->spread + 1))]);
    Time at;
    for (Arrival& a : order) {
      a.at = at;
      at += Time::from_units(rng.draw(stream->every)).value_or(Time());
    }
    sc.arrivals = std::move(order);
    sc.random = true;
    sc.mean_interarrival = Time::from_units(stream->every.mean()).value_or(Time());
  }
  std::stable_sort(sc.arrivals.begin(), sc.arrivals.end(), [](const Arrival& a, const Arrival& b) { return a.at < b.at; });
  if (sc.arrivals.empty()) throw ScenarioError(0, 0, "the scenario brings no part");
  return sc;
}

}  // namespace fas

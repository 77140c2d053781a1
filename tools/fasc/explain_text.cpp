#include "explain_text.h"

#include <fmt/format.h>

#include "fact_text.h"
#include "json_shape.h"

namespace fas::cli {

namespace {

std::size_t rule_index(const CompiledRules& rs, const Explanation& e) {
  for (std::size_t i = 0; i < rs.rules.size(); ++i)
    if (rs.rules[i].name == e.name) return i;
  return rs.rules.size();
}

// "enabled", "not enabled", or why matches do not fire.
std::string status_text(const CompiledRules& rs, const Explanation& e, const std::vector<std::size_t>& on_agenda) {
  if (e.is_goal) return e.enabled() ? "met" : "not met";
  std::size_t i = rule_index(rs, e);
  std::size_t queued = i < on_agenda.size() ? on_agenda[i] : 0;
  std::string more = e.cut ? " or more" : "";
  if (e.unconditional)
    return fmt::format("unconditional, fires every {} whatever else holds ({} match{}{})", Time::from_units(rs.rules[i].period_value()).value_or(Time()).text(),
                       e.matches, e.matches == 1 ? "" : "es", more);
  if (!e.enabled()) return "not enabled";
  if (on_agenda.empty())  // a plan's point: no refraction, every match is enabled
    return fmt::format("enabled ({}{} match{})", e.matches, more, e.matches == 1 ? "" : "es");
  if (queued == 0)
    return fmt::format("matched ({}{} match{}), but each has fired already (a match fires once while it holds)", e.matches,
                       more, e.matches == 1 ? "" : "es");
  return fmt::format("enabled ({} match{}{} on the agenda)", queued, queued == 1 ? "" : "es",
                     queued < e.matches ? fmt::format("; {} fired already", e.matches - queued) : "");
}

}  // namespace

std::vector<std::size_t> agenda_counts(const CompiledRules& rs, const Agenda& agenda) {
  std::vector<std::size_t> n(rs.rules.size(), 0);
  agenda.for_each_ordered([&](Agenda::Handle h) { ++n[agenda.get(h).rule.index()]; });
  agenda.for_each_periodic([&](Agenda::Handle h) { ++n[agenda.get(h).rule.index()]; });
  return n;
}

std::string explanation_brief(const CompiledRules& rs, const Explanation& e, const std::string& indent) {
  std::string out;
  std::size_t n = e.conditions.size();
  if (e.held > 0) {
    std::string bound;
    for (const auto& [name, value] : e.bindings)
      bound += fmt::format("{}{} = {}", bound.empty() ? "" : ", ", name, value.to_string(rs.symbols));
    std::string on;
    for (const auto& f : e.partial) on += (on.empty() ? "" : " ") + tuple_text(rs.symbols, f);
    out += fmt::format("{}condition{} 1{} of {} hold{} on {}{}\n", indent, e.held == 1 ? "" : "s",
                       e.held == 1 ? "" : fmt::format("-{}", e.held), n, e.held == 1 ? "s" : "", on.empty() ? "no fact" : on,
                       bound.empty() ? "" : ", with " + bound);
  }
  if (e.held < n) {
    out += fmt::format("{}condition {} fails: {}\n", indent, e.held + 1, e.failing);
    out += fmt::format("{}  {}{}\n", indent, e.why, e.closest.empty() ? "" : ":");
    for (const auto& c : e.closest)
      out += fmt::format("{}    {}{}\n", indent, tuple_text(rs.symbols, c.fact), c.reason.empty() ? "" : ": " + c.reason);
    if (e.closest_total > e.closest.size()) out += fmt::format("{}    and {} more\n", indent, e.closest_total - e.closest.size());
    for (const auto& c : e.coming) out += fmt::format("{}  on its way: {} at {}\n", indent, tuple_text(rs.symbols, c.fact), c.at.text());
  } else if (!e.why.empty()) {
    out += fmt::format("{}{}\n", indent, e.why);
  }
  return out;
}

std::string explanations_text(const CompiledRules& rs, const StateSummary& where, const std::vector<Explanation>& es,
                              const std::vector<std::size_t>& on_agenda) {
  std::string out = fmt::format("at time {}, after {} firing{}: {} fact{}, {} on the delayed list\n", where.time.text(),
                                where.firings, where.firings == 1 ? "" : "s", where.facts, where.facts == 1 ? "" : "s",
                                where.pending);
  for (const Explanation& e : es) {
    out += fmt::format("{}{}: {}\n", e.is_goal ? "" : "rule ", e.name, status_text(rs, e, on_agenda));
    if (e.enabled() || e.unconditional) continue;
    std::string conds;
    for (const std::string& c : e.conditions) conds += (conds.empty() ? "" : " ") + c;
    if (!conds.empty()) out += fmt::format("  conditions: {}\n", conds);
    out += explanation_brief(rs, e, "  ");
    if (e.cut) out += "  (the search of partial matches was cut at its step budget: a longer one may exist)\n";
  }
  return out;
}

nlohmann::json explanations_json(const CompiledRules& rs, const StateSummary& where, const std::vector<Explanation>& es,
                                 const std::vector<std::size_t>& on_agenda) {
  nlohmann::json j;
  j["version"] = kJsonVersion;
  j["time"] = where.time.units();
  j["firings"] = where.firings;
  j["facts"] = where.facts;
  j["pending"] = where.pending;
  nlohmann::json rules = nlohmann::json::array();
  nlohmann::json goal;
  for (const Explanation& e : es) {
    nlohmann::json r;
    r["name"] = e.name;
    r["conditions"] = e.conditions;
    r["matches"] = e.matches;
    r["complete"] = !e.cut;
    if (!e.is_goal) {
      std::size_t i = rule_index(rs, e);
      r["unconditional"] = e.unconditional;
      r["on_agenda"] = on_agenda.empty() ? e.matches : i < on_agenda.size() ? on_agenda[i] : 0;
      r["enabled"] = r["on_agenda"].get<std::size_t>() > 0;
    } else {
      r["met"] = e.enabled();
    }
    if (!e.enabled()) {
      r["held"] = e.held;
      nlohmann::json b = nlohmann::json::object();
      for (const auto& [name, value] : e.bindings) b[name] = value_json(rs.symbols, value);
      r["bindings"] = b;
      r["partial"] = tuples_json(rs.symbols, e.partial);
      if (e.held < e.conditions.size()) {
        r["failing"] = e.failing;
        r["why"] = e.why;
        nlohmann::json c = nlohmann::json::array();
        for (const auto& n : e.closest) c.push_back({{"fact", tuple_json(rs.symbols, n.fact)}, {"reason", n.reason}});
        r["closest"] = c;
        r["closest_total"] = e.closest_total;
        nlohmann::json coming = nlohmann::json::array();
        for (const auto& k : e.coming) coming.push_back({{"fact", tuple_json(rs.symbols, k.fact)}, {"at", k.at.units()}});
        r["coming"] = coming;
      }
    }
    if (e.is_goal) goal = std::move(r);
    else rules.push_back(std::move(r));
  }
  j["rules"] = std::move(rules);
  j["goal"] = std::move(goal);
  return j;
}

namespace {

struct Deepest {
  WorkingMemory wm;
  std::vector<Explanation> closest;  // at the start: the rules nearest to enabled
  std::vector<Explanation> goal;
};

Deepest explain_deepest(const CompiledRules& rs, const DeepestState& d) {
  Deepest out;
  for (const auto& f : d.facts) out.wm.insert(f);
  {
    std::vector<Explanation> rules = explain_rules(rs, out.wm);
    // The nearest first: the most of their conditions held.
    std::stable_sort(rules.begin(), rules.end(), [](const Explanation& a, const Explanation& b) {
      return a.held * std::max<std::size_t>(1, b.conditions.size()) > b.held * std::max<std::size_t>(1, a.conditions.size());
    });
    for (Explanation& e : rules)
      if (!e.enabled() && !e.unconditional && out.closest.size() < 3) out.closest.push_back(std::move(e));
  }
  out.goal = explain_goal(rs, out.wm);
  return out;
}

}  // namespace

std::string no_schedule_text(const CompiledRules& rs, const DeepestState& deepest) {
  Deepest d = explain_deepest(rs, deepest);
  std::string out;
  if (deepest.depth == 0)
    out += "nothing is enabled at the start and nothing is on its way; the rules nearest to enabled:\n";
  else
    out += fmt::format("the deepest state the search reached: {} steps from the start, at time {}, {} facts; "
                       "the rules nearest to enabled there:\n",
                       deepest.depth, deepest.time.text(), deepest.facts.size());
  for (const Explanation& e : d.closest) out += fmt::format("rule {}:\n", e.name) + explanation_brief(rs, e, "  ");
  for (const Explanation& g : d.goal) out += "the goal there:\n" + explanation_brief(rs, g, "  ");
  return out;
}

nlohmann::json no_schedule_json(const CompiledRules& rs, const DeepestState& deepest) {
  Deepest d = explain_deepest(rs, deepest);
  std::vector<Explanation> all = std::move(d.closest);
  for (Explanation& g : d.goal) all.push_back(std::move(g));
  StateSummary where{deepest.time, 0, deepest.facts.size(), 0};
  nlohmann::json j = explanations_json(rs, where, all, {});
  j.erase("version");
  j.erase("firings");
  j.erase("pending");
  j["depth"] = deepest.depth;
  return j;
}

}  // namespace fas::cli

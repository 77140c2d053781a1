#include "schedule_file.h"

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "json_shape.h"
#include "rule_set_input.h"

namespace fas::cli {

namespace {

struct BadSchedule {
  std::string message;
};

std::vector<ParsedStep> parse_steps(const nlohmann::json& doc, const CompiledRules& rs, SymbolTable& symbols) {
  const nlohmann::json* list = &doc;
  if (doc.is_object()) {
    if (!doc.contains("schedule") || !doc["schedule"].is_array())
      throw BadSchedule{"an object holds its steps in \"schedule\" (the JSON of fasc run --json)"};
    list = &doc["schedule"];
  }
  if (!list->is_array()) throw BadSchedule{"a schedule is a list of steps, or the JSON of fasc run --json"};
  std::vector<ParsedStep> out;
  std::size_t k = 0;
  for (const nlohmann::json& s : *list) {
    ++k;
    auto bad = [&](const std::string& why) { return BadSchedule{fmt::format("step {}: {}", k, why)}; };
    nlohmann::json time, rule, actions;
    std::optional<Time> duration;
    if (s.is_object()) {
      time = s.value("time", nlohmann::json());
      rule = s.value("rule", nlohmann::json());
      if (s.contains("actions")) actions = s["actions"];
      if (s.contains("duration")) {
        if (!s["duration"].is_number()) throw bad("\"duration\" is a number of time units");
        duration = Time::from_units(s["duration"].get<double>());
      }
    } else if (s.is_array() && (s.size() == 2 || s.size() == 3)) {
      time = s[0];
      rule = s[1];
      if (s.size() == 3) actions = nlohmann::json::array({s[2]});
    } else {
      throw bad("a step is {\"time\": T, \"rule\": NAME, \"actions\": [[...]]} or [T, NAME, [action...]]");
    }
    if (!time.is_number()) throw bad("its time is a number of time units");
    auto t = Time::from_units(time.get<double>());
    if (!t || time.get<double>() < 0) throw bad(fmt::format("time {} is not a time of at least 0", time.dump()));
    if (!rule.is_string()) throw bad("its rule is a rule's name, a string");
    ParsedStep p;
    p.step.time = *t;
    p.duration = duration;
    for (std::size_t r = 0; r < rs.rules.size() && !p.step.rule.valid(); ++r)
      if (rs.rules[r].name == rule.get<std::string>()) p.step.rule = RuleId::from_index(r);
    if (!p.step.rule.valid()) throw bad(fmt::format("the rule set has no rule '{}'", rule.get<std::string>()));
    if (!actions.is_null()) {
      if (!actions.is_array()) throw bad("\"actions\" is a list of actions, each a list of fields");
      std::vector<std::vector<Value>> as;
      for (const nlohmann::json& a : actions) {
        if (!a.is_array() || a.empty()) throw bad(fmt::format("action {} is not a list of fields, its name first", a.dump()));
        std::vector<Value> vs;
        for (const nlohmann::json& f : a) {
          auto v = json_value(symbols, f);
          if (!v) throw bad(fmt::format("{} is not a field (a symbol, a number or {{\"string\": text}})", f.dump()));
          vs.push_back(*v);
        }
        as.push_back(std::move(vs));
      }
      p.step.actions = std::move(as);
    }
    out.push_back(std::move(p));
  }
  return out;
}

// line:col of byte `at` of `text`.
std::string line_col(const std::string& text, std::size_t at) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return fmt::format("{}:{}", line, col);
}

}  // namespace

std::optional<std::vector<ParsedStep>> read_schedule(const std::string& path, const CompiledRules& rs, SymbolTable& symbols,
                                                     const GlobalOptions& global, int& status) {
  status = kExitInputError;
  std::optional<std::string> text = read_input_file(path, global);
  if (!text) return std::nullopt;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::parse_error& e) {
    std::cerr << fmt::format("{}:{}: error: not JSON: {}\n", path, line_col(*text, e.byte > 0 ? e.byte - 1 : 0), e.what());
    return std::nullopt;
  }
  try {
    auto steps = parse_steps(doc, rs, symbols);
    status = kExitOk;
    return steps;
  } catch (const BadSchedule& e) {
    std::cerr << fmt::format("{}: error: {}\n", path, e.message);
    return std::nullopt;
  }
}

}  // namespace fas::cli

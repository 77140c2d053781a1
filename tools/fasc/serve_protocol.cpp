#include "serve_protocol.h"

#include <algorithm>
#include <cmath>
#include <new>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fas/error.h"
#include "fas/version.h"

namespace fas::cli {

namespace {

using json = nlohmann::ordered_json;

// A request that cannot be done: the reply's "error" and "message".
struct BadRequest {
  std::string kind, message;
};

json time_json(Time t) { return t.finite() ? json(t.units()) : json(); }

json field_json(const Field& f) {
  switch (f.kind()) {
    case Field::Kind::Symbol: return f.text();
    case Field::Kind::String: return json{{"string", f.text()}};
    case Field::Kind::Int: return f.as_int();
    case Field::Kind::Decimal: return f.as_decimal();
  }
  return json();
}

json fact_json(const Fact& fact) {
  json a = json::array();
  for (const Field& f : fact) a.push_back(field_json(f));
  return a;
}

json facts_json(const std::vector<Fact>& facts) {
  json a = json::array();
  for (const Fact& f : facts) a.push_back(fact_json(f));
  return a;
}

json firing_json(const Firing& f) {
  json j{{"rule", f.rule}, {"time", time_json(f.time)}, {"duration", time_json(f.duration)}, {"actions", facts_json(f.actions)}};
  if (f.operation) j["operation"] = f.operation;
  return j;
}

json schedule_json(const Schedule& s) {
  json steps = json::array();
  for (const ScheduleStep& st : s.steps)
    steps.push_back({{"time", time_json(st.time)}, {"rule", st.rule}, {"actions", facts_json(st.actions)},
                     {"duration", time_json(st.duration)}});
  return {{"found", s.found}, {"proof", proof_name(s.proof)}, {"stopped_by", s.stopped_by},
          {"makespan", s.found ? time_json(s.makespan) : json()}, {"lower_bound", time_json(s.lower_bound)},
          {"nodes", s.nodes}, {"steps", std::move(steps)}};
}

const json& member(const json& req, const char* name) {
  auto it = req.find(name);
  if (it == req.end()) throw BadRequest{"malformed", fmt::format("\"{}\" is missing", name)};
  return *it;
}

Field field_of(const json& j, std::size_t i) {
  if (j.is_string()) return Field::symbol(j.get<std::string>());
  if (j.is_number_integer()) {
    if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
      throw BadRequest{"malformed", fmt::format("field {}: {} is past the largest integer", i + 1, j.dump())};
    return Field::integer(j.get<std::int64_t>());
  }
  if (j.is_number_float()) return Field::decimal(j.get<double>());
  if (j.is_object() && j.size() == 1 && j.contains("string") && j["string"].is_string())
    return Field::string(j["string"].get<std::string>());
  throw BadRequest{"malformed", fmt::format("field {}: {} is not a symbol (\"text\"), a number or {{\"string\": \"text\"}}",
                                            i + 1, j.dump())};
}

Fact fact_of(const json& req) {
  const json& f = member(req, "fact");
  if (!f.is_array() || f.empty()) throw BadRequest{"malformed", "\"fact\" is an array of fields, its name first"};
  Fact fact;
  for (std::size_t i = 0; i < f.size(); ++i) fact.push_back(field_of(f[i], i));
  return fact;
}

Time time_of(const json& j, const char* name) {
  if (!j.is_number()) throw BadRequest{"malformed", fmt::format("\"{}\" is a number of time units", name)};
  std::optional<Time> t = Time::from_units(j.get<double>());
  if (!t || *t < Time()) throw BadRequest{"malformed", fmt::format("\"{}\": {} is not a time", name, j.dump())};
  return *t;
}

std::uint64_t count_of(const json& req, const char* name, std::uint64_t fallback) {
  auto it = req.find(name);
  if (it == req.end()) return fallback;
  if (!it->is_number_unsigned()) throw BadRequest{"malformed", fmt::format("\"{}\" is a non-negative integer", name)};
  return it->get<std::uint64_t>();
}

double seconds_of(const json& req, const char* name) {
  auto it = req.find(name);
  if (it == req.end()) return 0;
  if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0)
    throw BadRequest{"malformed", fmt::format("\"{}\" is a non-negative number", name)};
  return it->get<double>();
}

bool flag_of(const json& req, const char* name) {
  auto it = req.find(name);
  if (it == req.end()) return false;
  if (!it->is_boolean()) throw BadRequest{"malformed", fmt::format("\"{}\" is true or false", name)};
  return it->get<bool>();
}

}  // namespace

ServeProtocol::ServeProtocol(RuleSet rules, SessionOptions options, ServeLimits limits)
    : session_(std::move(rules), options), completion_(options.completion), limits_(limits) {
  session_.on_firing([this](const Firing& f) { fired_.push_back(f); });
}

std::string ServeProtocol::hello() const {
  json j{{"hello", "fasc serve"},
         {"protocol", kServeProtocol},
         {"version", kVersion},
         {"compiler", session_.rules().compiler_version()},
         {"rules", session_.rules().rule_names().size()},
         {"goal", session_.rules().has_goal()},
         {"completion", completion_ == Completion::Timed ? "timed" : "reported"},
         {"time", time_json(session_.time())}};
  return j.dump();
}

std::string ServeProtocol::handle(std::string_view line, std::size_t line_no) {
  fired_.clear();
  json reply{{"line", line_no}};
  json id;
  // A refused request: the reply says so, the line and why (and echoes the id when it was read).
  auto fail = [&](const std::string& kind, const std::string& message) {
    reply["ok"] = false;
    if (!id.is_null()) reply["id"] = id;
    reply["error"] = kind;
    reply["message"] = fmt::format("line {}: {}", line_no, message);
  };
  try {
    if (line.size() > kMaxServeLine)
      throw BadRequest{"malformed", fmt::format("the line is longer than {} bytes: a request has at most that", kMaxServeLine)};
    if (line.find_first_not_of(" \t") == std::string_view::npos) throw BadRequest{"malformed", "an empty line"};
    json req = json::parse(line, nullptr, false);
    if (req.is_discarded()) throw BadRequest{"malformed", "not a JSON object"};
    if (!req.is_object()) throw BadRequest{"malformed", "a request is a JSON object with an \"op\""};
    if (auto it = req.find("id"); it != req.end()) id = *it;
    const json& op_j = member(req, "op");
    if (!op_j.is_string()) throw BadRequest{"malformed", "\"op\" is a string"};
    std::string op = op_j.get<std::string>();
    json out = json::object();
    if (op == "assert") {
      Fact fact = fact_of(req);
      if (auto at = req.find("at"); at != req.end() && !at->is_null()) {
        session_.assert_fact_at(fact, time_of(*at, "at"));
      } else {
        out["inserted"] = session_.assert_fact(fact);
      }
    } else if (op == "retract") {
      session_.retract_fact(fact_of(req));
    } else if (op == "advance") {
      session_.advance(time_of(member(req, "to"), "to"));
    } else if (op == "finished") {
      const json& o = member(req, "operation");
      if (!o.is_number_unsigned()) throw BadRequest{"malformed", "\"operation\" is an operation's number"};
      session_.finished(o.get<std::uint64_t>());
    } else if (op == "step") {
      session_.step();
    } else if (op == "decide") {
      Budget b;
      b.nodes = count_of(req, "nodes", b.nodes);
      if (limits_.max_nodes && (b.nodes == 0 || b.nodes > limits_.max_nodes)) b.nodes = limits_.max_nodes;
      b.milliseconds = seconds_of(req, "ms");
      b.tt_mb = std::min<std::uint64_t>(count_of(req, "tt_mb", b.tt_mb), limits_.max_tt_mb);
      Decision d = session_.decide(b);
      out["searched"] = d.searched;
      if (d.searched) {
        out["proven"] = d.schedule.proven();
        out["makespan"] = d.schedule.found ? time_json(d.schedule.makespan) : json();
        out["nodes"] = d.schedule.nodes;
        if (flag_of(req, "schedule")) out["schedule"] = schedule_json(d.schedule);
      }
      out["wait"] = d.searched && !d.fired;  // enabled, and the best schedule starts later
      out["next_event"] = time_json(d.next_event);
    } else if (op == "plan") {
      PlanOptions o;
      o.max_nodes = count_of(req, "max_nodes", 0);
      if (limits_.max_nodes && (o.max_nodes == 0 || o.max_nodes > limits_.max_nodes)) o.max_nodes = limits_.max_nodes;
      o.time_limit = seconds_of(req, "time_limit");
      o.tt_mb = std::min<std::uint64_t>(count_of(req, "tt_mb", o.tt_mb), limits_.max_tt_mb);
      o.wait = flag_of(req, "wait");
      out["schedule"] = schedule_json(session_.plan(o));
    } else if (op == "facts") {
      out["facts"] = facts_json(session_.facts());
    } else if (op == "operations") {
      json ops = json::array();
      for (const Operation& o : session_.operations())
        ops.push_back({{"operation", o.id}, {"rule", o.rule}, {"started", time_json(o.started)},
                       {"planned_end", time_json(o.planned_end)}, {"adds", facts_json(o.adds)}});
      out["operations"] = std::move(ops);
    } else if (op == "stats") {
      SessionStats s = session_.stats();
      out["stats"] = {{"firings", s.firings}, {"decisions", s.decisions}, {"searched", s.searched},
                      {"proven", s.proven}, {"nodes", s.nodes}};
    } else {
      throw BadRequest{"unknown-op", fmt::format("no op \"{}\" (assert, retract, advance, finished, step, decide, plan, "
                                                 "facts, operations, stats)", op)};
    }
    reply["ok"] = true;
    if (!id.is_null()) reply["id"] = id;
    reply["time"] = time_json(session_.time());
    reply["goal"] = session_.goal_holds();
    json fired = json::array();
    for (const Firing& f : fired_) fired.push_back(firing_json(f));
    reply["fired"] = std::move(fired);
    reply.update(out);
  } catch (const BadRequest& e) {
    fail(e.kind, e.message);
  } catch (const Error& e) {
    fail(error_kind_name(e.kind()), e.what());
    if (!e.rule().empty()) reply["rule"] = e.rule();
  } catch (const std::bad_alloc&) {
    fail("memory", "out of memory (a smaller tt_mb, or --max-tt-mb)");
  } catch (const json::exception& e) {
    fail("malformed", e.what());
  }
  return reply.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace fas::cli

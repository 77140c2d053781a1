// A host program with the scheduler inside it (docs/embedding.md): it loads the two-robot cell,
// feeds it a scenario's arrivals as they come, lets the search decide at every moment, and
// prints each action it is given. Operations end at their planned times (a simulated clock);
// a real controller would call Session::finished when its robot reports.
//
//   embed --fasb two_robot_cell.fasb SCENARIO    the rule set from its compiled file
//   embed --embedded SCENARIO                    the rule set compiled into this program
//
// SCENARIO: lines `TIME UNIT PART` (examples/two-robot-cell/scenarios/pump-gearbox.scn).
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fas/fas.h>

#ifdef FAS_EMBED_RULES
#include "two_robot_cell.hpp"  // written by `fasc compile --emit cpp two_robot_cell`
#endif

namespace {

struct Arrival {
  fas::Time at;
  std::string unit, part;
};

std::vector<Arrival> read_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fas::Error(fas::ErrorKind::Input, path + ": cannot read the scenario");
  std::vector<Arrival> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string time;
    Arrival a;
    if (!(words >> time)) continue;
    std::optional<fas::Time> at;
    try {
      at = fas::Time::from_units(std::stod(time));
    } catch (const std::exception&) {
    }
    if (!at || !(words >> a.unit >> a.part))
      throw fas::Error(fas::ErrorKind::Input, path + ":" + std::to_string(n) + ": expected TIME UNIT PART");
    a.at = *at;
    out.push_back(a);
  }
  return out;
}

std::string actions_text(const fas::Firing& f) {
  std::string s;
  for (const fas::Fact& a : f.actions) s += (s.empty() ? "" : " ") + fas::to_string(a);
  return s.empty() ? "-" : s;
}

int run(const fas::RuleSet& rules, const std::vector<Arrival>& arrivals) {
  fas::Session session(rules);
  session.on_firing([](const fas::Firing& f) { std::cout << f.time.text() << " " << f.rule << " " << actions_text(f) << "\n"; });
  // Which product a part belongs to: the graphs' (Part GRAPH NAME) facts.
  std::map<std::string, std::string> product;
  for (const fas::Fact& f : session.facts())
    if (f.size() == 3 && f[0].text() == "Part") product[f[2].text()] = f[1].text();

  std::map<std::string, bool> seen;
  std::size_t next = 0;
  std::int64_t n = 0;
  for (;;) {
    // The conveyor: the parts due by now come in, identified.
    for (; next < arrivals.size() && arrivals[next].at <= session.time(); ++next) {
      const Arrival& a = arrivals[next];
      if (!seen[a.unit]) {
        seen[a.unit] = true;
        session.assert_fact({"Unit", a.unit, product[a.part]});
        session.assert_fact({"Open", a.unit});
      }
      session.assert_fact({"Arrival", ++n, a.unit, a.part});
    }
    if (next == arrivals.size() && session.goal_holds()) {
      std::cout << "done at " << session.time().text() << "\n";
      return 0;
    }
    fas::Decision d = session.decide();  // the search, 1500 nodes
    if (d.fired) continue;
    // Nothing to start now: on to the next arrival or operation end.
    fas::Time t = d.next_event;
    if (next < arrivals.size()) t = std::min(t, arrivals[next].at);
    if (!t.finite()) {
      std::cout << "stuck at " << session.time().text() << "\n";
      return 1;
    }
    session.advance(t);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 3 && args[0] == "--fasb") return run(fas::RuleSet::load_file(args[1]), read_scenario(args[2]));
#ifdef FAS_EMBED_RULES
    if (args.size() == 2 && args[0] == "--embedded") return run(fas_embedded::two_robot_cell(), read_scenario(args[1]));
#endif
  } catch (const fas::Error& e) {
    std::cerr << "embed: " << fas::error_kind_name(e.kind()) << " error: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: embed --fasb FILE.fasb SCENARIO | embed --embedded SCENARIO\n";
  return 2;
}

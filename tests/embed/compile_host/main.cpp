// compile_host FILE...: compiles the sources (the stdlib found where the package installed it),
// plans a whole schedule from the initial state, prints its makespan and proof; a compile error
// prints fas::Error's message and exits 1.
#include <iostream>
#include <string>
#include <vector>

#include <fas/compile.h>
#include <fas/fas.h>

int main(int argc, char** argv) {
  std::vector<std::string> files(argv + 1, argv + argc);
  try {
    fas::CompileOptions options;
    options.import_dirs = {FAS_STDLIB};
    fas::RuleSet rules = fas::compile_files(files, options);
    fas::Session session(rules);
    fas::Schedule s = session.plan();
    std::cout << "makespan " << s.makespan.text() << " " << fas::proof_name(s.proof) << " steps " << s.steps.size() << "\n";
    return 0;
  } catch (const fas::Error& e) {
    std::cerr << fas::error_kind_name(e.kind()) << " error:\n" << e.what();
    return 1;
  }
}

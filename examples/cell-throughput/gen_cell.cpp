// The data of shared/bench/cell.clp's load-cell: ROBOTS robots, each ready with KITS kits of a
// base, a cylinder, a piston and a cap at consecutive sites, parts numbered in order. Writes the
// facts for fasc (.fas init block) or for CLIPS (--clips, as assert commands).
//   gen_cell ROBOTS KITS [--clips]
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: gen_cell ROBOTS KITS [--clips]\n");
    return 2;
  }
  int robots = std::atoi(argv[1]), kits = std::atoi(argv[2]);
  bool clips = argc > 3 && std::strcmp(argv[3], "--clips") == 0;
  if (robots < 1 || kits < 1) {
    std::fprintf(stderr, "gen_cell: ROBOTS and KITS are positive\n");
    return 2;
  }
  static const char* kinds[] = {"base", "cylinder", "piston", "cap"};
  std::printf(clips ? "(deffacts cell\n" : "// gen_cell %d %d\ninit {\n", robots, kits);
  int part = 0;
  for (int r = 1; r <= robots; ++r) {
    std::printf("  (robot %d ready)\n", r);
    for (int k = 1; k <= kits; ++k)
      for (int i = 0; i < 4; ++i) std::printf("  (site %d %d %s %d)\n", r, 4 * k + i, kinds[i], ++part);
  }
  std::printf(clips ? ")\n" : "}\n");
  return 0;
}

// The Waltz data: N copies of the benchmark's drawing (the 18 lines of waltz.clp's `begin`
// rule), side by side, each shifted 100 in x (points are XXYY: x * 100 + y). Writes the facts
// for fasc (.fas init block) or for CLIPS (--clips), so both engines get the same lines.
//   gen_waltz N [--clips]
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  if (argc < 2 || std::atoi(argv[1]) < 1) {
    std::fprintf(stderr, "usage: gen_waltz N [--clips]\n");
    return 2;
  }
  int n = std::atoi(argv[1]);
  bool clips = argc > 2 && std::strcmp(argv[2], "--clips") == 0;
  static const int lines[][2] = {{122, 107},   {107, 2207},  {2207, 3204}, {3204, 6404}, {2216, 2207},
                                 {3213, 3204}, {2216, 3213}, {107, 2601},  {2601, 7401}, {6404, 7401},
                                 {3213, 6413}, {6413, 6404}, {7416, 7401}, {5216, 6413}, {2216, 5216},
                                 {122, 5222},  {5222, 7416}, {5222, 5216}};
  std::printf(clips ? "(deffacts waltz\n  (stage (value duplicate))\n" : "// gen_waltz %d\ninit {\n  (stage duplicate)\n", n);
  for (int copy = 0; copy < n; ++copy)
    for (const auto& l : lines) {
      int a = l[0] + 10000 * copy, b = l[1] + 10000 * copy;
      if (clips) std::printf("  (line (p1 %d) (p2 %d))\n", a, b);
      else std::printf("  (line %d %d)\n", a, b);
    }
  std::printf(clips ? ")\n" : "}\n");
  return 0;
}

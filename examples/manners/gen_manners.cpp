// The Miss Manners data generator (after the OPS5 benchmark's gen.c): GUESTS guests, half of
// each sex in a shuffled order, each with between MIN and MAX distinct hobbies of HOBBIES, and
// the seats to fill. Writes the facts for fasc (.fas init block) or for CLIPS (--clips), so both
// engines get the same data.
//   gen_manners GUESTS [--min 2] [--max 3] [--hobbies 3] [--seed 1] [--clips]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: gen_manners GUESTS [--min N] [--max N] [--hobbies N] [--seed N] [--clips]\n");
    return 2;
  }
  int guests = std::atoi(argv[1]), min = 2, max = 3, hobbies = 3;
  unsigned seed = 1;
  bool clips = false;
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::atoi(argv[++i]) : 0; };
    if (a == "--min") min = next();
    else if (a == "--max") max = next();
    else if (a == "--hobbies") hobbies = next();
    else if (a == "--seed") seed = static_cast<unsigned>(next());
    else if (a == "--clips") clips = true;
    else {
      std::fprintf(stderr, "gen_manners: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (guests < 2 || guests % 2 || min < 1 || max < min || hobbies < max) {
    std::fprintf(stderr, "gen_manners: need an even GUESTS >= 2 and 1 <= MIN <= MAX <= HOBBIES\n");
    return 2;
  }
  std::mt19937 rng(seed);
  std::vector<char> sex(static_cast<std::size_t>(guests));
  for (int g = 0; g < guests; ++g) sex[static_cast<std::size_t>(g)] = g % 2 ? 'f' : 'm';
  std::shuffle(sex.begin(), sex.end(), rng);
  std::printf(clips ? "(deffacts manners\n" : "// gen_manners %d --min %d --max %d --hobbies %d --seed %u\ninit {\n",
              guests, min, max, hobbies, seed);
  for (int g = 0; g < guests; ++g) {
    std::vector<int> pool(static_cast<std::size_t>(hobbies));
    for (int h = 0; h < hobbies; ++h) pool[static_cast<std::size_t>(h)] = h + 1;
    std::shuffle(pool.begin(), pool.end(), rng);
    int n = min + static_cast<int>(rng() % static_cast<unsigned>(max - min + 1));
    for (int k = 0; k < n; ++k) {
      if (clips)
        std::printf("  (guest (name n%d) (sex %c) (hobby h%d))\n", g + 1, sex[static_cast<std::size_t>(g)], pool[static_cast<std::size_t>(k)]);
      else
        std::printf("  (guest n%d %c h%d)\n", g + 1, sex[static_cast<std::size_t>(g)], pool[static_cast<std::size_t>(k)]);
    }
  }
  if (clips)
    std::printf("  (last_seat (seat %d))\n  (count (c 1))\n  (context (state start_up)))\n", guests);
  else
    std::printf("  (last_seat %d)\n  (count 1)\n  (context start_up)\n}\n", guests);
  return 0;
}

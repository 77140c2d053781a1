#include "native/module_file.h"

#include <elf.h>
#include <link.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include <fmt/format.h>

namespace fas {

namespace {

#if defined(__x86_64__)
constexpr int kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr int kMachine = EM_AARCH64;
#elif defined(__i386__)
constexpr int kMachine = EM_386;
#elif defined(__arm__)
constexpr int kMachine = EM_ARM;
#else
constexpr int kMachine = -1;  // not checked
#endif
constexpr unsigned char kClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
constexpr unsigned char kData = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;

// `what` ends with its verb: "program headers end".
std::string cut_short(std::uint64_t end, std::uint64_t size, const char* what) {
  return fmt::format("the file is cut short: its {} at byte {}, and it has {} bytes; build it again (fasc compile --native)", what,
                     end, size);
}

// a + b * c, unless it overflows 64 bits (then past any file's end).
std::uint64_t extent(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t bc, sum;
  if (__builtin_mul_overflow(b, c, &bc) || __builtin_add_overflow(a, bc, &sum)) return UINT64_MAX;
  return sum;
}

}  // namespace

std::optional<std::string> module_file_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return fmt::format("cannot read it: {}", std::strerror(errno));
  const auto size = static_cast<std::uint64_t>(in.tellg());
  ElfW(Ehdr) eh{};
  in.seekg(0);
  const auto ident = static_cast<std::streamsize>(std::min<std::uint64_t>(size, EI_NIDENT));
  if (!in.read(reinterpret_cast<char*>(eh.e_ident), ident)) return fmt::format("cannot read it: {}", std::strerror(errno));
  if (size < SELFMAG || std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) return "it is not a shared library (no ELF header)";
  if (size < sizeof(eh)) return cut_short(sizeof(eh), size, "ELF header ends");
  if (eh.e_ident[EI_CLASS] != kClass || eh.e_ident[EI_DATA] != kData)
    return fmt::format("it is a library for another kind of machine ({}-bit, {}); this one is {}-bit, {}",
                       eh.e_ident[EI_CLASS] == ELFCLASS64 ? 64 : 32, eh.e_ident[EI_DATA] == ELFDATA2MSB ? "big-endian" : "little-endian",
                       sizeof(void*) * 8, kData == ELFDATA2MSB ? "big-endian" : "little-endian");
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(&eh), sizeof(eh))) return fmt::format("cannot read it: {}", std::strerror(errno));
  if (kMachine >= 0 && eh.e_machine != kMachine)
    return fmt::format("it is a library for another processor (ELF machine {}; this one is {}); build it on this machine", eh.e_machine,
                       kMachine);
  if (eh.e_type != ET_DYN) return "it is not a shared library (its ELF type is not a shared object)";
  if (eh.e_phentsize != sizeof(ElfW(Phdr))) return "its ELF program headers are not of this machine's size";
  if (std::uint64_t end = extent(eh.e_phoff, eh.e_phnum, sizeof(ElfW(Phdr))); end > size)
    return cut_short(end, size, "program headers end");
  if (eh.e_shnum > 0)
    if (std::uint64_t end = extent(eh.e_shoff, eh.e_shnum, eh.e_shentsize); end > size) return cut_short(end, size, "section headers end");
  std::vector<ElfW(Phdr)> ph(eh.e_phnum);
  in.seekg(static_cast<std::streamoff>(eh.e_phoff));
  if (!ph.empty() && !in.read(reinterpret_cast<char*>(ph.data()), static_cast<std::streamsize>(ph.size() * sizeof(ElfW(Phdr)))))
    return fmt::format("cannot read it: {}", std::strerror(errno));
  // Every part the loader maps or reads must lie within the file.
  for (const ElfW(Phdr)& p : ph)
    if (p.p_type == PT_LOAD || p.p_type == PT_DYNAMIC || p.p_type == PT_INTERP || p.p_type == PT_NOTE || p.p_type == PT_GNU_EH_FRAME)
      if (std::uint64_t end = extent(p.p_offset, p.p_filesz, 1); end > size) return cut_short(end, size, "segments end");
  return std::nullopt;
}

}  // namespace fas

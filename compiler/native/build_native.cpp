#include "native/build_native.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "detail/artifact.h"
#include "native/module_file.h"

extern char** environ;

namespace fas {

namespace fs = std::filesystem;

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::vector<std::string> split_spaces(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool executable(const fs::path& p) { return ::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p); }

std::string on_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return executable(name) ? name : "";
  std::istringstream dirs(env("PATH"));
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && executable(fs::path(d) / name)) return (fs::path(d) / name).string();
  return "";
}

bool write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  return static_cast<bool>(out.flush());
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs argv with stdout and stderr into `log`; the exit status (-1: it could not start).
int run(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// An exclusive lock on a file of the cache, held while it lives: builds of the same module in
// several processes at once (a test suite's, a build system's) compile it once, the others
// waiting and then finding it built. Where the file system has no locks, nothing is held and
// each compiles (the module is moved into place whole, so either result is whole).
class CacheLock {
 public:
  explicit CacheLock(const fs::path& p) : fd_(::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0) return;
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) break;
  }
  ~CacheLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

 private:
  int fd_;
};

}  // namespace

std::string find_cxx(std::string& error) {
  std::string cxx = env("CXX");
  if (!cxx.empty()) {
    std::string found = on_path(cxx);
    if (found.empty()) error = fmt::format("CXX is '{}', which is not a program on the PATH; set CXX to a C++ compiler, or unset it", cxx);
    return found;
  }
  for (const char* name : {"c++", "g++", "clang++"})
    if (std::string found = on_path(name); !found.empty()) return found;
  error = "no C++ compiler found (looked for $CXX, c++, g++ and clang++ on the PATH); the native back end needs one: "
          "install g++ (on Debian: sudo apt install g++) or set CXX";
  return "";
}

std::string native_cache_dir() {
  if (std::string d = env("FASC_CACHE_DIR"); !d.empty()) return d;
  if (std::string d = env("XDG_CACHE_HOME"); !d.empty()) return (fs::path(d) / "fasc").string();
  if (std::string d = env("HOME"); !d.empty()) return (fs::path(d) / ".cache" / "fasc").string();
  return "";
}

std::vector<std::string> native_compile_command(std::string& error, const std::string& opt) {
  std::string cxx = find_cxx(error);
  if (cxx.empty()) return {};
  std::vector<std::string> command = {cxx, "-std=c++20", opt, "-fPIC", "-shared", "-fvisibility=hidden"};
  for (auto& f : split_spaces(env("FASC_NATIVE_CXXFLAGS"))) command.push_back(f);
  return command;
}

NativeBuild build_native(const NativeSources& sources, const std::string& opt) {
  NativeBuild out;
  std::vector<std::string> command = native_compile_command(out.error, opt);
  if (command.empty()) return out;
  const std::string cxx = command[0];
  const std::vector<std::string> flags(command.begin() + 1, command.end());
  std::uint64_t h = fnv1a(cxx);
  for (const auto& f : flags) h = fnv1a(f, fnv1a(std::string_view("\0", 1), h));  // NUL-separated
  for (const NativeFile& f : sources.files) h = fnv1a(f.text, fnv1a(f.name, h));
  std::error_code ec;
  fs::path cache = native_cache_dir();
  bool caching = !cache.empty() && (fs::create_directories(cache, ec), fs::is_directory(cache, ec));
  if (!caching) cache = fs::temp_directory_path(ec);
  fs::path module = cache / fmt::format("fasc-native-{:016x}.so", h);
  // A cached module is whole unless something outside fasc cut it (builds are moved into place
  // whole): one that is not is built again, not loaded.
  auto whole = [&] { return fs::is_regular_file(module, ec) && !module_file_problem(module.string()); };
  if (caching && whole()) {
    out.module = module.string();
    out.cached = true;
    return out;
  }
  std::optional<CacheLock> lock;
  if (caching) {
    lock.emplace(cache / fmt::format("fasc-native-{:016x}.lock", h));
    if (whole()) {  // built by another process while this one waited
      out.module = module.string();
      out.cached = true;
      return out;
    }
  }
  // A folder of its own for the sources, so builds in parallel never meet; the module is moved
  // into place whole.
  std::string tmpl = (cache / "build-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) {
    out.error = fmt::format("cannot make a build folder in '{}': {}", cache.string(), std::strerror(errno));
    return out;
  }
  fs::path dir = tmpl;
  for (const NativeFile& f : sources.files)
    if (!write(dir / f.name, f.text)) {
      out.error = fmt::format("cannot write '{}'", (dir / f.name).string());
      fs::remove_all(dir, ec);
      return out;
    }
  std::vector<std::string> argv = {cxx};
  argv.insert(argv.end(), flags.begin(), flags.end());
  argv.push_back("-o");
  argv.push_back((dir / "module.so").string());
  argv.push_back((dir / sources.main).string());
  int rc = run(argv, dir / "log");
  if (rc != 0) {
    std::string log = slurp(dir / "log");
    if (log.size() > 4000) log = log.substr(0, 4000) + "\n[...]";
    out.error = rc < 0 ? fmt::format("cannot run the C++ compiler '{}'", cxx)
                       : fmt::format("the C++ compiler '{}' failed on the generated sources (exit status {}):\n{}", cxx, rc, log);
    fs::remove_all(dir, ec);
    return out;
  }
  fs::rename(dir / "module.so", module, ec);
  if (ec) out.error = fmt::format("cannot move the module to '{}': {}", module.string(), ec.message());
  else out.module = module.string();
  fs::remove_all(dir, ec);
  return out;
}

}  // namespace fas

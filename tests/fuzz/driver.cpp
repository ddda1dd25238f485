// The built-in fuzz driver, linked into each fuzz target when libFuzzer is not used. It
// takes libFuzzer's flags that matter here, so scripts and CTest call both engines alike:
//   fuzz_X [-runs=N] [-seed=S] [-max_len=L] [-timeout=S] [-max_total_time=S]
//          [-artifact_prefix=P] FILE|DIR...
// It replays every input once, then runs N mutants (bit flips, byte and token inserts,
// deletions, duplications, splices of two inputs) drawn from one std::mt19937_64 seeded
// with S: the same flags give the same inputs. The wall clock only stops -max_total_time
// runs and flags inputs slower than -timeout; a crash, an escaped exception or a hang
// writes the input to P{crash,timeout}-RUN and exits non-zero.
#include <signal.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" void __sanitizer_set_death_callback(void (*)()) __attribute__((weak));

namespace {

using Bytes = std::vector<std::uint8_t>;

struct Flags {
  long long runs = -1;  // -1: replay only (libFuzzer's default would fuzz forever)
  std::uint64_t seed = 1;
  std::size_t max_len = 4096;  // libFuzzer's default
  double timeout_s = 1.0;
  double max_total_time_s = 0.0;
  std::string artifact_prefix = "./";
  std::vector<std::string> inputs;
};

// The input being run, for the signal handlers (which may only use async-signal-safe calls).
const std::uint8_t* g_data = nullptr;
std::size_t g_size = 0;
char g_artifact[4096] = {0};

void write_artifact(const char* kind) {
  char path[4200];
  std::snprintf(path, sizeof path, "%s%s", g_artifact, kind);
  const int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  std::size_t done = 0;
  while (done < g_size) {
    const ssize_t n = ::write(fd, g_data + done, g_size - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  const char msg[] = "\nfuzz driver: input written to ";
  (void)!::write(2, msg, sizeof msg - 1);
  (void)!::write(2, path, std::strlen(path));
  (void)!::write(2, "\n", 1);
}

void on_crash(int sig) {
  write_artifact("crash");
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}
void on_death() { write_artifact("crash"); }
void on_alarm(int) {
  write_artifact("timeout");
  const char msg[] = "fuzz driver: an input ran past the -timeout\n";
  (void)!::write(2, msg, sizeof msg - 1);
  ::_exit(70);
}

Flags parse_flags(int argc, char** argv) {
  Flags f;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      const std::size_t n = std::strlen(name);
      return a.compare(0, n, name) == 0 ? a.c_str() + n : nullptr;
    };
    if (const char* v = value("-runs=")) f.runs = std::stoll(v);
    else if (const char* v = value("-seed=")) f.seed = std::stoull(v);
    else if (const char* v = value("-max_len=")) f.max_len = std::stoull(v);
    else if (const char* v = value("-timeout=")) f.timeout_s = std::stod(v);
    else if (const char* v = value("-max_total_time=")) f.max_total_time_s = std::stod(v);
    else if (const char* v = value("-artifact_prefix=")) f.artifact_prefix = v;
    else if (a.rfind("-", 0) == 0) std::fprintf(stderr, "fuzz driver: ignoring flag %s\n", a.c_str());
    else f.inputs.push_back(a);
  }
  return f;
}

Bytes read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Every file named on the command line or directly inside a named directory, sorted.
std::vector<Bytes> load_inputs(const std::vector<std::string>& names) {
  std::vector<std::filesystem::path> files;
  for (const auto& n : names) {
    if (std::filesystem::is_directory(n)) {
      for (const auto& e : std::filesystem::directory_iterator(n))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.emplace_back(n);
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<Bytes> out;
  for (const auto& f : files) out.push_back(read_bytes(f));
  return out;
}

/// Tokens of the formats (YAML, JSON, CSV, CARMEN) and boundary numbers.
const std::vector<std::string> kTokens = {
    "[", "]", "{", "}", ",", ":", "\"", "\n", " ", "-", "#--\n", "&a ", "*a", "<<: *a", "- ", "null", "true",
    "nan", "inf", "-inf", ".inf", "1e39", "-1e39", "1e300", "1e-300", "2147483647", "-2147483649",
    "18446744073709551616", "0", "-1", "0.0", "1e-8", "9007199254740993", "FLASER ", "\\u0000", "\xff\xfe",
};

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  Bytes mutate(const Bytes& base, const std::vector<Bytes>& pool, std::size_t max_len) {
    Bytes b = base;
    const int steps = 1 + static_cast<int>(pick(4));
    for (int s = 0; s < steps; ++s) step(b, pool);
    if (b.size() > max_len) b.resize(max_len);
    return b;
  }
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng_() % n); }

 private:
  void step(Bytes& b, const std::vector<Bytes>& pool) {
    const std::size_t pos = pick(b.size() + 1);
    switch (pick(8)) {
      case 0:  // flip a bit
        if (!b.empty()) b[pick(b.size())] ^= static_cast<std::uint8_t>(1u << pick(8));
        break;
      case 1:  // set a byte
        if (!b.empty()) b[pick(b.size())] = static_cast<std::uint8_t>(pick(256));
        break;
      case 2: {  // insert a token
        const std::string& t = kTokens[pick(kTokens.size())];
        b.insert(b.begin() + static_cast<long>(pos), t.begin(), t.end());
        break;
      }
      case 3: {  // delete a range
        const std::size_t n = std::min(b.size() - std::min(pos, b.size()), 1 + pick(16));
        b.erase(b.begin() + static_cast<long>(pos), b.begin() + static_cast<long>(pos + n));
        break;
      }
      case 4: {  // duplicate a range in place
        if (b.empty()) break;
        const std::size_t from = pick(b.size()), n = std::min(b.size() - from, 1 + pick(64));
        const Bytes chunk(b.begin() + static_cast<long>(from), b.begin() + static_cast<long>(from + n));
        b.insert(b.begin() + static_cast<long>(pos), chunk.begin(), chunk.end());
        break;
      }
      case 5: {  // splice a range of another input
        const Bytes& o = pool[pick(pool.size())];
        if (o.empty()) break;
        const std::size_t from = pick(o.size()), n = std::min(o.size() - from, 1 + pick(256));
        b.insert(b.begin() + static_cast<long>(pos), o.begin() + static_cast<long>(from),
                 o.begin() + static_cast<long>(from + n));
        break;
      }
      case 6: {  // replace a digit run by a boundary number
        std::size_t i = pos;
        while (i < b.size() && !(b[i] >= '0' && b[i] <= '9')) ++i;
        std::size_t j = i;
        while (j < b.size() && ((b[j] >= '0' && b[j] <= '9') || b[j] == '.' || b[j] == 'e')) ++j;
        const std::string& t = kTokens[17 + pick(kTokens.size() - 17)];
        b.erase(b.begin() + static_cast<long>(i), b.begin() + static_cast<long>(j));
        b.insert(b.begin() + static_cast<long>(i), t.begin(), t.end());
        break;
      }
      default: {  // repeat a byte (long lines, deep nesting)
        if (b.empty()) break;
        const std::uint8_t c = b[pick(b.size())];
        b.insert(b.begin() + static_cast<long>(pos), 1 + pick(512), c);
        break;
      }
    }
  }

  std::mt19937_64 rng_;
};

}  // namespace

int main(int argc, char** argv) {
  const Flags flags = parse_flags(argc, argv);
  std::snprintf(g_artifact, sizeof g_artifact, "%s", flags.artifact_prefix.c_str());
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, on_crash);
  ::signal(SIGALRM, on_alarm);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(on_death);
  std::set_terminate([] {
    write_artifact("crash");
    std::string what = "unknown";
    try {
      if (auto e = std::current_exception()) std::rethrow_exception(e);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    std::fprintf(stderr, "fuzz driver: an exception other than InputError escaped the parser: %s\n", what.c_str());
    std::abort();
  });

  std::vector<Bytes> pool = load_inputs(flags.inputs);
  const std::size_t replayed = pool.size();
  if (pool.empty()) pool.emplace_back();
  const auto start = std::chrono::steady_clock::now();
  double slowest_s = 0.0;
  const unsigned alarm_s = static_cast<unsigned>(flags.timeout_s) + 1;  // hard stop for a true hang
  auto run = [&](const Bytes& input, const char* what, long long index) {
    g_data = input.data();
    g_size = input.size();
    ::alarm(alarm_s);
    const auto t0 = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(input.data(), input.size());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ::alarm(0);
    slowest_s = std::max(slowest_s, s);
    if (s > flags.timeout_s) {
      write_artifact("timeout");
      std::fprintf(stderr, "fuzz driver: %s %lld took %.3f s (over -timeout=%g)\n", what, index, s, flags.timeout_s);
      std::exit(70);
    }
  };
  for (std::size_t i = 0; i < replayed; ++i) run(pool[i], "input", static_cast<long long>(i));

  Mutator mutator(flags.seed);
  long long mutants = 0;
  constexpr std::size_t kPoolCap = 4096;
  for (; flags.runs < 0 ? false : mutants < flags.runs; ++mutants) {
    if (flags.max_total_time_s > 0.0 && (mutants & 255) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > flags.max_total_time_s)
      break;
    Bytes m = mutator.mutate(pool[mutator.pick(pool.size())], pool, flags.max_len);
    run(m, "mutant", mutants);
    if (mutator.pick(64) == 0) {  // keep some mutants as parents: deeper chains of edits
      if (pool.size() < kPoolCap) pool.push_back(std::move(m));
      else pool[mutator.pick(pool.size())] = std::move(m);
    }
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("#DONE replayed %zu inputs, ran %lld mutants (seed %llu) in %.1f s: %.0f exec/s, slowest %.1f ms, "
              "no crash, no input over %g s\n",
              replayed, mutants, static_cast<unsigned long long>(flags.seed), total_s,
              static_cast<double>(replayed + static_cast<std::size_t>(mutants)) / std::max(total_s, 1e-9),
              slowest_s * 1e3, flags.timeout_s);
  return 0;
}

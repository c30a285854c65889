#include "cube/table_cache.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>

namespace bimanip::cube {
namespace {

constexpr char kMagic[8] = {'B', 'I', 'M', 'A', 'N', 'I', 'P', 'T'};
// Bump whenever a table's definition, order or encoding changes: old files are then rebuilt.
// The version is also in the file name, so builds of different versions sharing a cache
// directory do not overwrite each other's file.
constexpr std::uint32_t kFormatVersion = 2;
// The single-table files (write_words_file) have a version of their own.
constexpr std::uint32_t kWordsFormatVersion = 0x10001;

struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t tables;
  std::uint64_t payload_bytes;
  std::uint64_t checksum;
};

// FNV-1a over 64-bit words (and the tail bytes): cheap, and any flipped bit changes it. Fed in
// pieces, so the file can be read straight into the tables.
class Checksum {
 public:
  void add(const char* data, std::size_t n) {
    for (; n > 0 && pending_ > 0; --n) push(*data++);  // complete a word split between pieces
    for (; n >= 8; n -= 8, data += 8) {
      std::uint64_t w = 0;
      std::memcpy(&w, data, 8);
      word(w);
    }
    for (; n > 0; --n) push(*data++);
  }
  [[nodiscard]] std::uint64_t value() const {
    std::uint64_t h = h_;
    for (std::size_t i = 0; i < pending_; ++i)
      h = (h ^ static_cast<unsigned char>(tail_[i])) * kPrime;
    return h;
  }

 private:
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  void word(std::uint64_t w) {
    h_ = (h_ ^ w) * kPrime;
    h_ ^= h_ >> 29;
  }
  void push(char c) {
    tail_[pending_++] = c;
    if (pending_ < 8) return;
    std::uint64_t w = 0;
    std::memcpy(&w, tail_, 8);
    word(w);
    pending_ = 0;
  }
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
  char tail_[8] = {};
  std::size_t pending_ = 0;
};

std::uint32_t table_count() {
  std::uint32_t n = 0;
  SolverTables t;
  SolverTables::for_each_table(t, [&](std::string_view, auto&) { ++n; });
  return n;
}

// Log lines go to stderr so that a first run's rebuild never mixes into a command's output.
spdlog::logger& log() {
  static const std::shared_ptr<spdlog::logger> logger = [] {
    auto existing = spdlog::get("bimanip.cube");
    return existing ? existing : spdlog::stderr_color_mt("bimanip.cube");
  }();
  return *logger;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Reads the payload straight into the tables (one pass, no second copy of 58 MB), hashing it
// on the way. A record that does not fit is reported as corruption if the checksum of the whole
// payload disagrees, else as a file from another build.
std::optional<SolverTables> read_payload(std::istream& in, const Header& h, std::string* problem) {
  SolverTables t;
  Checksum sum;
  std::uint64_t left = h.payload_bytes;
  auto read = [&](char* to, std::uint64_t n) {
    in.read(to, static_cast<std::streamsize>(n));
    sum.add(to, n);
    left -= n;
    return static_cast<bool>(in);
  };
  bool ok = true;
  SolverTables::for_each_table(t, [&](std::string_view, auto& v) {
    char record[12];
    if (!ok || left < sizeof record || !read(record, sizeof record)) return void(ok = false);
    std::uint64_t count = 0;
    std::uint32_t element = 0;
    std::memcpy(&count, record, 8);
    std::memcpy(&element, record + 8, 4);
    if (element != sizeof(v[0]) || count > left / element) return void(ok = false);
    v.resize(count);
    ok = read(reinterpret_cast<char*>(v.data()), count * element);
  });
  std::vector<char> rest(1 << 16);
  while (left > 0 && in) {
    const std::uint64_t n = std::min<std::uint64_t>(left, rest.size());
    read(rest.data(), n);
    ok = false;
  }
  if (sum.value() != h.checksum) return *problem = "checksum mismatch", std::nullopt;
  if (!ok || !t.consistent()) return *problem = "inconsistent table sizes", std::nullopt;
  return t;
}

}  // namespace

std::filesystem::path table_cache_dir() {
  if (const char* dir = std::getenv("BIMANIP_CACHE_DIR"); dir != nullptr && *dir != '\0')
    return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::filesystem::path(xdg) / "bimanip";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::filesystem::path(home) / ".cache" / "bimanip";
  }
  return std::filesystem::temp_directory_path() / "bimanip-cache";
}

std::filesystem::path table_cache_file() {
  return table_cache_dir() / ("solver-tables-v" + std::to_string(kFormatVersion) + ".bin");
}

namespace {

// Opens `file` and reads and checks its header against the version and table count expected.
std::optional<Header> read_header(std::ifstream& in, const std::filesystem::path& file,
                                  std::uint32_t version, std::uint32_t tables,
                                  std::string* problem) {
  if (!in) return *problem = "missing", std::nullopt;
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  Header h{};
  if (error || size < sizeof h || !in.read(reinterpret_cast<char*>(&h), sizeof h))
    return *problem = "truncated header", std::nullopt;
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0)
    return *problem = "not a table file", std::nullopt;
  if (h.version != version || h.tables != tables) {
    *problem = "stale (format version " + std::to_string(h.version) + ", " +
               std::to_string(h.tables) + " tables)";
    return std::nullopt;
  }
  if (size - sizeof h != h.payload_bytes) return *problem = "truncated payload", std::nullopt;
  return h;
}

Header make_header(std::uint32_t version, std::uint32_t tables, std::uint64_t payload_bytes,
                   std::uint64_t checksum) {
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = version;
  h.tables = tables;
  h.payload_bytes = payload_bytes;
  h.checksum = checksum;
  return h;
}

// Writes the header and the payload to a temporary file, then renames it into place.
void write_atomically(const std::filesystem::path& file, const Header& h, const char* payload,
                      std::size_t bytes) {
  std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(payload, static_cast<std::streamsize>(bytes));
    if (!out) throw std::runtime_error("cannot write table cache " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace

std::optional<SolverTables> read_table_file(const std::filesystem::path& file,
                                            std::string* problem) {
  std::string ignored;
  if (problem == nullptr) problem = &ignored;
  std::ifstream in(file, std::ios::binary);
  const std::optional<Header> h = read_header(in, file, kFormatVersion, table_count(), problem);
  if (!h) return std::nullopt;
  return read_payload(in, *h, problem);
}

void write_table_file(const std::filesystem::path& file, const SolverTables& tables) {
  std::vector<char> payload;
  payload.reserve(tables.total_bytes() + 1024);
  SolverTables::for_each_table(tables, [&](std::string_view, const auto& v) {
    const std::uint64_t count = v.size();
    const std::uint32_t element = sizeof(v[0]);
    const char* c = reinterpret_cast<const char*>(&count);
    const char* e = reinterpret_cast<const char*>(&element);
    const char* d = reinterpret_cast<const char*>(v.data());
    payload.insert(payload.end(), c, c + 8);
    payload.insert(payload.end(), e, e + 4);
    payload.insert(payload.end(), d, d + count * element);
  });
  Checksum sum;
  sum.add(payload.data(), payload.size());
  write_atomically(file, make_header(kFormatVersion, table_count(), payload.size(), sum.value()),
                   payload.data(), payload.size());
}

void write_words_file(const std::filesystem::path& file, const Mod3Table::Words& words) {
  const char* data = reinterpret_cast<const char*>(words.data());
  const std::size_t bytes = words.size() * sizeof(std::uint64_t);
  Checksum sum;
  sum.add(data, bytes);
  write_atomically(file, make_header(kWordsFormatVersion, 1, bytes, sum.value()), data, bytes);
}

std::optional<Mod3Table::Words> read_words_file(const std::filesystem::path& file,
                                                std::size_t expected_words, std::string* problem) {
  std::string ignored;
  if (problem == nullptr) problem = &ignored;
  std::ifstream in(file, std::ios::binary);
  const std::optional<Header> h = read_header(in, file, kWordsFormatVersion, 1, problem);
  if (!h) return std::nullopt;
  if (h->payload_bytes != expected_words * sizeof(std::uint64_t))
    return *problem = "wrong table size", std::nullopt;
  Mod3Table::Words words(expected_words);
  char* data = reinterpret_cast<char*>(words.data());
  Checksum sum;
  constexpr std::size_t kChunk = std::size_t{64} << 20;  // hashed while still in the cache
  for (std::size_t done = 0; done < h->payload_bytes;) {
    const std::size_t n = std::min<std::size_t>(kChunk, h->payload_bytes - done);
    if (!in.read(data + done, static_cast<std::streamsize>(n)))
      return *problem = "truncated payload", std::nullopt;
    sum.add(data + done, n);
    done += n;
  }
  if (sum.value() != h->checksum) return *problem = "checksum mismatch", std::nullopt;
  return words;
}

namespace {

// Loads with `read`, or (if `build` is set) builds, logs and caches with `write`.
template <class T>
std::optional<T> load_or_build(const std::filesystem::path& file, const char* what,
                               const std::function<std::optional<T>(std::string*)>& read,
                               const std::function<T()>& build,
                               const std::function<void(const T&)>& write,
                               TableLoadReport* report) {
  TableLoadReport r;
  r.file = file.string();
  auto start = std::chrono::steady_clock::now();
  std::optional<T> tables = read(&r.problem);
  r.load_ms = ms_since(start);
  if (tables) {
    r.from_cache = true;
  } else if (build) {
    log().info("{}: cache file {} not usable ({}); building", what, r.file, r.problem);
    start = std::chrono::steady_clock::now();
    tables = build();
    r.build_ms = ms_since(start);
    try {
      write(*tables);
      log().info("{}: built in {:.0f} ms, cached in {}", what, r.build_ms, r.file);
    } catch (const std::exception& e) {
      log().warn("{}: could not cache ({})", what, e.what());
    }
  }
  if (report != nullptr) *report = r;
  return tables;
}

}  // namespace

SolverTables load_or_build_tables(const std::filesystem::path& file,
                                  const std::function<SolverTables()>& build,
                                  TableLoadReport* report) {
  std::optional<SolverTables> tables = load_or_build<SolverTables>(
      file, "solver tables", [&](std::string* problem) { return read_table_file(file, problem); },
      build, [&](const SolverTables& t) { write_table_file(file, t); }, report);
  if (report != nullptr) report->bytes = tables->total_bytes();
  return std::move(*tables);
}

std::optional<Mod3Table::Words> load_or_build_words(const std::filesystem::path& file,
                                                    std::size_t expected_words,
                                                    const std::function<Mod3Table::Words()>& build,
                                                    TableLoadReport* report) {
  std::optional<Mod3Table::Words> words = load_or_build<Mod3Table::Words>(
      file, "table",
      [&](std::string* problem) { return read_words_file(file, expected_words, problem); }, build,
      [&](const Mod3Table::Words& w) { write_words_file(file, w); }, report);
  if (report != nullptr && words) report->bytes = words->size() * sizeof(std::uint64_t);
  return words;
}

void log_table_progress(const std::string& line) { log().info("{}", line); }

namespace {
struct ProcessTables {
  TableLoadReport report;
  SolverTables tables;
  ProcessTables()
      : tables(load_or_build_tables(table_cache_file(), SolverTables::build, &report)) {}
};
const ProcessTables& process_tables() {
  static const ProcessTables t;  // thread-safe initialisation (C++11 magic statics)
  return t;
}
}  // namespace

const SolverTables& solver_tables() { return process_tables().tables; }
const TableLoadReport& solver_tables_report() { return process_tables().report; }

}  // namespace bimanip::cube

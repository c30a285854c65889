#pragma once
// The solver tables' cache file: directory $BIMANIP_CACHE_DIR if set, else
// $XDG_CACHE_HOME/bimanip, else ~/.cache/bimanip. The file has a versioned header and a
// checksum; a missing, stale or corrupt file is rebuilt (with a log line), never trusted.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "cube/solver_tables.hpp"

namespace bimanip::cube {

std::filesystem::path table_cache_dir();
std::filesystem::path table_cache_file();

// Reads and checks a table file; nullopt (and why, in *problem) if missing, stale or corrupt.
std::optional<SolverTables> read_table_file(const std::filesystem::path& file,
                                            std::string* problem);
// Writes atomically (temporary file, then rename), creating the directory.
void write_table_file(const std::filesystem::path& file, const SolverTables& tables);

// One large table of 64-bit words in a file of its own (same header and checksum, its own
// version): the optimal solver's table. Reading checks that it has `expected_words` words.
void write_words_file(const std::filesystem::path& file, const Mod3Table::Words& words);
std::optional<Mod3Table::Words> read_words_file(const std::filesystem::path& file,
                                                std::size_t expected_words, std::string* problem);

// How the tables of a load_or_build call were obtained.
struct TableLoadReport {
  std::string file;
  bool from_cache = false;
  std::string problem;  // why the file was not used, if it was not
  double load_ms = 0;   // reading and checking the file (also when it failed)
  double build_ms = 0;  // building, when the file was not used
  std::size_t bytes = 0;
};

// Loads `file`, or builds with `build` and (best effort) writes the file.
SolverTables load_or_build_tables(const std::filesystem::path& file,
                                  const std::function<SolverTables()>& build,
                                  TableLoadReport* report = nullptr);
// The same for a words file; without `build` (null), a missing file gives nullopt.
std::optional<Mod3Table::Words> load_or_build_words(const std::filesystem::path& file,
                                                    std::size_t expected_words,
                                                    const std::function<Mod3Table::Words()>& build,
                                                    TableLoadReport* report = nullptr);

// A log line (stderr) about a table being built, for builds that take minutes.
void log_table_progress(const std::string& line);

// The report of the process-wide solver_tables() load (forces the load).
const TableLoadReport& solver_tables_report();

}  // namespace bimanip::cube

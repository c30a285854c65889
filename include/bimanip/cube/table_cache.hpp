#pragma once
// The solver tables' cache file: directory $BIMANIP_CACHE_DIR if set, else
// $XDG_CACHE_HOME/bimanip, else ~/.cache/bimanip. The file has a versioned header and a
// checksum; a missing, stale or corrupt file is rebuilt (with a log line), never trusted.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "bimanip/cube/solver_tables.hpp"

namespace bimanip::cube {

std::filesystem::path table_cache_dir();
std::filesystem::path table_cache_file();

// Reads and checks a table file; nullopt (and why, in *problem) if missing, stale or corrupt.
std::optional<SolverTables> read_table_file(const std::filesystem::path& file,
                                            std::string* problem);
// Writes atomically (temporary file, then rename), creating the directory.
void write_table_file(const std::filesystem::path& file, const SolverTables& tables);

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

// The report of the process-wide solver_tables() load (forces the load).
const TableLoadReport& solver_tables_report();

}  // namespace bimanip::cube

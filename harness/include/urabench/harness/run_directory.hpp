#pragma once
// The layout of a run directory, for its writers (`urabench run`, `urabench merge --out`, `tables`,
// `figures`) and its readers (`--resume`, `merge`, `tables`, `figures`) alike:
//
//   manifest.json   what produced the run (manifest.hpp), rewritten atomically
//   records.jsonl   one record per finished case, appended as cases finish (the resume state)
//   records.csv     the same records as CSV
//   paths.jsonl     with --save-paths: {"key", "path"} per record, written before its record
//   table_*.{md,tex,csv}, report.{md,html}, figures/   derived from the records
//   .urabench.lock  the writers' lock (RunDirectoryLock); it stays, empty of meaning, after a run
//
// Files are appended only by the process that holds the lock, and rewritten (atomically) only while
// no append to them is pending: a file another process appends to is never replaced.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/cell.hpp"

namespace urabench::harness {

class RunDirectory {
 public:
  static constexpr const char* kManifest = "manifest.json";
  static constexpr const char* kRecords = "records.jsonl";
  static constexpr const char* kRecordsCsv = "records.csv";
  static constexpr const char* kPaths = "paths.jsonl";
  static constexpr const char* kLock = ".urabench.lock";

  explicit RunDirectory(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path manifest() const { return dir_ / kManifest; }
  std::filesystem::path records() const { return dir_ / kRecords; }
  std::filesystem::path records_csv() const { return dir_ / kRecordsCsv; }
  std::filesystem::path paths() const { return dir_ / kPaths; }

  // True when the directory holds (part of) a run: a manifest, records or paths.
  bool holds_run() const;
  // The manifest, or nullopt when there is none; throws core::InputError when it is not a JSON object.
  std::optional<nlohmann::json> read_manifest() const;
  // For the readers of a finished run (`merge`, `figures`): the manifest, which must exist and hold
  // an "experiment" object. Throws core::InputError: "DIR: not a directory", "DIR: no manifest.json
  // (not an output directory of `urabench run`)", "FILE: not a JSON run manifest (...)", "FILE:
  // manifest has no 'experiment' object".
  nlohmann::json read_run_manifest() const;
  void write_manifest(const nlohmann::json& manifest) const;  // atomic, checked
  // The saved paths (paths.jsonl, written with --save-paths) by record key; nullopt when the run
  // saved none. A line that is not JSON is skipped (a line cut short by a crash: its record was
  // never written); a JSON line without a string "key" and a "path" of [x, y] cells is a
  // core::InputError naming the file and line.
  std::optional<std::map<std::string, std::vector<core::Cell>>> read_paths() const;
  // The files and folders of the layout that exist now (everything above but the lock), and the
  // temporaries (`NAME.tmpPID`) an interrupted atomic write can leave.
  std::vector<std::filesystem::path> existing_run_files() const;
  // Removes existing_run_files(). Only for the holder of the lock.
  void clear() const;
  // Removes the temporaries of interrupted atomic writes. Only for the holder of the lock (no other
  // writer can be in the middle of one).
  void remove_stale_temporaries() const;

 private:
  std::filesystem::path dir_;
};

// An exclusive lock on a run directory: flock(LOCK_EX | LOCK_NB) on DIR/.urabench.lock, held for the
// object's lifetime. The kernel releases it when the process ends in any way (a SIGKILL leaves no
// stale lock). The holder's pid, host, start time and command line are written into the lock file
// so that a refused process can name it. flock works across NFS clients on Linux (>= 2.6.12, where
// it is emulated with POSIX byte-range locks).
class RunDirectoryLock {
 public:
  // Creates the directory (and its parents) and takes the lock. Throws core::InputError naming the
  // directory and the other process when it is held, or the reason when the directory cannot be
  // created or written (e.g. an unwritable --out).
  explicit RunDirectoryLock(const std::filesystem::path& dir);
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;
  ~RunDirectoryLock();

 private:
  int fd_ = -1;
};

}  // namespace urabench::harness

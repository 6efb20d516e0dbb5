#pragma once
// Appends records as cases finish: one JSON line to records.jsonl and one row to records.csv (and,
// with paths, a line to paths.jsonl before them), each written whole or not at all
// (core::AppendFile), so a killed run loses at most the cases in flight and a full disk leaves no
// half line. Thread-safe. Only the holder of the run directory's lock may construct one.
#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "urabench/analysis/record.hpp"
#include "urabench/core/cell.hpp"
#include "urabench/core/file_write.hpp"
#include "urabench/harness/run_directory.hpp"

namespace urabench::harness {

class RecordWriter {
 public:
  // With resume, keeps the finished records in dir (dropping a line cut short by a crash, and a record
  // written twice) and reports their keys through done(); without it, starts empty files. Throws
  // core::InputError when the files cannot be written (the directory is then as it was).
  RecordWriter(const RunDirectory& dir, bool resume, bool save_paths);

  const std::set<std::string>& done() const { return done_; }
  // Writes the record (and its path). Returns false when it could not be written: then error() says
  // why, failed() is true, and no later append writes anything (the run must stop scheduling).
  bool append(const analysis::Record& record, const std::vector<core::Cell>* path = nullptr);
  bool failed() const { return failed_.load(std::memory_order_relaxed); }
  std::string error() const;
  std::size_t recorded() const;  // records in records.jsonl: kept by resume plus appended

  // Rewrites records.jsonl and records.csv sorted by key (atomic), so that the files do not depend on
  // the order in which threads finished. Returns the records. Throws core::InputError on a write
  // failure, leaving the appended files as they were.
  std::vector<analysis::Record> finalize();

 private:
  RunDirectory dir_;
  bool save_paths_;
  mutable std::mutex mutex_;
  core::AppendFile jsonl_, csv_, paths_;
  std::set<std::string> done_;
  std::atomic<bool> failed_{false};
  std::string error_;
};

// Writes records.jsonl and records.csv in dir, sorted by key, each atomically (what finalize() leaves).
// Returns the records in that order.
std::vector<analysis::Record> write_sorted_records(const std::filesystem::path& dir, std::vector<analysis::Record> records);

}  // namespace urabench::harness

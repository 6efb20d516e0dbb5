#pragma once
// Appends records as cases finish: one JSON line to records.jsonl and one row to records.csv, flushed
// per record, so a killed run loses at most the case in flight. Thread-safe.
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "urabench/analysis/record.hpp"
#include "urabench/core/cell.hpp"

namespace urabench::harness {

class RecordWriter {
 public:
  // With resume, keeps the finished records in dir (dropping a line cut short by a crash) and
  // reports their keys through done(); without it, starts empty files.
  RecordWriter(const std::filesystem::path& dir, bool resume, bool save_paths);

  const std::set<std::string>& done() const { return done_; }
  void append(const analysis::Record& record, const std::vector<core::Cell>* path = nullptr);

  // Rewrites records.jsonl and records.csv sorted by key (atomic), so that the files do not depend on
  // the order in which threads finished. Returns the records.
  std::vector<analysis::Record> finalize();

 private:
  std::filesystem::path dir_;
  bool save_paths_;
  std::mutex mutex_;
  std::ofstream jsonl_, csv_, paths_;
  std::set<std::string> done_;
};

// Writes records.jsonl and records.csv in dir, sorted by key, each atomically (what finalize() leaves).
// Returns the records in that order.
std::vector<analysis::Record> write_sorted_records(const std::filesystem::path& dir, std::vector<analysis::Record> records);

}  // namespace urabench::harness

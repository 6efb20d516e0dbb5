#include "urabench/harness/record_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/json_file.hpp"

namespace urabench::harness {
namespace fs = std::filesystem;

namespace {
std::string jsonl_text(const std::vector<analysis::Record>& records) {
  std::string text;
  for (const auto& r : records) text += analysis::to_json(r).dump() + "\n";
  return text;
}
std::string csv_text(const std::vector<analysis::Record>& records) {
  std::string text = analysis::csv_header() + "\n";
  for (const auto& r : records) text += analysis::to_csv_row(r) + "\n";
  return text;
}
// A kill can leave a path whose record was never written, or half a line; appending after it
// would corrupt the next line. Keeps one complete line per finished record.
void keep_finished_paths(const fs::path& file, const std::set<std::string>& done) {
  std::ifstream in(file);
  std::set<std::string> kept;
  std::string text, line;
  while (std::getline(in, line)) {
    const auto j = core::try_parse_json(line);
    if (!j || !j->is_object() || !j->contains("key") || !(*j)["key"].is_string()) continue;
    const std::string key = (*j)["key"].get<std::string>();
    if (done.contains(key) && kept.insert(key).second) text += line + "\n";
  }
  core::write_file_atomic(file, text);
}
}  // namespace

RecordWriter::RecordWriter(const RunDirectory& dir, bool resume, bool save_paths) : dir_(dir), save_paths_(save_paths) {
  const fs::path jsonl = dir_.records();
  std::vector<analysis::Record> kept;
  std::error_code ec;
  if (resume && fs::exists(jsonl, ec)) {
    bool truncated = false;
    kept = analysis::read_records_jsonl(jsonl.string(), &truncated);
    if (truncated) fmt::print(stderr, "resume: dropped a partial last record in {}\n", jsonl.string());
    // A record written twice (a crash between append and the next start) is kept once.
    std::vector<analysis::Record> unique;
    for (auto& r : kept) {
      if (done_.insert(r.key()).second) unique.push_back(std::move(r));
    }
    kept.swap(unique);
  }
  core::write_file_atomic(jsonl, jsonl_text(kept));
  core::write_file_atomic(dir_.records_csv(), csv_text(kept));
  jsonl_ = core::AppendFile(jsonl);
  csv_ = core::AppendFile(dir_.records_csv());
  if (save_paths_) {
    if (resume && fs::exists(dir_.paths(), ec)) {
      keep_finished_paths(dir_.paths(), done_);
    } else {
      core::write_file_atomic(dir_.paths(), "");
    }
    paths_ = core::AppendFile(dir_.paths());
  }
}

bool RecordWriter::append(const analysis::Record& record, const std::vector<core::Cell>* path) {
  const std::string line = analysis::to_json(record).dump() + "\n";
  const std::string row = analysis::to_csv_row(record) + "\n";
  std::string path_line;
  if (save_paths_ && path != nullptr) {
    nlohmann::json cells = nlohmann::json::array();
    for (const core::Cell& c : *path) cells.push_back({c.x, c.y});
    path_line = nlohmann::json{{"key", record.key()}, {"path", cells}}.dump() + "\n";
  }
  std::lock_guard lock(mutex_);
  if (failed_) return false;
  if (done_.contains(record.key())) return true;
  try {
    // The path goes first: a record on disk always has its path when paths are saved. The record
    // counts once records.jsonl holds it (resume rebuilds records.csv from records.jsonl).
    if (!path_line.empty()) paths_.append(path_line);
    jsonl_.append(line);
    done_.insert(record.key());
    csv_.append(row);
  } catch (const core::InputError& e) {
    error_ = e.what();
    failed_ = true;
    return done_.contains(record.key());
  }
  return true;
}

std::string RecordWriter::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

std::size_t RecordWriter::recorded() const {
  std::lock_guard lock(mutex_);
  return done_.size();
}

std::vector<analysis::Record> RecordWriter::finalize() {
  std::lock_guard lock(mutex_);
  jsonl_.close();
  csv_.close();
  paths_.close();
  return write_sorted_records(dir_.dir(), analysis::read_records_jsonl(dir_.records().string()));
}

std::vector<analysis::Record> write_sorted_records(const fs::path& dir, std::vector<analysis::Record> records) {
  records = analysis::sorted_by_key(std::move(records));
  core::write_file_atomic(dir / RunDirectory::kRecords, jsonl_text(records));
  core::write_file_atomic(dir / RunDirectory::kRecordsCsv, csv_text(records));
  return records;
}

}  // namespace urabench::harness

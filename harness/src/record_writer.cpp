#include "urabench/harness/record_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"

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
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("key") || !j["key"].is_string()) continue;
    const std::string key = j["key"].get<std::string>();
    if (done.contains(key) && kept.insert(key).second) text += line + "\n";
  }
  analysis::write_file_atomic(file, text);
}
}  // namespace

RecordWriter::RecordWriter(const fs::path& dir, bool resume, bool save_paths) : dir_(dir), save_paths_(save_paths) {
  fs::create_directories(dir_);
  const fs::path jsonl = dir_ / "records.jsonl";
  std::vector<analysis::Record> kept;
  if (resume && fs::exists(jsonl)) {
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
  analysis::write_file_atomic(jsonl, jsonl_text(kept));
  analysis::write_file_atomic(dir_ / "records.csv", csv_text(kept));
  jsonl_.open(jsonl, std::ios::app);
  csv_.open(dir_ / "records.csv", std::ios::app);
  if (!jsonl_ || !csv_) throw core::InputError(fmt::format("{}: cannot open records for writing", dir_.string()));
  if (save_paths_) {
    if (resume && fs::exists(dir_ / "paths.jsonl")) keep_finished_paths(dir_ / "paths.jsonl", done_);
    paths_.open(dir_ / "paths.jsonl", resume ? std::ios::app : std::ios::trunc);
    if (!paths_) throw core::InputError(fmt::format("{}: cannot open paths.jsonl", dir_.string()));
  }
}

void RecordWriter::append(const analysis::Record& record, const std::vector<core::Cell>* path) {
  const std::string line = analysis::to_json(record).dump() + "\n";
  const std::string row = analysis::to_csv_row(record) + "\n";
  std::string path_line;
  if (save_paths_ && path != nullptr) {
    nlohmann::json cells = nlohmann::json::array();
    for (const core::Cell& c : *path) cells.push_back({c.x, c.y});
    path_line = nlohmann::json{{"key", record.key()}, {"path", cells}}.dump() + "\n";
  }
  std::lock_guard lock(mutex_);
  if (!done_.insert(record.key()).second) return;
  // The path goes first: a record on disk always has its path when paths are saved.
  if (!path_line.empty()) paths_ << path_line << std::flush;
  jsonl_ << line << std::flush;
  csv_ << row << std::flush;
}

std::vector<analysis::Record> RecordWriter::finalize() {
  std::lock_guard lock(mutex_);
  jsonl_.close();
  csv_.close();
  if (paths_.is_open()) paths_.close();
  return write_sorted_records(dir_, analysis::read_records_jsonl((dir_ / "records.jsonl").string()));
}

std::vector<analysis::Record> write_sorted_records(const fs::path& dir, std::vector<analysis::Record> records) {
  records = analysis::sorted_by_key(std::move(records));
  analysis::write_file_atomic(dir / "records.jsonl", jsonl_text(records));
  analysis::write_file_atomic(dir / "records.csv", csv_text(records));
  return records;
}

}  // namespace urabench::harness

#pragma once
// The one strict JSON reader for files a user or a run wrote: a whole file (manifest.json, an
// experiment .json, a benchmark JSON) or one line of a JSONL file (records.jsonl, paths.jsonl).
// Every error is a core::InputError that names the file, and the line for JSONL, with the parser's
// own position and reason, e.g.
//   "runs/a/manifest.json: not valid JSON (syntax error at line 3, column 1: ...)"
//   "runs/a/records.jsonl:7: not a JSON record (syntax error at line 1, column 12: ...)".
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace urabench::core {

// The file's one JSON value. A file that cannot be opened is named as core::read_input_file names
// it ("no such file", "is a directory, not a file", ...). `what` names what the file should hold
// ("run manifest"): the message then says "not a JSON <what>"; empty, it says "not valid JSON".
nlohmann::json read_json_file(const std::filesystem::path& file, std::string_view what = {});

// `text` as one JSON value; `where` names its origin in the message (a file after it was
// rewritten, e.g. Google Benchmark's NaN replaced; a command-line option such as "--source").
nlohmann::json parse_json(std::string_view text, const std::string& where, std::string_view what = {});

// Line `line` (from 1) of JSONL file `file`, parsed; `what` as above.
nlohmann::json parse_json_line(std::string_view text, const std::filesystem::path& file, std::size_t line,
                               std::string_view what = {});

// For the readers that tolerate a line cut short by a crash (the last line of records.jsonl, any
// line of paths.jsonl while a run is resumed or merged): the value, or nullopt when `text` is not JSON.
std::optional<nlohmann::json> try_parse_json(std::string_view text);

}  // namespace urabench::core

#pragma once
// The records.jsonl schema, defined once: every JSON key of a record with the Record member it
// holds, whether a reader requires it, when the writer writes it, and the values it may take.
// to_json (the writer), record_from_json (every reader: tables, figures, --resume, merge) and
// check_record are driven by this table alone, so the writer and the readers cannot disagree.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "urabench/analysis/record.hpp"

namespace urabench::analysis {

struct RecordField {
  using Member = std::variant<std::string Record::*, int Record::*, bool Record::*, std::uint64_t Record::*,
                              double Record::*, std::optional<double> Record::*, std::optional<int> Record::*,
                              std::pair<int Record::*, int Record::*>>;  // a pair: a JSON [a, b]
  const char* key;
  Member member;
  bool required = false;  // else absent reads as the member's default
  // When the writer writes the key (nullptr: always; an empty optional then is JSON null).
  bool (*written)(const Record&) = nullptr;
  // Numbers (each of a pair) must lie in [lo, hi] and be finite; null is allowed for optionals.
  double lo = 0.0, hi = 0.0;
  // Text that must be one of these (empty: any text).
  std::vector<std::string> one_of = {};
};

const std::vector<RecordField>& record_fields();

// Throws core::InputError naming the first field outside the schema, e.g.
// "field 'path_accuracy' = 101 is outside [0, 100]", "field 'kind' = 'dynamc' is not one of static, dynamic".
void check_record(const Record& r);

}  // namespace urabench::analysis

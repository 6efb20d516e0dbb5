// The strict JSON and CSV readers (core/json_file.hpp, core/csv_file.hpp): every bad input is an
// InputError naming the file and the line (and, for CSV, the column), never a crash or a value.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "urabench/core/csv_file.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/json_file.hpp"

namespace urabench::core {
namespace {

namespace fs = std::filesystem;

class StrictReaders : public ::testing::Test {
 protected:
  fs::path dir_ = fs::temp_directory_path() / ("urabench_strict_readers_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  template <typename F>
  static std::string message_of(F&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  }
};

TEST_F(StrictReaders, JsonFileIsReadAndItsErrorsNameTheFile) {
  const fs::path ok = write("ok.json", "{\"a\": [1, 2]}\n");
  EXPECT_EQ(read_json_file(ok).at("a").at(1).get<int>(), 2);
  const fs::path bad = write("bad.json", "{\"a\": \n  [1, 2}\n");
  const std::string m = message_of([&] { (void)read_json_file(bad); });
  EXPECT_EQ(m.rfind(bad.string() + ": not valid JSON (", 0), 0u) << m;
  EXPECT_NE(m.find("line 2"), std::string::npos) << m;  // the parser's position inside the file
  EXPECT_NE(message_of([&] { (void)read_json_file(bad, "run manifest"); }).find(": not a JSON run manifest ("),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)read_json_file(dir_ / "none.json"); }).find("none.json: no such file"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)read_json_file(write("empty.json", "")); }).find("empty.json: not valid JSON"),
            std::string::npos);
}

TEST_F(StrictReaders, BadJsonLineNamesFileAndLine) {
  EXPECT_EQ(parse_json_line("{\"k\": 1}", "runs/a/paths.jsonl", 3).at("k").get<int>(), 1);
  const std::string m = message_of([] { (void)parse_json_line("{\"k\": ", "runs/a/records.jsonl", 7, "record"); });
  EXPECT_EQ(m.rfind("runs/a/records.jsonl:7: not a JSON record (", 0), 0u) << m;
  // A number JSON cannot hold (nlohmann throws out_of_range, not parse_error) is refused the same way.
  const std::string overflow = message_of([] { (void)parse_json_line("{\"k\": 1e999}", "r.jsonl", 2, "record"); });
  EXPECT_EQ(overflow.rfind("r.jsonl:2: not a JSON record (", 0), 0u) << overflow;
  EXPECT_NE(overflow.find("1e999"), std::string::npos) << overflow;
  EXPECT_FALSE(try_parse_json("{\"k\": 1e999}"));
  EXPECT_FALSE(try_parse_json("{\"k\": "));
  ASSERT_TRUE(try_parse_json("[1]"));
  EXPECT_EQ(try_parse_json("[1]")->at(0).get<int>(), 1);
  EXPECT_EQ(message_of([] { (void)parse_json("nul", "--source"); }).rfind("--source: not valid JSON (", 0), 0u);
}

TEST_F(StrictReaders, CsvRowsAreReadStrictly) {
  const fs::path f = write("ok.csv", "name,n,x\nalpha,3,0.25\n\nbeta,-1,nan\n");
  const CsvFile csv = CsvFile::read(f, "name,n,x", "test table");
  ASSERT_EQ(csv.rows(), 2u);  // the blank line is skipped
  EXPECT_EQ(csv.text(0, 0), "alpha");
  EXPECT_EQ(csv.integer(0, 1), 3);
  EXPECT_DOUBLE_EQ(csv.number(0, 2), 0.25);
  EXPECT_EQ(csv.line(1), 4u);
  EXPECT_EQ(csv.integer(1, 1), -1);
  EXPECT_TRUE(std::isnan(csv.number(1, 2)));
}

TEST_F(StrictReaders, CsvErrorsNameFileLineAndColumn) {
  const std::string header = "name,n,x";
  const auto error = [&](const std::string& name, const std::string& text, int column) {
    return message_of([&] {
      const CsvFile csv = CsvFile::read(write(name, text), header, "test table");
      for (std::size_t r = 0; r < csv.rows(); ++r) (void)(column == 1 ? csv.integer(r, 1) : csv.number(r, 2));
    });
  };
  const std::string missing = error("missing.csv", "alpha,3,0.25\n", 1);
  EXPECT_NE(missing.find("missing.csv:1: not a test table (expected the header 'name,n,x')"), std::string::npos) << missing;
  EXPECT_NE(error("empty.csv", "", 1).find("empty.csv:1: not a test table"), std::string::npos);
  const std::string fields = error("fields.csv", header + "\nalpha,3,0.25\nbeta,4\n", 1);
  EXPECT_NE(fields.find("fields.csv:3: expected 3 fields, got 2"), std::string::npos) << fields;
  EXPECT_NE(error("extra.csv", header + "\nalpha,3,0.25,9\n", 1).find("extra.csv:2: expected 3 fields, got 4"),
            std::string::npos);
  const std::string integer = error("int.csv", header + "\nalpha,3,0.25\nbeta,4x,1\n", 1);
  EXPECT_NE(integer.find("int.csv:3: field 'n' is not a number: '4x'"), std::string::npos) << integer;
  EXPECT_NE(error("frac.csv", header + "\nalpha,3.5,1\n", 1).find("frac.csv:2: field 'n' is not a number: '3.5'"),
            std::string::npos);
  EXPECT_NE(error("num.csv", header + "\nalpha,3, 0.25\n", 2).find("num.csv:2: field 'x' is not a number: ' 0.25'"),
            std::string::npos);
  EXPECT_NE(error("blank.csv", header + "\nalpha,3,\n", 2).find("blank.csv:2: field 'x' is not a number: ''"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)CsvFile::read(dir_ / "absent.csv", header, "test table"); }).find("absent.csv: no such file"),
            std::string::npos);
}

}  // namespace
}  // namespace urabench::core

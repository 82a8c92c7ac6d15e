// ResultsTable reads results.csv as RFC 4180: quoted fields with commas, doubled quotes and line
// breaks, CRLF; positioned errors; columns by name with a "did you mean".

#include "figures/ResultsTable.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "figures/SweepTestData.hpp"

namespace slungsim {
namespace {

using Fields = std::vector<std::string>;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ResultsTableTest, GivenQuotedFieldsWhenParsedThenCommasQuotesAndLineBreaksAreKept) {
  const auto records = parseCsv("a,\"b,c\",\"say \"\"hi\"\"\"\r\n\"two\nlines\",,\"\"\n3,4,5");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].fields, (Fields{"a", "b,c", "say \"hi\""}));
  EXPECT_EQ(records[1].fields, (Fields{"two\nlines", "", ""}));
  EXPECT_EQ(records[2].fields, (Fields{"3", "4", "5"}));
  EXPECT_EQ(records[0].line, 1);
  EXPECT_EQ(records[1].line, 2);
  EXPECT_EQ(records[2].line, 4) << "the quoted line break counts";
}

TEST(ResultsTableTest, GivenTrailingCommaWhenParsedThenTheLastFieldIsEmpty) {
  const auto records = parseCsv("x,y\n1,\n");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1].fields, (Fields{"1", ""}));
  EXPECT_EQ(parseCsv("x,y\n1,").back().fields, (Fields{"1", ""}));
}

TEST(ResultsTableTest, GivenAnUnclosedQuoteWhenParsedThenErrorNamesWhereItOpened) {
  EXPECT_NE(errorOf([] { parseCsv("a,b\n1,\"open\n2,3\n", "r.csv"); }).find("r.csv:2:3"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseCsv("a,\"b\"c\n", "r.csv"); }).find("r.csv:1:6"), std::string::npos);
}

TEST(ResultsTableTest, GivenTheSweepTableWhenReadThenListValuesAreOneField) {
  const ResultsTable t = ResultsTable::fromText(testing::kSweepResultsCsv, "results.csv");
  ASSERT_EQ(t.rows.size(), 9u);
  const std::size_t amplitude = t.column("wind.gusts.0.amplitude_m_s", "--hue");
  EXPECT_EQ(t.rows[0][amplitude], "[4, 0, 0]");
  EXPECT_EQ(t.rows[0].size(), t.header.size());
  EXPECT_EQ(t.row_lines[8], 10);
}

TEST(ResultsTableTest, GivenARowWithTooFewFieldsWhenReadThenErrorNamesItsLine) {
  const std::string e = errorOf([] { ResultsTable::fromText("a,b\n1,2\n3\n", "r.csv"); });
  EXPECT_NE(e.find("r.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("1 fields, the header 2"), std::string::npos) << e;
}

TEST(ResultsTableTest, GivenNoTextWhenReadThenEmptyTableError) {
  EXPECT_NE(errorOf([] { ResultsTable::fromText("", "r.csv"); }).find("empty"), std::string::npos);
  EXPECT_NE(errorOf([] { ResultsTable::read("/nonexistent/results.csv"); }).find("cannot read"),
            std::string::npos);
}

TEST(ResultsTableTest, GivenAMisspeltColumnWhenLookedUpThenTheErrorListsColumnsAndSuggests) {
  const ResultsTable t = ResultsTable::fromText(testing::kSweepResultsCsv, "results.csv");
  const std::string e = errorOf([&] { t.column("alpha_peek_rad", "--y"); });
  EXPECT_NE(e.find("--y 'alpha_peek_rad'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'alpha_peak_rad'"), std::string::npos) << e;
  EXPECT_NE(e.find("payload.rod_length_m"), std::string::npos) << "lists the columns: " << e;
  EXPECT_NE(
      errorOf([&] { t.column("rod_length_m", "--x"); }).find("did you mean 'payload.rod_length_m'"),
      std::string::npos)
      << "section left off";
  EXPECT_EQ(errorOf([&] { t.column("completely_different", "--x"); }).find("did you mean"),
            std::string::npos);
}

TEST(ResultsTableTest, GivenNumbersAndTextWhenParsedAsNumbersThenOnlyWholeFiniteNumbersCount) {
  EXPECT_EQ(parseNumber("0.25"), 0.25);
  EXPECT_EQ(parseNumber(" -3e2 "), -300.0);
  EXPECT_FALSE(parseNumber("").has_value());
  EXPECT_FALSE(parseNumber("1.5x").has_value());
  EXPECT_FALSE(parseNumber("[4, 0, 0]").has_value());
  EXPECT_FALSE(parseNumber("nan").has_value());
  EXPECT_FALSE(parseNumber("inf").has_value());
}

}  // namespace
}  // namespace slungsim

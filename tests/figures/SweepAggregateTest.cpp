// The numbers behind a sweep figure, from a hand-written results.csv with known values: mean,
// min and max per (hue, x), numeric order, left-out rows counted by reason, the heat-map grid,
// the log-axis rule and every input error.

#include "figures/SweepAggregate.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "figures/SweepTestData.hpp"

namespace slungsim {
namespace {

ResultsTable table() {
  return ResultsTable::fromText(testing::kSweepResultsCsv, "results.csv");
}

SweepPlotSpec spec(std::string x, std::string y, std::string hue = "") {
  SweepPlotSpec s;
  s.x_key = std::move(x);
  s.y_metric = std::move(y);
  s.hue_key = std::move(hue);
  return s;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

void expectStats(const std::optional<SweepStats>& s, double mean, double min, double max,
                 int count) {
  ASSERT_TRUE(s.has_value());
  EXPECT_DOUBLE_EQ(s->mean, mean);
  EXPECT_DOUBLE_EQ(s->min, min);
  EXPECT_DOUBLE_EQ(s->max, max);
  EXPECT_EQ(s->count, count);
}

TEST(SweepAggregateTest, GivenSeedsPerPointWhenAggregatedThenMeanAndMinMaxPerHueAndX) {
  const SweepLines l = aggregateLines(
      table(), spec("payload.rod_length_m", "alpha_peak_rad", "controller.gains.k_alpha_m_s_rad"));
  // x in numeric order (the text order would be 0.1, 10, 9)
  EXPECT_EQ(l.x.labels, (std::vector<std::string>{"0.1", "9", "10"}));
  EXPECT_EQ(l.x.values, (std::vector<double>{0.1, 9, 10}));
  EXPECT_TRUE(l.x.numeric);
  EXPECT_FALSE(l.log_x) << "10 / 0.1 is two decades, not more";
  ASSERT_EQ(l.series.size(), 2u);
  EXPECT_EQ(l.series[0].hue_label, "0");
  expectStats(l.series[0].points[0], 3.0, 1.0, 6.0, 3);  // 1, 2, 6
  EXPECT_FALSE(l.series[0].points[1].has_value()) << "no k_alpha = 0 run at l = 9";
  expectStats(l.series[0].points[2], 6.0, 4.0, 8.0, 2);  // 4, 8
  EXPECT_EQ(l.series[1].hue_label, "1");
  expectStats(l.series[1].points[0], 0.5, 0.5, 0.5, 1);  // its second seed diverged
  expectStats(l.series[1].points[1], 0.25, 0.25, 0.25, 1);
  EXPECT_FALSE(l.series[1].points[2].has_value());
  EXPECT_EQ(l.rows_used, 7);
  EXPECT_EQ(l.skipped.not_completed, 2);
  EXPECT_EQ(l.skipped.statuses.at("diverged"), 1);
  EXPECT_EQ(l.skipped.statuses.at("rod_limit_hit"), 1);
  EXPECT_EQ(l.skipped.no_value, 0);
}

TEST(SweepAggregateTest, GivenEmptyMetricCellsWhenAggregatedThenLeftOutAndCounted) {
  const SweepLines l =
      aggregateLines(table(), spec("payload.rod_length_m", "stop1_settling_time_s"));
  ASSERT_EQ(l.series.size(), 1u);
  expectStats(l.series[0].points[0], 7.0 / 3.0, 1.0, 3.5, 3);  // 2.5, 3.5, 1.0
  expectStats(l.series[0].points[1], 0.75, 0.75, 0.75, 1);
  expectStats(l.series[0].points[2], 4.0, 4.0, 4.0, 1);
  EXPECT_EQ(l.skipped.no_value, 2);
  EXPECT_EQ(l.skipped.not_completed, 2);
  EXPECT_EQ(l.skipped.note("stop1_settling_time_s"),
            "4 runs left out: 2 not completed (diverged 1, rod_limit_hit 1), 2 without a value of "
            "stop1_settling_time_s");
}

TEST(SweepAggregateTest, GivenAListValuedHueWhenAggregatedThenNaturalOrder) {
  const SweepLines l = aggregateLines(
      table(), spec("payload.rod_length_m", "alpha_peak_rad", "wind.gusts.0.amplitude_m_s"));
  ASSERT_EQ(l.series.size(), 2u);
  EXPECT_EQ(l.series[0].hue_label, "[4, 0, 0]");
  EXPECT_EQ(l.series[1].hue_label, "[12, 0, 0]");
  const SweepLines by_list =
      aggregateLines(table(), spec("wind.gusts.0.amplitude_m_s", "alpha_peak_rad"));
  EXPECT_FALSE(by_list.x.numeric);
  EXPECT_EQ(by_list.x.values, (std::vector<double>{0, 1})) << "categories at positions";
  expectStats(by_list.series[0].points[0], 21.0 / 5.0, 1.0, 8.0, 5);  // 1, 2, 6, 4, 8
}

TEST(SweepAggregateTest, GivenTwoKeysWhenGriddedThenMeanPerCellAndEmptyCellsKept) {
  SweepPlotSpec s = spec("payload.rod_length_m", "alpha_peak_rad");
  s.heatmap_key = "controller.gains.k_alpha_m_s_rad";
  const SweepGrid g = aggregateGrid(table(), s);
  ASSERT_EQ(g.x.labels.size(), 3u);
  ASSERT_EQ(g.y.labels, (std::vector<std::string>{"0", "1"}));
  expectStats(g.at(0, 0), 3.0, 1.0, 6.0, 3);
  EXPECT_FALSE(g.at(1, 0).has_value());
  expectStats(g.at(2, 0), 6.0, 4.0, 8.0, 2);
  expectStats(g.at(0, 1), 0.5, 0.5, 0.5, 1);
  expectStats(g.at(1, 1), 0.25, 0.25, 0.25, 1);
  EXPECT_FALSE(g.at(2, 1).has_value());
  // A key value whose every run lacks the metric keeps its (empty) cells on the map.
  const ResultsTable never = ResultsTable::fromText(
      "x,k,status,m\n1,a,completed,1\n2,b,completed,\n2,a,diverged,\n", "r.csv");
  SweepPlotSpec n = spec("x", "m");
  n.heatmap_key = "k";
  const SweepGrid sparse = aggregateGrid(never, n);
  EXPECT_EQ(sparse.x.labels, (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(sparse.y.labels, (std::vector<std::string>{"a", "b"}));
  expectStats(sparse.at(0, 0), 1.0, 1.0, 1.0, 1);
  EXPECT_FALSE(sparse.at(1, 0).has_value());
  EXPECT_FALSE(sparse.at(1, 1).has_value());
}

TEST(SweepAggregateTest, GivenXOverMoreThanTwoDecadesWhenAggregatedThenLogAxis) {
  const std::string csv = "x,status,m\n0.01,completed,1\n0.1,completed,2\n1.01,completed,3\n";
  const ResultsTable t = ResultsTable::fromText(csv, "r.csv");
  EXPECT_TRUE(aggregateLines(t, spec("x", "m")).log_x);
  const ResultsTable with_zero =
      ResultsTable::fromText("x,status,m\n0,completed,1\n5,completed,2\n", "r.csv");
  EXPECT_FALSE(aggregateLines(with_zero, spec("x", "m")).log_x);
  SweepPlotSpec forced = spec("x", "m");
  forced.force_log_x = true;
  EXPECT_NE(errorOf([&] { aggregateLines(with_zero, forced); }).find("> 0 for a log axis"),
            std::string::npos);
  const ResultsTable narrow =
      ResultsTable::fromText("x,status,m\n1,completed,1\n5,completed,2\n", "r.csv");
  EXPECT_TRUE(aggregateLines(narrow, forced).log_x);
}

TEST(SweepAggregateTest, GivenBadInputWhenAggregatedThenClearErrors) {
  const ResultsTable t = table();
  EXPECT_NE(errorOf([&] {
              aggregateLines(t, spec("rod_length_m", "alpha_peak_rad"));
            }).find("--x 'rod_length_m'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              aggregateLines(t, spec("payload.rod_length_m", "alpha_peak_rad", "k"));
            }).find("--hue 'k'"),
            std::string::npos);
  const std::string non_numeric =
      errorOf([&] { aggregateLines(t, spec("payload.rod_length_m", "status")); });
  EXPECT_NE(
      non_numeric.find("results.csv:2: --y 'status' must be a numeric column, got 'completed'"),
      std::string::npos)
      << non_numeric;
  const ResultsTable header_only = ResultsTable::fromText("x,status,m\n", "h.csv");
  EXPECT_NE(errorOf([&] { aggregateLines(header_only, spec("x", "m")); }).find("has no rows"),
            std::string::npos);
  const ResultsTable none_usable =
      ResultsTable::fromText("x,status,m\n1,diverged,\n2,completed,\n", "n.csv");
  const std::string e = errorOf([&] { aggregateLines(none_usable, spec("x", "m")); });
  EXPECT_NE(e.find("no run in n.csv has a value of 'm'"), std::string::npos) << e;
  EXPECT_NE(e.find("1 not completed (diverged 1), 1 without a value of m"), std::string::npos) << e;
}

}  // namespace
}  // namespace slungsim

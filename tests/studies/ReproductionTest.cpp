// `reproduce`: quick mode judges every claim as the full run does, a cut run is never judged, the
// report writes valid PNG figures, and its numbers come from the runs (a changed parameter changes
// the reported number).

#include "studies/Reproduction.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slungsim {
namespace {

namespace fs = std::filesystem;

// The abrupt stop (15 s) and the "1 s after its peak" window fit in 18 s; the claims on such cut
// runs are not judged, but their numbers are reported.
constexpr double kCut_s = 18.0;

fs::path tempDir(const std::string& tag) {
  const fs::path d =
      fs::temp_directory_path() / ("slungsim-repro-" + std::to_string(::getpid()) + "-" + tag);
  fs::remove_all(d);
  return d;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool isPng(const fs::path& p) {
  const std::string b = readAll(p);
  return b.size() > 33 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
         b.compare(12, 4, "IHDR") == 0;
}

std::string threeDecimals(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

/// The full reproduction (every case to its world's end, one at a time, no figures), run once
/// for the tests that compare against it. It costs ~2.5 s of CPU (17 + 1 runs of 20-45 s at
/// ~120x real time), so the suite can afford it beside the quick run: no cheaper stand-in needed.
class ReproductionVerdicts : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ReproductionOptions o;
    o.out_dir = tempDir("full").string();
    o.draw_figures = false;
    full_ = new ReproductionResult(Reproduction::run(o));
  }
  static void TearDownTestSuite() {
    fs::remove_all(fs::path(full_->report_path).parent_path());
    delete full_;
    full_ = nullptr;
  }
  static const ReproductionResult& full() { return *full_; }

 private:
  static inline ReproductionResult* full_ = nullptr;
};

TEST_F(ReproductionVerdicts, GivenQuickModeWhenRunThenEveryClaimHasTheFullRunsVerdictAndNumbers) {
  // GIVEN quick mode (as `reproduce --quick` sets it) into a fresh folder
  ReproductionOptions o;
  o.out_dir = tempDir("quick").string();
  o.jobs = Reproduction::kQuickJobs;
  // WHEN every case is reproduced
  const ReproductionResult r = Reproduction::run(o);
  // THEN report.md exists, names every claim and links figures that are real PNGs
  const std::string report = readAll(r.report_path);
  ASSERT_FALSE(report.empty());
  for (const char* id :
       {"fig2-hover", "fig2-paper-literal", "fig3-forward", "fig4b-feedback", "abstract-1s",
        "fig4c-no-feedback", "fig5-comparison-37", "table2-outdoor", "hover-all-controllers"}) {
    EXPECT_NE(r.claim(id), nullptr) << id;
    EXPECT_NE(report.find(id), std::string::npos) << id;
  }
  ASSERT_GE(r.figures.size(), 6u);
  for (const std::string& f : r.figures) {
    EXPECT_TRUE(isPng(f)) << f;
    EXPECT_NE(report.find("figures/" + fs::path(f).filename().string()), std::string::npos);
  }
  // AND every case ran to its world's end, in the full run's order
  ASSERT_EQ(r.cases.size(), full().cases.size());
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    const CaseOutcome& c = r.cases[i];
    EXPECT_EQ(c.spec.id, full().cases[i].spec.id);
    if (!c.ran) continue;
    EXPECT_TRUE(fs::exists(fs::path(c.run_dir) / "telemetry.csv")) << c.spec.id;
    EXPECT_FALSE(c.horizon_cut) << c.spec.id;
    EXPECT_EQ(c.t_end_s, c.world_duration_s) << c.spec.id;
  }
  // AND claim by claim the verdict and every measured number are the full run's (the same runs,
  // so exactly equal; two at a time changes nothing)
  ASSERT_EQ(r.claims.size(), full().claims.size());
  for (std::size_t i = 0; i < r.claims.size(); ++i) {
    const ClaimOutcome& q = r.claims[i];
    const ClaimOutcome& f = full().claims[i];
    EXPECT_EQ(q.id, f.id);
    EXPECT_EQ(q.verdict, f.verdict)
        << q.id << ": quick " << toString(q.verdict) << ", full " << toString(f.verdict);
    EXPECT_EQ(q.numbers, f.numbers) << q.id;
    EXPECT_EQ(q.why, f.why) << q.id;
  }
  fs::remove_all(o.out_dir);
}

TEST_F(ReproductionVerdicts, GivenRunsCutShortThenEachClaimHasTheFullVerdictOrSaysItIsNotJudged) {
  // GIVEN every run cut to 18 s (the abrupt stop at 15 s and 3 s after it: what `--quick` used to
  // do, which read claims 4 and 5 as "disagrees" and 6 as "agrees" against the full "partly")
  ReproductionOptions o;
  o.out_dir = tempDir("cut").string();
  o.max_duration_s = 18.0;
  o.draw_figures = false;
  o.jobs = 2;
  // WHEN reproduced
  const ReproductionResult r = Reproduction::run(o);
  // THEN no claim contradicts the full run: its verdict is the full one, or it is not judged and
  // says which run was cut to what
  ASSERT_EQ(r.claims.size(), full().claims.size());
  int not_judged = 0;
  for (std::size_t i = 0; i < r.claims.size(); ++i) {
    const ClaimOutcome& c = r.claims[i];
    if (c.verdict == Verdict::NotJudged) {
      ++not_judged;
      EXPECT_NE(c.why.find("ran 18.00 s of its"), std::string::npos) << c.id << ": " << c.why;
      EXPECT_NE(c.measured, "not measured") << c.id << ": the numbers are still shown";
    } else {
      EXPECT_EQ(c.verdict, full().claims[i].verdict) << c.id;
    }
  }
  // AND the claims on the 20-45 s worlds are all cut (each reads its runs to their end)
  EXPECT_EQ(not_judged, static_cast<int>(r.claims.size()));
  EXPECT_NE(r.report_markdown.find("not judged (run cut)"), std::string::npos);
  EXPECT_NE(r.report_markdown.find("cut to at most 18.00 s"), std::string::npos);
  fs::remove_all(o.out_dir);
}

TEST_F(ReproductionVerdicts, TheOutdoorClaimMeasuresTheIntegralVariantBesideThePublishedLaw) {
  // GIVEN the full reproduction's Table 2 claim and its two sliding-mode runs
  const ClaimOutcome* t2 = full().claim("table2-outdoor");
  const CaseOutcome* lit = full().caseById("outdoor-sm");
  const CaseOutcome* in = full().caseById("outdoor-sm-integral");
  ASSERT_TRUE(t2 && lit && in && lit->ran && in->ran);
  // THEN the variant ran the same world with integral action on, and the literal law without
  EXPECT_EQ(in->spec.world, lit->spec.world);
  EXPECT_GT(in->gains.at("k_i_x_1_s3"), 0.0);
  EXPECT_EQ(lit->gains.at("k_i_x_1_s3"), 0.0);
  // AND the claim reports the variant's numbers as measured in its run
  EXPECT_EQ(t2->numbers.at("integral.final_position_error_m"), in->final_position_error_m);
  const std::string printed = threeDecimals(in->final_position_error_m) + " m against " +
                              threeDecimals(lit->final_position_error_m) + " m";
  EXPECT_NE(t2->why.find(printed), std::string::npos) << t2->why;
  // AND it says what the variant explains, which holds for these numbers: the integrator removes
  // the downwind drift of the published law (by more than 10x), so the drift is not the alpha term
  EXPECT_LT(in->final_position_error_m, 0.1 * lit->final_position_error_m);
  EXPECT_NE(t2->why.find("the drift is the published law's missing integral action"),
            std::string::npos);
  // AND the claim's verdict stays the published law's
  EXPECT_EQ(t2->verdict, Verdict::Disagrees);
}

TEST(Reproduction, GivenAlphaGainChangedWhenRunThenTheReportedNumberChangesWithTheRun) {
  // GIVEN the Fig. 4b case with the default alpha gain and with a quarter of it
  auto run = [](const std::string& tag, std::vector<std::string> sets) {
    ReproductionOptions o;
    o.out_dir = tempDir(tag).string();
    o.max_duration_s = kCut_s;
    o.only_cases = {"abrupt-stop-sm"};
    o.draw_figures = false;
    o.overrides = std::move(sets);
    return Reproduction::run(o);
  };
  const ReproductionResult base = run("base", {});
  const ReproductionResult weak = run("weak", {"controller.gains.k_alpha_m_s_rad=0.25"});
  // WHEN the reported "alpha 1 s after the peak" is read back from result and report
  const double a_base = base.claim("abstract-1s")->numbers.at("alpha_1s_after_peak_rad");
  const double a_weak = weak.claim("abstract-1s")->numbers.at("alpha_1s_after_peak_rad");
  // THEN it is the run's own metric, it is printed in the report, and weaker feedback leaves
  // more swing 1 s after the peak
  ASSERT_FALSE(base.cases.empty());
  ASSERT_FALSE(base.cases.front().metrics.stops.empty());
  EXPECT_EQ(a_base, base.cases.front().metrics.stops.front().alpha_after_peak_rad.value());
  EXPECT_GT(a_weak, a_base + 0.01);
  const std::string base_text = "1 s after the peak " + threeDecimals(a_base) + " rad";
  const std::string weak_text = "1 s after the peak " + threeDecimals(a_weak) + " rad";
  EXPECT_NE(readAll(base.report_path).find(base_text), std::string::npos) << base_text;
  EXPECT_NE(readAll(weak.report_path).find(weak_text), std::string::npos) << weak_text;
  EXPECT_EQ(readAll(weak.report_path).find(base_text), std::string::npos);
  fs::remove_all(fs::path(base.report_path).parent_path());
  fs::remove_all(fs::path(weak.report_path).parent_path());
}

TEST(Reproduction, GivenPayloadMassChangedWhenRunThenTheHoverNumbersChange) {
  auto run = [](const std::string& tag, std::vector<std::string> sets) {
    ReproductionOptions o;
    o.out_dir = tempDir(tag).string();
    o.max_duration_s = 6.0;
    o.only_cases = {"hover-sm"};
    o.draw_figures = false;
    o.overrides = std::move(sets);
    return Reproduction::run(o);
  };
  const ReproductionResult light = run("light", {});
  const ReproductionResult heavy = run("heavy", {"payload.mass_kg=0.3"});
  const double t_light = light.claim("fig2-hover")->numbers.at("tracking_error_rms_m");
  const double t_heavy = heavy.claim("fig2-hover")->numbers.at("tracking_error_rms_m");
  EXPECT_NE(t_light, t_heavy);
  fs::remove_all(fs::path(light.report_path).parent_path());
  fs::remove_all(fs::path(heavy.report_path).parent_path());
}

TEST(Reproduction, GivenMissingOptionalWorldWhenRunThenReportSaysSkipped) {
  // GIVEN a worlds folder with only the hover world
  const fs::path worlds = tempDir("worlds");
  fs::create_directories(worlds);
  fs::copy_file(fs::path(SLUNGSIM_WORLDS_DIR) / "hover.yaml", worlds / "hover.yaml");
  ReproductionOptions o;
  o.out_dir = tempDir("skip").string();
  o.worlds_dir = worlds.string();
  o.max_duration_s = 2.0;
  o.only_cases = {"hover-sm", "outdoor-sm"};
  o.draw_figures = false;
  // WHEN reproduced
  const ReproductionResult r = Reproduction::run(o);
  // THEN the outdoor case is skipped, said so, and its claim is not measured
  ASSERT_NE(r.caseById("outdoor-sm"), nullptr);
  EXPECT_FALSE(r.caseById("outdoor-sm")->ran);
  EXPECT_EQ(r.claim("table2-outdoor")->verdict, Verdict::NotMeasured);
  EXPECT_NE(r.report_markdown.find("## Skipped"), std::string::npos);
  EXPECT_NE(r.report_markdown.find("outdoor-sawtooth.yaml is not present"), std::string::npos);
  fs::remove_all(worlds);
  fs::remove_all(o.out_dir);
}

/// `text` with every run of spaces collapsed to one (the report indents its equations).
std::string collapsed(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    out += c;
  }
  return out;
}

TEST(Reproduction, TheReportStandsAloneCitingThePaperAndQuotingTheModelFromTheRepository) {
  ReproductionOptions o;
  o.out_dir = tempDir("standalone").string();
  o.max_duration_s = 2.0;
  o.only_cases = {"hover-sm"};
  o.draw_figures = false;
  const std::string report = Reproduction::run(o).report_markdown;
  // THEN the paper is cited in full: authors, title, journal, volume(issue), article, year, DOI
  for (const char* part :
       {"S. Salazar, J. Flores, I. González-Hernández, Y. Rosales-Luengas and R. Lozano",
        "\"Robust Control for a Slung-Mass Quadcopter Under Abrupt Velocity Changes\"",
        "*Applied Sciences* **14**(24), article 11592, 2024",
        "https://doi.org/10.3390/app142411592"}) {
    EXPECT_NE(report.find(part), std::string::npos) << part;
  }
  // AND it points into this repository only, and says nothing of how the project was built
  EXPECT_NE(report.find("`docs/MODEL.md`"), std::string::npos);
  for (const char* outside : {"../", "shared/", "issue", "MODEL.md)"}) {
    EXPECT_EQ(report.find(outside), std::string::npos) << outside;
  }
  // AND every equation it quotes is in docs/MODEL.md (same symbols, same signs)
  const std::string model = collapsed(readAll(fs::path(SLUNGSIM_SOURCE_DIR) / "docs/MODEL.md"));
  std::istringstream lines(report);
  int quoted = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("    ", 0) != 0) continue;  // an indented (code) line: a quoted equation
    ++quoted;
    EXPECT_NE(model.find(collapsed(line.substr(4))), std::string::npos) << line;
  }
  EXPECT_EQ(quoted, 4) << "the planar equations of motion (2a)-(2d)";
  for (const char* law : {"ω² = (g / l) · (M + m) / M", "decay rate σ = k_α / (2 l)",
                          "θ_d = atan(θ1 / g)", "ẋ_d = ẋ_ref(t) + k_α α"}) {
    EXPECT_NE(model.find(law), std::string::npos) << law;
  }
  fs::remove_all(o.out_dir);
}

}  // namespace
}  // namespace slungsim

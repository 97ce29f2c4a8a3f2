// The catalog: every problem builds, is consistent, and names are checked.
#include <odeval/problems/catalog.hpp>

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace odeval {
namespace {

// The thirteen of the problems issue, the two stiff ones and the two driven
// springs.
TEST(ProblemCatalog, ListsTheSeventeenProblemsOnce) {
  const std::set<std::string> expected = {"spring",
                                          "spring-damped-under",
                                          "spring-damped-critical",
                                          "spring-damped-over",
                                          "spring-driven",
                                          "spring-driven-damped",
                                          "spring-pair",
                                          "rope",
                                          "cloth",
                                          "free-fall",
                                          "projectile-drag",
                                          "kepler-circular",
                                          "kepler-eccentric",
                                          "figure-eight",
                                          "outer-solar-system",
                                          "cloth-stiff",
                                          "spring-stiff-chain"};
  std::set<std::string> names;
  for (const auto& e : problem_catalog()) {
    EXPECT_TRUE(names.insert(std::string(e.name)).second) << e.name;
    EXPECT_FALSE(e.description.empty()) << e.name;
  }
  EXPECT_EQ(names, expected);
}

TEST(ProblemCatalog, EveryProblemBuildsConsistently) {
  for (const auto& e : problem_catalog()) {
    SCOPED_TRACE(std::string(e.name));
    const Problem p = e.make({});
    EXPECT_EQ(p.name, e.name);
    EXPECT_EQ(p.description, e.description);
    ASSERT_GT(p.system.size(), 0);
    EXPECT_EQ(p.initial.size(), p.system.size());
    EXPECT_TRUE(p.initial.all_finite());
    EXPECT_LT(p.system.pinned_count(), p.system.size());
    for (Index i = 0; i < p.system.size(); ++i) {
      if (p.system.pinned(i)) {
        EXPECT_TRUE(p.initial.v().col(i).isZero(0)) << "pinned particle " << i << " moves";
      }
    }
    EXPECT_FALSE(p.system.forces().empty());
    for (Real s : {p.scales.length, p.scales.velocity, p.scales.time, p.scales.energy, p.scales.momentum,
                   p.scales.angular_momentum}) {
      EXPECT_TRUE(std::isfinite(s) && s > 0);
    }
    EXPECT_TRUE(std::isfinite(p.system.energy(p.initial, p.t0)));
    // Energy is conserved exactly when nothing dissipates or drives.
    EXPECT_EQ(p.conserves_energy, !p.system.velocity_dependent() && !p.system.time_dependent());
    EXPECT_EQ(static_cast<bool>(p.exact), p.closed_form.has_value());
  }
}

TEST(ProblemCatalog, ClosedFormsStartAtTheInitialState) {
  int with_closed_form = 0;
  for (const auto& e : problem_catalog()) {
    SCOPED_TRACE(std::string(e.name));
    const Problem p = e.make({});
    if (!p.exact) continue;
    ++with_closed_form;
    const State s = p.exact(p.t0);
    ASSERT_EQ(s.size(), p.initial.size());
    EXPECT_LE((s.x() - p.initial.x()).cwiseAbs().maxCoeff(), 1e-15 * p.scales.length);
    EXPECT_LE((s.v() - p.initial.v()).cwiseAbs().maxCoeff(), 1e-15 * p.scales.velocity);
  }
  // spring x 4, driven spring x 2, free-fall, projectile-drag, kepler x 2.
  EXPECT_EQ(with_closed_form, 10);
}

TEST(ProblemCatalog, MakeProblemFindsByName) {
  EXPECT_EQ(make_problem("kepler-eccentric").name, "kepler-eccentric");
  EXPECT_EQ(make_problem("cloth", {.cloth_size = 4}).system.size(), 16);
}

TEST(ProblemCatalog, UnknownNameSuggestsTheClosestAndListsAll) {
  try {
    (void)make_problem("sprng");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown problem 'sprng'"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'spring'?"), std::string::npos) << what;
    EXPECT_NE(what.find(problem_names()), std::string::npos) << what;
  }
  try {
    (void)make_problem("zzzzzzzzzzzz");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
}

TEST(ProblemCatalog, RejectsAClothTooSmall) {
  EXPECT_THROW((void)make_problem("cloth", {.cloth_size = 1}), std::invalid_argument);
}

TEST(ProblemCatalog, NamesAreJoinedBySeparator) {
  const std::string names = problem_names(" ");
  EXPECT_EQ(names.rfind("spring ", 0), 0u);
  EXPECT_NE(names.find(" outer-solar-system"), std::string::npos);
}

}  // namespace
}  // namespace odeval

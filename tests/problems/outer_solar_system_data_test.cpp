// The outer-solar-system values compiled into the catalog match, digit for
// digit, the data file they were transcribed from (studies/problems/data).
#include <odeval/core/forces/gravitation.hpp>
#include <odeval/problems/catalog.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace odeval {
namespace {

Real value(const std::string& text) {
  if (text == "1/(1.3e8)") return 1 / 1.3e8;  // Pluto, as printed
  char* end = nullptr;
  const Real x = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << text;
  return x;
}

TEST(OuterSolarSystemData, MatchesTheTranscribedFile) {
  std::ifstream in(std::string(ODEVAL_PROBLEMS_SOURCE_DIR) + "/data/outer-solar-system.json");
  ASSERT_TRUE(in);
  const auto data = nlohmann::json::parse(in);
  const Problem p = make_problem("outer-solar-system");
  const auto& bodies = data.at("bodies");
  ASSERT_EQ(static_cast<Index>(bodies.size()), p.system.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    SCOPED_TRACE(bodies[b].at("name").get<std::string>());
    const auto i = static_cast<Index>(b);
    EXPECT_EQ(p.system.masses()[i], value(bodies[b].at("mass").get<std::string>()));
    for (Index c = 0; c < 3; ++c) {
      const auto k = static_cast<std::size_t>(c);
      EXPECT_EQ(p.initial.x()(c, i), value(bodies[b].at("position")[k].get<std::string>()));
      EXPECT_EQ(p.initial.v()(c, i), value(bodies[b].at("velocity")[k].get<std::string>()));
    }
  }
  const auto* gravitation = dynamic_cast<const Gravitation*>(p.system.forces().at(0).get());
  ASSERT_NE(gravitation, nullptr);
  EXPECT_EQ(gravitation->G(), data.at("G").get<Real>());
  EXPECT_EQ(gravitation->softening(), 0);
}

}  // namespace
}  // namespace odeval

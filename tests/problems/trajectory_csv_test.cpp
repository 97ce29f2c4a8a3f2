#include <odeval/problems/trajectory_csv.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace odeval {
namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) out.push_back(f);
  return out;
}

TEST(TrajectoryCsv, HeaderNamesEachCoordinateWithItsParticle) {
  EXPECT_EQ(trajectory_csv_header(2), "t,x0,y0,z0,vx0,vy0,vz0,x1,y1,z1,vx1,vy1,vz1,energy\n");
  EXPECT_EQ(trajectory_csv_header(0), "t,energy\n");
}

TEST(TrajectoryCsv, RowHoldsTheStateExactly) {
  State s(2);
  s.x() << 0.1, 1.0 / 3, -2.5e-300, 4, 5, 6;
  s.v() << -0.7, 1e17, 0, 2.0 / 3, 0.25, -1;
  std::string out;
  append_trajectory_csv_row(out, 0.3, s, -1.0 / 7);
  ASSERT_EQ(out.back(), '\n');
  out.pop_back();
  const auto f = fields(out);
  ASSERT_EQ(f.size(), 14u);
  EXPECT_EQ(std::strtod(f[0].c_str(), nullptr), 0.3);
  for (Index i = 0; i < 2; ++i) {
    for (Index c = 0; c < 3; ++c) {
      EXPECT_EQ(std::strtod(f[static_cast<std::size_t>(1 + 6 * i + c)].c_str(), nullptr), s.x()(c, i));
      EXPECT_EQ(std::strtod(f[static_cast<std::size_t>(4 + 6 * i + c)].c_str(), nullptr), s.v()(c, i));
    }
  }
  EXPECT_EQ(std::strtod(f[13].c_str(), nullptr), -1.0 / 7);
  EXPECT_EQ(f[1], "0.1");  // shortest round-trip form, not 0.10000000000000001

  std::ostringstream stream;
  write_trajectory_csv_row(stream, 0.3, s, -1.0 / 7);
  EXPECT_EQ(stream.str(), out + "\n");
}

}  // namespace
}  // namespace odeval

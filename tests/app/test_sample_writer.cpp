// SampleWriter in-process: JSON has no NaN or infinity (null instead); CSV keeps them readable.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "app/sample_writer.hpp"
#include "mini_json.hpp"

namespace toptrace::test {
namespace {

physics::State state_with_nan() {
  physics::State s;
  s.omega = Eigen::Vector3d(1.0, std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity());
  return s;
}

TEST(SampleWriter, JsonWritesNonFiniteAsNullAndStaysValid) {
  std::ostringstream out;
  app::SampleWriter w(out, app::SampleFormat::Json,
                      {"a \"quoted\"\\path.toml", "t\tab", "custom", "rk4", 0.5, 1.0});
  w.add(0.0, physics::State{}, {0.25, 0.125, 1, 0, 0});
  w.add(0.5, state_with_nan(), {std::numeric_limits<double>::quiet_NaN(), 0.125, 1, 0, 0});
  w.finish({});
  const Json doc = parse_json(out.str());
  EXPECT_EQ(doc.at("scene").string, "a \"quoted\"\\path.toml");
  EXPECT_EQ(doc.at("title").string, "t\tab");
  ASSERT_EQ(doc.at("rows").array.size(), 2u);
  const std::vector<Json>& row = doc.at("rows").array[1].array;
  ASSERT_EQ(row.size(), 15u);
  EXPECT_EQ(row[10].number, 1.0);
  EXPECT_EQ(row[11].type, Json::Type::Null);
  EXPECT_EQ(row[12].type, Json::Type::Null);
  EXPECT_EQ(row[13].type, Json::Type::Null);
  EXPECT_EQ(doc.at("rows").array[0].array[13].number, 0.25);
}

TEST(SampleWriter, CsvRoundTripsEveryDigit) {
  std::ostringstream out;
  app::SampleWriter w(out, app::SampleFormat::Csv, {});
  physics::State s;
  s.omega = Eigen::Vector3d(0.1, 1.0 / 3.0, -2.0e-300);
  w.add(0.1, s, {std::nextafter(1.0, 2.0), -0.0, 1, 0, 0});
  w.finish({});
  std::istringstream in(out.str());
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(header, app::kSampleColumns);
  std::vector<double> v;
  std::istringstream fields(line);
  for (std::string f; std::getline(fields, f, ',');) v.push_back(std::strtod(f.c_str(), nullptr));
  ASSERT_EQ(v.size(), 15u);
  EXPECT_EQ(v[0], 0.1);
  EXPECT_EQ(v[11], 1.0 / 3.0);
  EXPECT_EQ(v[12], -2.0e-300);
  EXPECT_EQ(v[13], std::nextafter(1.0, 2.0));
}

}  // namespace
}  // namespace toptrace::test

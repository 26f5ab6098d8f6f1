// SampleWriter in-process: JSON has no NaN or infinity (null instead); CSV keeps them readable.
#include "app/sample_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace toptrace::app {
namespace {

physics::State state_with_nan() {
  physics::State s;
  s.omega = Eigen::Vector3d(1.0, std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity());
  return s;
}

TEST(SampleWriter, JsonWritesNonFiniteAsNullAndStaysValid) {
  std::ostringstream out;
  SampleWriter w(out, SampleFormat::Json,
                 {"a \"quoted\"\\path.toml", "t\tab", "custom", "rk4", 0.5, 1.0, {}});
  w.add(0.0, physics::State{}, {0.25, 0.125, 1, 0, 0});
  w.add(0.5, state_with_nan(), {std::numeric_limits<double>::quiet_NaN(), 0.125, 1, 0, 0});
  w.finish({});
  const nlohmann::json doc = nlohmann::json::parse(out.str());  // throws unless valid JSON
  EXPECT_EQ(doc.at("scene"), "a \"quoted\"\\path.toml");
  EXPECT_EQ(doc.at("title"), "t\tab");
  ASSERT_EQ(doc.at("rows").size(), 2u);
  const nlohmann::json& row = doc.at("rows")[1];
  ASSERT_EQ(row.size(), 15u);
  EXPECT_EQ(row[10], 1.0);
  EXPECT_TRUE(row[11].is_null());
  EXPECT_TRUE(row[12].is_null());
  EXPECT_TRUE(row[13].is_null());
  EXPECT_EQ(doc.at("rows")[0][13], 0.25);
}

TEST(SampleWriter, CsvRoundTripsEveryDigit) {
  std::ostringstream out;
  SampleWriter w(out, SampleFormat::Csv, {});
  physics::State s;
  s.omega = Eigen::Vector3d(0.1, 1.0 / 3.0, -2.0e-300);
  w.add(0.1, s, {std::nextafter(1.0, 2.0), -0.0, 1, 0, 0});
  w.finish({});
  std::istringstream in(out.str());
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(header, kSampleColumns);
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
}  // namespace toptrace::app

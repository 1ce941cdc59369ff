#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"
#include "tspcn/io.hpp"

namespace tspcn {
namespace {

SolveResult small_result(const Instance& inst) {
  SolveOptions o;
  o.time_limit = 0;
  o.max_iterations = 20;
  return solve(inst, o);
}

TEST(SolutionJson, HoldsEveryTargetWithFullPrecision) {
  const Instance inst = read_instance(testing::data_path("good/native.csv"));
  const SolveResult r = small_result(inst);
  std::stringstream out;
  write_solution_json(out, inst, r, {"native.csv", std::nullopt, false});
  const auto doc = nlohmann::json::parse(out.str());
  EXPECT_DOUBLE_EQ(doc["length"].get<double>(), r.tour.length);
  ASSERT_EQ(doc["tour"].size(), inst.size());
  for (std::size_t k = 0; k < inst.size(); ++k) {
    EXPECT_EQ(doc["tour"][k]["id"].get<int>(), r.tour.order[k]);
    EXPECT_EQ(doc["tour"][k]["x"].get<double>(), r.tour.points[k].x);  // round trip exact
    EXPECT_FALSE(doc["tour"][k].contains("z"));
  }
  EXPECT_EQ(doc["status"], r.status);
  EXPECT_EQ(doc["method"], "heuristic");
  EXPECT_TRUE(doc.contains("lower_bound"));
}

TEST(SolutionJson, ThreeDimensionsWriteZ) {
  ReadOptions o;
  o.three_d = true;
  const Instance inst = read_instance(testing::data_path("good/native_3d.csv"), o);
  std::stringstream out;
  write_solution_json(out, inst, small_result(inst), {"native_3d.csv", std::nullopt, false});
  const auto doc = nlohmann::json::parse(out.str());
  EXPECT_TRUE(doc["tour"][0].contains("z"));
}

TEST(Svg, DrawsDisksTourAndDepot) {
  const Instance inst = read_instance(testing::data_path("good/native.csv"));
  const SolveResult r = small_result(inst);
  std::stringstream out;
  write_svg(out, inst, r.tour, "a <title> & more");
  const std::string svg = out.str();
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<polygon"), std::string::npos);
  EXPECT_NE(svg.find("&lt;title&gt; &amp; more"), std::string::npos);
  EXPECT_NE(svg.find("#f5a623"), std::string::npos);  // the depot marker
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace tspcn
